// Explicit kernel of the Belytschko-Lin-Tsay shell: lumped mass, rate-form
// internal forces, pressure, stable step and stress recovery.
#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/shell_quad.hpp"

namespace gfem {

namespace {

std::array<Vec3, 4> corners(const NodeStore& nodes, const std::array<std::uint32_t, 4>& n) {
  return {nodes.position[n[0]], nodes.position[n[1]], nodes.position[n[2]], nodes.position[n[3]]};
}

}  // namespace

void add_shell_lumped_mass(const ShellElements& shells, const std::vector<Material>& materials, NodeStore& nodes) {
  for (std::size_t e = 0; e < shells.size(); ++e) {
    const ShellGeometry g = shell_geometry(corners(nodes, shells.nodes[e]));
    const double t = shells.thickness[e];
    const double corner_mass = materials[shells.material[e]].density * t * g.area / 4.0;  // kg
    // Isotropic rotary inertia: the physical t^2/12 plus an area term A/8 that
    // keeps the rotational frequencies (transverse shear coupling) below the
    // translational ones, so dt = L_s / c governs (docs/shells.md).
    const double corner_inertia = corner_mass * (g.area / 8.0 + t * t / 12.0);  // kg m2
    for (std::uint32_t n : shells.nodes[e]) {
      nodes.mass[n] += corner_mass;
      nodes.rotary_inertia[n] += corner_inertia;
    }
  }
}

ShellTally shell_internal_forces(ShellElements& shells, const std::vector<Material>& materials,
                                 const NodeStore& nodes, double dt_s, std::size_t begin, std::size_t end,
                                 ShellCornerLoads& out) {
  ShellTally tally;
  for (std::size_t e = begin; e < end; ++e) {
    const auto& n = shells.nodes[e];
    const Material& material = materials[shells.material[e]];
    const double t = shells.thickness[e];
    std::array<Vec3, 4> x_now = corners(nodes, n), x_mid;
    for (int i = 0; i < 4; ++i) x_mid[i] = x_now[i] - 0.5 * dt_s * nodes.velocity[n[i]];

    // Strain rates on the mid-step geometry: a rigid rotation then has an
    // exactly skew velocity gradient (Cayley), so it makes no strain.
    const ShellGeometry mid = shell_geometry(x_mid);
    const ShellGeometry now = shell_geometry(x_now);
    if (mid.inverted || now.inverted) {
      ++tally.inverted;
      out.force[e].fill(Vec3::Zero());
      out.moment[e].fill(Vec3::Zero());
      continue;
    }
    ShellDofVector rate;  // local velocities, m/s and rad/s
    for (int i = 0; i < 4; ++i) {
      rate.segment<3>(6 * i) = mid.rotation * nodes.velocity[n[i]];
      rate.segment<3>(6 * i + 3) = mid.rotation * nodes.angular_velocity[n[i]];
    }
    const ShellOperator op_mid = shell_operator(mid, t, material);
    Eigen::Map<ShellResultantVector> sigma(shells.state[e].resultant.data());
    sigma += dt_s * (op_mid.material * (op_mid.strain * rate));

    const ShellOperator op_now = shell_operator(now, t, material);
    const ShellDofVector internal = op_now.strain.transpose() * op_now.weight.cwiseProduct(sigma);
    bool finite = internal.allFinite();
    for (int i = 0; i < 4; ++i) {
      out.force[e][i] = -(now.rotation.transpose() * internal.segment<3>(6 * i));
      out.moment[e][i] = -(now.rotation.transpose() * internal.segment<3>(6 * i + 3));
    }
    if (!finite) {
      ++tally.non_finite;
      out.force[e].fill(Vec3::Zero());
      out.moment[e].fill(Vec3::Zero());
    }
  }
  return tally;
}

namespace {
// (d13 x d24) / 2 is the area times the normal: p A / 4 per corner (N).
Vec3 pressure_corner_force(const ShellElements& shells, const NodeStore& nodes, std::size_t e, double pressure_pa) {
  const std::array<Vec3, 4> x = corners(nodes, shells.nodes[e]);
  return 0.125 * pressure_pa * (x[2] - x[0]).cross(x[3] - x[1]);
}
}  // namespace

void shell_pressure_loads(const ShellElements& shells, const NodeStore& nodes, double pressure_pa,
                          std::size_t begin, std::size_t end, ShellCornerLoads& out) {
  for (std::size_t e = begin; e < end; ++e) {
    out.force[e].fill(pressure_corner_force(shells, nodes, e, pressure_pa));
    out.moment[e].fill(Vec3::Zero());
  }
}

void add_shell_pressure_loads(const ShellElements& shells, const NodeStore& nodes,
                              const std::vector<double>& pressure_pa, std::size_t begin, std::size_t end,
                              ShellCornerLoads& out) {
  for (std::size_t e = begin; e < end; ++e) {
    if (pressure_pa[e] == 0.0) continue;
    const Vec3 f = pressure_corner_force(shells, nodes, e, pressure_pa[e]);
    for (Vec3& corner : out.force[e]) corner += f;
  }
}

double shell_stable_time_step(const ShellElements& shells, const std::vector<Material>& materials,
                              const NodeStore& nodes) {
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < shells.size(); ++e) {
    const std::array<Vec3, 4> x = corners(nodes, shells.nodes[e]);
    const double area = 0.5 * (x[2] - x[0]).cross(x[3] - x[1]).norm();  // m2
    double longest = 0.0;                                                // m
    for (int i = 0; i < 4; ++i) longest = std::max(longest, (x[(i + 1) % 4] - x[i]).norm());
    const Material& m = materials[shells.material[e]];
    const double c = std::sqrt(m.young / (m.density * (1.0 - m.poisson * m.poisson)));  // m/s
    dt = std::min(dt, area / longest / c);
  }
  return dt;
}

ShellStress shell_stress(const ShellElements& shells, std::size_t element, const std::vector<Material>& materials) {
  (void)materials;  // linear elastic: the resultants are the stress
  const auto& r = shells.state[element].resultant;
  const double t = shells.thickness[element];
  ShellStress s;
  for (int k = 0; k < 3; ++k) {
    s.membrane[k] = r[kShellMembrane + k];
    s.bending[k] = r[kShellBending + k];
  }
  // sigma(z) = N / t + 12 M z / t^3; the transverse shear peaks at mid-surface
  // (parabolic, 1.5 Q / t) and vanishes at the faces.
  const double zs[3] = {-0.5 * t, 0.0, 0.5 * t};
  for (int k = 0; k < 3; ++k) {
    const double z = zs[k];
    const double sxx = s.membrane[0] / t + 12.0 * s.bending[0] * z / (t * t * t);
    const double syy = s.membrane[1] / t + 12.0 * s.bending[1] * z / (t * t * t);
    const double sxy = s.membrane[2] / t + 12.0 * s.bending[2] * z / (t * t * t);
    const double txz = k == 1 ? 1.5 * r[kShellShear] / t : 0.0;
    const double tyz = k == 1 ? 1.5 * r[kShellShear + 1] / t : 0.0;
    s.von_mises[k] = std::sqrt(sxx * sxx - sxx * syy + syy * syy + 3.0 * (sxy * sxy + txz * txz + tyz * tyz));
  }
  return s;
}

}  // namespace gfem
