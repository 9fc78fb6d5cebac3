// Explicit kernel of the Belytschko-Lin-Tsay shell: lumped mass, rate-form
// internal forces, pressure, stable step and stress recovery.
#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/lanes.hpp"
#include "solver/elements/shell_kinematics.hpp"
#include "solver/elements/shell_quad.hpp"
#include "solver/integration/stable_time_step.hpp"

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

namespace {

// Elements per block of the explicit kernel: Lanes<4> is two SSE2 or one
// AVX register per value, and four elements' square roots and divisions in
// flight at once.
constexpr int kBlock = 4;
using Block = Lanes<kBlock>;

GFEM_ALWAYS_INLINE Vec3Of<Block> block_vector(const std::array<Vec3, kBlock>& v) {
  Vec3Of<Block> r;
  for (int l = 0; l < kBlock; ++l) {
    r.x.v[l] = v[l].x();
    r.y.v[l] = v[l].y();
    r.z.v[l] = v[l].z();
  }
  return r;
}

// a in the frame's axes (local = rotation * global).
GFEM_ALWAYS_INLINE Vec3Of<Block> to_local(const shell::Frame<Block>& g, const Vec3Of<Block>& a) {
  return {dot(g.e1, a), dot(g.e2, a), dot(g.e3, a)};
}

// Minus rotation^T (fx, fy, fz) of lane l: the local load turned global and
// negated (internal forces act against the deformation).
GFEM_ALWAYS_INLINE Vec3 global_reaction(const shell::Frame<Block>& g, const Block& fx, const Block& fy, const Block& fz, int l) {
  return -Vec3(g.e1.x.v[l] * fx.v[l] + g.e2.x.v[l] * fy.v[l] + g.e3.x.v[l] * fz.v[l],
               g.e1.y.v[l] * fx.v[l] + g.e2.y.v[l] * fy.v[l] + g.e3.y.v[l] * fz.v[l],
               g.e1.z.v[l] * fx.v[l] + g.e2.z.v[l] * fy.v[l] + g.e3.z.v[l] * fz.v[l]);
}

GFEM_ALWAYS_INLINE Vec3 lane_of(const Vec3Of<Block>& v, int l) { return {v.x.v[l], v.y.v[l], v.z.v[l]}; }

Vec3 centre_of(const Vec3Of<Block> (&x)[4], int l) {
  return 0.25 * (lane_of(x[0], l) + lane_of(x[1], l) + lane_of(x[2], l) + lane_of(x[3], l));
}

// Why element e (lane l) was skipped: its area and the corner whose
// Jacobian (twice the area of the corner's triangle, positive when the
// corner turns counter-clockwise) is smallest, NaN first. Only on failure.
FailureRecord inverted_shape(const shell::Frame<Block>& g, const Vec3Of<Block> (&x)[4], std::size_t e, int l) {
  FailureRecord r;
  r.kind = FailureKind::element_inverted;
  r.order = e;
  r.index = static_cast<std::uint32_t>(e);
  r.position = centre_of(x, l);
  r.value = g.area.v[l];
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4, k = (i + 3) % 4;
    const double turn = (g.cx[j].v[l] - g.cx[i].v[l]) * (g.cy[k].v[l] - g.cy[i].v[l]) -
                        (g.cy[j].v[l] - g.cy[i].v[l]) * (g.cx[k].v[l] - g.cx[i].v[l]);
    if (i == 0 || !(turn >= r.limit)) {
      r.limit = turn;
      r.other = static_cast<std::uint32_t>(i);
    }
  }
  return r;
}

FailureRecord non_finite_loads(const Vec3Of<Block> (&x)[4], std::size_t e, int l) {
  FailureRecord r;
  r.kind = FailureKind::element_non_finite;
  r.order = e;
  r.index = static_cast<std::uint32_t>(e);
  r.position = centre_of(x, l);
  return r;
}

}  // namespace

// Compiled for AVX2 too, picked at load time where the processor has it;
// no FMA, so the same bits (as the tetrahedra's one_block).
GFEM_AVX2_CLONES __attribute__((flatten)) ShellTally shell_internal_forces(
    ShellElements& shells, const std::vector<Material>& materials, const NodeStore& nodes, double dt_s,
    std::size_t begin, std::size_t end, ShellCornerLoads& out) {
  ShellTally tally;
  for (std::size_t first = begin; first < end; first += kBlock) {
    // A short last block repeats its last element in the spare lanes, whose
    // results are not stored.
    const int count = static_cast<int>(std::min<std::size_t>(kBlock, end - first));
    std::array<std::size_t, kBlock> element;
    for (int l = 0; l < kBlock; ++l) element[l] = first + static_cast<std::size_t>(std::min(l, count - 1));

    Vec3Of<Block> x_now[4], x_mid[4], velocity[4], spin[4];
    shell::Moduli<Block> moduli{};  // zeroed: the lanes are then set one by one
    for (int i = 0; i < 4; ++i) {
      std::array<Vec3, kBlock> x, v, w;
      for (int l = 0; l < kBlock; ++l) {
        const std::uint32_t node = shells.nodes[element[l]][i];
        x[l] = nodes.position[node];
        v[l] = nodes.velocity[node];
        w[l] = nodes.angular_velocity[node];
      }
      x_now[i] = block_vector(x);
      velocity[i] = block_vector(v);
      spin[i] = block_vector(w);
      // Strain rates on the mid-step geometry x(n) - dt/2 v(n-1/2): a rigid
      // rotation then has an exactly skew velocity gradient (Cayley), so it
      // makes no strain.
      x_mid[i] = x_now[i] - Block(0.5 * dt_s) * velocity[i];
    }
    for (int l = 0; l < kBlock; ++l) {
      const Material& m = materials[shells.material[element[l]]];
      moduli.young.v[l] = m.young;
      moduli.poisson.v[l] = m.poisson;
      moduli.thickness.v[l] = shells.thickness[element[l]];
    }
    const shell::Frame<Block> mid = shell::frame(x_mid);
    const shell::Frame<Block> now = shell::frame(x_now);

    Block rate[24];  // local velocities, m/s and rad/s
    for (int i = 0; i < 4; ++i) {
      const Vec3Of<Block> v = to_local(mid, velocity[i]), w = to_local(mid, spin[i]);
      rate[shell::ux(i)] = v.x;
      rate[shell::uy(i)] = v.y;
      rate[shell::uz(i)] = v.z;
      rate[shell::rx(i)] = w.x;
      rate[shell::ry(i)] = w.y;
      rate[shell::rz(i)] = w.z;
    }
    Block strain_rate[kShellResultantCount], resultant_rate[kShellResultantCount];
    shell::strain(mid, rate, strain_rate);
    shell::material(mid, moduli, strain_rate, resultant_rate);

    Block sigma[kShellResultantCount];
    for (std::size_t k = 0; k < kShellResultantCount; ++k)
      for (int l = 0; l < kBlock; ++l) sigma[k].v[l] = shells.state[element[l]].resultant[k];
    Block weighted[kShellResultantCount];
    const bool damped = shells.stiffness_damping_s > 0.0;
    for (std::size_t k = 0; k < kShellResultantCount; ++k) {
      sigma[k] += Block(dt_s) * resultant_rate[k];
      // The forces' resultants: + beta times their rates (beta K v), not stored.
      const Block loading = damped ? sigma[k] + Block(shells.stiffness_damping_s) * resultant_rate[k] : sigma[k];
      // B^T W sigma: the centre point's resultants (per unit length) weigh
      // with the area, the hourglass ones (per element) with one.
      weighted[k] = k < kShellMembraneHourglass ? loading * now.area : loading;
    }
    Block internal[24];
    shell::strain_transpose(now, weighted, internal);

    for (int l = 0; l < count; ++l) {
      const std::size_t e = element[l];
      if (mid.inverted.lane[l] || now.inverted.lane[l]) {
        ++tally.inverted;  // the resultants stay as they were
        keep_first(tally.first_failure, now.inverted.lane[l] ? inverted_shape(now, x_now, e, l)
                                                            : inverted_shape(mid, x_mid, e, l));
        out.force[e].fill(Vec3::Zero());
        out.moment[e].fill(Vec3::Zero());
        continue;
      }
      for (std::size_t k = 0; k < kShellResultantCount; ++k) shells.state[e].resultant[k] = sigma[k].v[l];
      // A NaN or infinity anywhere makes the sum one.
      double sum = 0.0;
      for (const Block& f : internal) sum += f.v[l];
      if (std::isfinite(sum)) {
        for (int i = 0; i < 4; ++i) {
          out.force[e][i] = global_reaction(now, internal[shell::ux(i)], internal[shell::uy(i)],
                                            internal[shell::uz(i)], l);
          out.moment[e][i] = global_reaction(now, internal[shell::rx(i)], internal[shell::ry(i)],
                                             internal[shell::rz(i)], l);
        }
      } else {
        ++tally.non_finite;
        keep_first(tally.first_failure, non_finite_loads(x_now, e, l));
        out.force[e].fill(Vec3::Zero());
        out.moment[e].fill(Vec3::Zero());
      }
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

double shell_element_stable_step(const ShellElements& shells, std::size_t element, const std::vector<Material>& materials,
                                 const NodeStore& nodes) {
  const std::array<Vec3, 4> x = corners(nodes, shells.nodes[element]);
  const double area = 0.5 * (x[2] - x[0]).cross(x[3] - x[1]).norm();  // m2
  double longest = 0.0;                                                // m
  for (int i = 0; i < 4; ++i) longest = std::max(longest, (x[(i + 1) % 4] - x[i]).norm());
  const Material& m = materials[shells.material[element]];
  const double c = std::sqrt(m.young / (m.density * (1.0 - m.poisson * m.poisson)));  // m/s
  const double undamped = area / longest / c;
  return undamped > 0.0 ? damped_stable_step(undamped, shells.stiffness_damping_s) : undamped;
}

double shell_stable_time_step(const ShellElements& shells, const std::vector<Material>& materials,
                              const NodeStore& nodes) {
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < shells.size(); ++e) dt = std::min(dt, shell_element_stable_step(shells, e, materials, nodes));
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
