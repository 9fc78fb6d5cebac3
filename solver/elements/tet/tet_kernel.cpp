#include "solver/elements/tet/tet_kernel.hpp"

#include <cmath>

#include "solver/elements/tet/tet_geometry.hpp"
#include "solver/elements/tet/tet_stress.hpp"
#include "solver/integration/stable_time_step.hpp"

namespace gfem {

namespace {

std::array<Vec3, 4> corners(const NodeStore& nodes, const std::array<std::uint32_t, 4>& n) {
  return {nodes.position[n[0]], nodes.position[n[1]], nodes.position[n[2]], nodes.position[n[3]]};
}

// sum_a p_a (x) g_a: the gradient of the linear field with nodal values p_a.
Mat3 field_gradient(const std::array<Vec3, 4>& p, const std::array<Vec3, 4>& g) {
  Mat3 h = Mat3::Zero();
  for (int a = 0; a < 4; ++a) h += p[a] * g[a].transpose();
  return h;
}

// Why element e was skipped: its signed volume, reported against the corner
// farthest through its opposite face (the smallest signed altitude
// 3 V / A_a, the first corner when the element is flat).
FailureRecord inverted_shape(const TetShape& s, const std::array<Vec3, 4>& x, std::size_t e) {
  FailureRecord r;
  r.kind = FailureKind::element_inverted;
  r.order = e;
  r.index = static_cast<std::uint32_t>(e);
  r.position = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  r.value = s.volume;
  r.limit = s.volume;
  r.other = 0;
  double smallest = 0.0;
  for (std::uint32_t a = 0; a < 4; ++a) {
    const Vec3& p = x[(a + 1) % 4];
    const double twice_area = (x[(a + 2) % 4] - p).cross(x[(a + 3) % 4] - p).norm();
    const double altitude = twice_area > 0.0 ? 6.0 * s.volume / twice_area : 0.0;
    if (a == 0 || altitude < smallest) {
      smallest = altitude;
      r.other = a;
    }
  }
  return r;
}

FailureRecord non_finite_loads(const std::array<Vec3, 4>& x, std::size_t e) {
  FailureRecord r;
  r.kind = FailureKind::element_non_finite;
  r.order = e;
  r.index = static_cast<std::uint32_t>(e);
  r.position = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  return r;
}

// The velocity gradient grad v(n-1/2) of element e on the geometry its
// rates live on: the mid-step x(n) - dt/2 v(n-1/2) for the finite
// formulations, where a rigid rotation's chord velocities have an exactly
// skew gradient (Cayley), so it neither strains nor damps; the reference
// for the linear one, whose forces are K u and K v there.
Mat3 velocity_gradient(const TetElements& tets, std::size_t e, const NodeStore& nodes, const std::array<Vec3, 4>& x,
                       double dt_s) {
  std::array<Vec3, 4> v;
  for (int a = 0; a < 4; ++a) v[a] = nodes.velocity[tets.nodes[e][a]];
  if (tets.formulation[e] == TetFormulation::linear) return field_gradient(v, tets.reference[e].gradient);
  std::array<Vec3, 4> mid;
  for (int a = 0; a < 4; ++a) mid[a] = x[a] - 0.5 * dt_s * v[a];
  return field_gradient(v, tet_shape(mid).gradient);
}

// The new stress of element e (not stored); l is the velocity gradient
// (read by the updated Lagrangian only).
Mat3 element_stress(const TetElements& tets, std::size_t e, const Lame& c, const std::array<Vec3, 4>& x,
                    const Mat3& l, double dt_s) {
  const TetReference& ref = tets.reference[e];
  switch (tets.formulation[e]) {
    case TetFormulation::updated_lagrangian:
      return hughes_winget_update(tensor_of(tets.state[e].stress), l, dt_s, c);
    case TetFormulation::almansi:
    case TetFormulation::linear: {
      std::array<Vec3, 4> u;
      for (int a = 0; a < 4; ++a) u[a] = x[a] - ref.position[a];
      const Mat3 h = field_gradient(u, ref.gradient);
      if (tets.formulation[e] == TetFormulation::almansi) return almansi_stress(Mat3::Identity() + h, c);
      return linear_stress(h, c);
    }
  }
  return Mat3::Zero();  // not reached: the switch is exhaustive
}

}  // namespace

void add_tet_lumped_mass(const TetElements& tets, const std::vector<Material>& materials, NodeStore& nodes) {
  for (std::size_t e = 0; e < tets.size(); ++e) {
    const double corner_mass = materials[tets.material[e]].density * tets.reference[e].volume / 4.0;  // kg
    for (const std::uint32_t n : tets.nodes[e]) nodes.mass[n] += corner_mass;
  }
}

ElementTally tet_internal_forces(TetElements& tets, const std::vector<Material>& materials, const NodeStore& nodes,
                                 double dt_s, std::size_t begin, std::size_t end, TetCornerLoads& out) {
  ElementTally tally;
  // Lame's constants of the last material seen: a mesh is mostly one.
  std::size_t lame_material = materials.size();
  Lame c;
  for (std::size_t e = begin; e < end; ++e) {
    std::array<Vec3, 4>& loads = out.force[e];
    for (Vec3& f : loads) f.setZero();
    const std::array<Vec3, 4> x = corners(nodes, tets.nodes[e]);
    const TetShape now = tet_shape(x);
    if (!(now.volume > 0.0)) {  // NaN too
      ++tally.inverted;
      keep_first(tally.first_failure, inverted_shape(now, x, e));
      continue;
    }
    if (tets.material[e] != lame_material) c = lame(materials[lame_material = tets.material[e]]);
    const bool damped = tets.stiffness_damping_s > 0.0;
    const bool needs_rate = damped || tets.formulation[e] == TetFormulation::updated_lagrangian;
    const Mat3 l = needs_rate ? velocity_gradient(tets, e, nodes, x, dt_s) : Mat3::Zero();
    const Mat3 stress = element_stress(tets, e, c, x, l, dt_s);
    // beta C : D, the stiffness-proportional part of C = alpha M + beta K:
    // it loads the nodes and is not stored (it is no elastic history).
    Mat3 damped_stress;
    if (damped) damped_stress = stress + tets.stiffness_damping_s * isotropic_stress(c, 0.5 * (l + l.transpose()));
    const Mat3& force_stress = damped ? damped_stress : stress;
    // The forces act on x(n), the linear formulation's on the reference.
    const bool on_reference = tets.formulation[e] == TetFormulation::linear;
    const double volume = on_reference ? tets.reference[e].volume : now.volume;
    const std::array<Vec3, 4>& gradient = on_reference ? tets.reference[e].gradient : now.gradient;
    bool finite = force_stress.allFinite();
    for (int a = 0; a < 4; ++a) {
      loads[a] = -volume * (force_stress * gradient[a]);  // minus the internal force
      finite = finite && loads[a].allFinite();
    }
    if (!finite) {
      for (Vec3& f : loads) f.setZero();
      ++tally.non_finite;
      keep_first(tally.first_failure, non_finite_loads(x, e));
      continue;
    }
    tets.state[e].stress = voigt_of(stress);
  }
  return tally;
}

double tet_element_stable_step(const TetElements& tets, std::size_t element, const std::vector<Material>& materials,
                               const NodeStore& nodes) {
  const double undamped = tet_stable_length(corners(nodes, tets.nodes[element])) /
                          dilatational_wave_speed(materials[tets.material[element]]);
  return undamped > 0.0 ? damped_stable_step(undamped, tets.stiffness_damping_s) : undamped;
}

}  // namespace gfem
