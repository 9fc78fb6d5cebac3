// An elastic meshed sphere pressed on a rigid plane against Hertz (issue 12
// section 6, docs/solids.md "Validation"): a Gmsh sphere of tetrahedra rests
// on a plane under a scaled-up gravity (the load F = m g, no point load that
// would make a second contact of its own), brought to rest by dynamic
// relaxation (mass damping, run until the kinetic energy is small), through
// the real step: node-to-surface penalty contact, the
// explicit update. Its contact radius and the approach of a point on the
// axis are compared with the closed forms derived in
// tests/support/solid_contact.hpp (namespace hertz).
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "support/solid_contact.hpp"
#include "solver/elements/element_kinds.hpp"
#include "support/scenarios.hpp"

namespace {

using namespace gfem::test::solid_contact;
using gfem::Vec3;

// Rubber-like E = 1e7 Pa, nu = 0.3, rho = 1000 kg/m3; sphere radius R.
constexpr double kYoung = 1e7, kPoisson = 0.3, kDensity = 1000.0, kRadius = 0.1;

struct Setup {
  double element_size = 0.0;      // m, Gmsh's target edge
  double contact_ratio = 0.0;     // a / R the load is chosen for
  double probe_depth_in_a = 2.0;  // depth of the approach's probe point, in contact radii a
};

// The sphere resting on the plane z = 0, touching it at its lowest point at
// t = 0, under a gravity g chosen so that the exact sphere's weight gives
// the asked a / R (the load compared below is the mesh's own m g).
// - `linear` tetrahedra: Hertz's solution is linear elasticity (p0 / E* is
//   2 a / (pi R) = 0.13 at a / R = 0.2, a strain the other formulations
//   would add their geometric terms to).
// - contact_penalty 0.3, the stiffest allowed: the penalty's compliance is
//   subtracted below, and stiffer springs make less of it.
// - mass damping alpha = 0.6 omega_1, omega_1 = sqrt(k_H / m) the bounce of
//   the sphere on its Hertz spring k_H = dF / d delta = 3 F / (2 delta):
//   tried 0.4, 0.6, 1 and 2 omega_1; the slowest mode left is the rocking on
//   the faceted surface, far below omega_1, which 2 omega_1 overdamps (40 000
//   steps instead of 4 600). No stiffness damping: beta large enough to
//   damp the sphere's own modes (beta ~ 0.1 R / c_s) shortens the stable
//   step by xi = beta omega_max / 2 (docs/solids.md), 4 times here.
// - frictionless (Hertz's assumption); restitution 0.5 damps the contact.
std::string pressing_toml(const Setup& setup, double dt) {
  const hertz::SphereOnPlane h = hertz::for_contact_ratio(kRadius, kYoung, kPoisson, setup.contact_ratio);
  const double mass = kDensity * 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius;
  const double gravity = h.force / mass;
  const double omega_1 = std::sqrt(1.5 * h.force / h.approach / mass);
  return fmt::format(R"([run]
dt = {}
end_time = 1.0
gravity = [0.0, 0.0, {}]
mass_damping = {}

[[material]]
name = "rubber"
young = {}
poisson = {}
density = {}

[[interaction]]
materials = ["rubber", "rubber"]
normal = "hertz"
restitution = 0.5
friction = 0.0

[[plane]]
material = "rubber"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[solid_mesh]]
name = "ball"
shape = "sphere"
material = "rubber"
formulation = "linear"
centre = [0.0, 0.0, {}]
radius = {}
element_size = {}
contact_penalty = 0.3
)",
                     dt, -gravity, 0.6 * omega_1, kYoung, kPoisson, kDensity, kRadius, kRadius, setup.element_size);
}

struct Pressed {
  hertz::SphereOnPlane expected;       // for the mesh's weight
  double weight = 0.0;                 // N, m g of the mesh
  double contact_force = 0.0;          // N, the plane's on the sphere at the end
  double kinetic_ratio = 0.0;          // kinetic energy / (F delta) at the end
  int touching = 0;                    // nodes on the plane
  double contact_radius_in = 0.0;      // m, the outermost node that carries force
  double contact_radius_out = 0.0;     // m, the innermost node of the lower surface that carries none
  double contact_radius_moment = 0.0;  // m, sqrt(5/2 sum f r^2 / sum f): a for Hertz's pressure
  double pole_penetration = 0.0;       // m, of the lowest node into the plane
  double penalty_compliance = 0.0;     // m, F_pole / k_pole of that node
  double probe_depth = 0.0;            // m, the probe node's depth (its z at t = 0)
  double probe_offset = 0.0;           // m, its distance from the axis at t = 0
  double probe_approach = 0.0;         // m, how much nearer the plane it came
  double centre_approach = 0.0;        // m, the same for the node nearest the centre
  std::uint64_t steps = 0;
  std::uint32_t tetrahedra = 0;
};

double kinetic_energy(const gfem::NodeStore& nodes, Body b) {
  double e = 0.0;
  for (std::uint32_t v = b.first; v < b.first + b.count; ++v) e += 0.5 * nodes.mass[v] * nodes.velocity[v].squaredNorm();
  return e;
}

// Dynamic relaxation: steps until the kinetic energy is below 1e-6 of
// F delta (a displacement amplitude of about 1e-3 delta) and the plane
// carries the weight to 1e-4, checked every 100 steps.
void relax(gfem::Simulation& sim, Body ball, Pressed& out) {
  const auto& nodes = sim.model().nodes;
  const double work = out.weight * out.expected.approach;  // J, the scale of the energy stored
  constexpr std::uint64_t kMaxSteps = 100000;
  while (sim.steps() < kMaxSteps) {
    for (int k = 0; k < 100; ++k) sim.step();
    out.kinetic_ratio = kinetic_energy(nodes, ball) / work;
    out.contact_force = contact_force_on(nodes, ball).z();
    if (out.kinetic_ratio < 1e-6 && std::abs(out.contact_force / out.weight - 1.0) < 1e-4) break;
  }
  out.steps = sim.steps();
}

// The contact's radii about its centre (the force-weighted mean of the
// touching nodes), and the lowest node's penetration and F / k.
void measure_contact(const gfem::Simulation& sim, Body ball, const std::vector<Vec3>& reference, Pressed& out) {
  const auto& nodes = sim.model().nodes;
  Vec3 centre = Vec3::Zero();
  for (std::uint32_t v = ball.first; v < ball.first + ball.count; ++v) centre += nodes.contact_force[v].z() * nodes.position[v];
  centre /= out.contact_force;
  const auto radial = [&](const Vec3& x) { return std::hypot(x.x() - centre.x(), x.y() - centre.y()); };
  out.contact_radius_out = kRadius;
  std::uint32_t pole = ball.first;
  for (std::uint32_t v = ball.first; v < ball.first + ball.count; ++v) {
    const Vec3& x0 = reference[v - ball.first];
    const bool on_surface = std::abs((x0 - Vec3(0.0, 0.0, kRadius)).norm() - kRadius) < 1e-9;
    const double force = nodes.contact_force[v].z(), r = radial(nodes.position[v]);
    if (force > 0.0) {
      ++out.touching;
      out.contact_radius_in = std::max(out.contact_radius_in, r);
      out.contact_radius_moment += force * r * r;
    } else if (on_surface && x0.z() < kRadius) {
      out.contact_radius_out = std::min(out.contact_radius_out, r);
    }
    if (nodes.position[v].z() < nodes.position[pole].z()) pole = v;
  }
  // integral of r^2 p0 sqrt(1 - r^2/a^2) 2 pi r dr = (2/5) a^2 F
  out.contact_radius_moment = std::sqrt(2.5 * out.contact_radius_moment / out.contact_force);
  out.pole_penetration = -nodes.position[pole].z();
  const auto& contact_nodes = sim.model().contact_nodes;
  for (std::size_t k = 0; k < contact_nodes.size(); ++k)
    if (contact_nodes.node[k] == pole)  // against a plane m* = m_node: k = m lambda
      out.penalty_compliance = nodes.contact_force[pole].z() / (nodes.mass[pole] * contact_nodes.penalty_eigenvalue[k]);
}

// The index (into `reference`) of the point nearest `target`.
std::size_t nearest(const std::vector<Vec3>& reference, const Vec3& target) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < reference.size(); ++k)
    if ((reference[k] - target).norm() < (reference[best] - target).norm()) best = k;
  return best;
}

Pressed press(const Setup& setup) {
  // Parse once to learn the stable step of the elements and of the penalty
  // springs, then run at 0.8 of the combined 2 / sqrt(lambda_mesh + lambda_c).
  const gfem::Scenario trial = gfem::test::scenario_from(pressing_toml(setup, 1e-9));
  const double element_step = trial.time_step.element_step[gfem::kind_index<gfem::TetKind>];
  const double penalty_step = trial.time_step.contact_penalty_step;
  const double dt = 0.8 * 2.0 / std::hypot(2.0 / element_step, 2.0 / penalty_step);
  const gfem::Scenario s = gfem::test::scenario_from(pressing_toml(setup, dt));
  gfem::Simulation sim = gfem::test::simulation_from(s);
  const Body ball = body_of(s, 0);
  const auto& nodes = sim.model().nodes;
  const std::vector<Vec3> reference(nodes.position.begin() + ball.first, nodes.position.begin() + ball.first + ball.count);
  Pressed out;
  out.tetrahedra = s.walls.at(0).element_count;
  out.weight = mass_of(nodes, ball) * std::abs(s.model.gravity.z());
  out.expected = hertz::sphere_on_plane(kRadius, kYoung, kPoisson, out.weight);
  relax(sim, ball, out);
  measure_contact(sim, ball, reference, out);
  const std::size_t probe = nearest(reference, {0.0, 0.0, setup.probe_depth_in_a * out.expected.contact_radius});
  const std::size_t middle = nearest(reference, {0.0, 0.0, kRadius});
  out.probe_depth = reference[probe].z();
  out.probe_offset = reference[probe].head<2>().norm();
  out.probe_approach = reference[probe].z() - nodes.position[ball.first + probe].z();
  out.centre_approach = reference[middle].z() - nodes.position[ball.first + middle].z();
  return out;
}

// The approach of the probe with the penalty springs' own compliance (the
// lowest node's F / k) taken out: the body's compression between the
// contact's centre and the probe.
double body_approach(const Pressed& p) { return p.probe_approach - p.penalty_compliance; }

// The suite's case, a / R = 0.2 on elements of 0.2 R (2594 tetrahedra, 7
// touching nodes; the fine meshes are in bench/hertz.sh), run once for the
// two test cases below (2.4 s in Release).
const Setup kSuite{.element_size = 0.2 * kRadius, .contact_ratio = 0.2};
const Pressed& suite_case() {
  static const Pressed p = press(kSuite);
  return p;
}

}  // namespace

TEST_CASE("a meshed elastic sphere pressed on a rigid plane touches over Hertz's contact radius",
          "[hertz][solid][validation]") {
  const Pressed& p = suite_case();
  const double a = p.expected.contact_radius, h = kSuite.element_size;
  CAPTURE(p.tetrahedra, p.steps, p.kinetic_ratio, p.weight, p.contact_force, p.touching);
  CAPTURE(a, p.contact_radius_in, p.contact_radius_out, p.contact_radius_moment, h);
  REQUIRE(std::abs(p.contact_force / p.weight - 1.0) < 1e-4);  // at rest on the plane
  REQUIRE(p.touching >= 3);
  // The edge lies between the last node that carries force and the first
  // that does not, each known to a node spacing h.
  CHECK(p.contact_radius_in - h <= a);
  CHECK(a <= p.contact_radius_out + h);
  // Hertz's pressure has sum f r^2 = (2/5) a^2 F; the nodes sample it at
  // spacing h: a to within half a spacing.
  CHECK(std::abs(p.contact_radius_moment - a) < 0.5 * h);
}

TEST_CASE("a meshed elastic sphere pressed on a rigid plane approaches it as Hertz's half-space does",
          "[hertz][solid][validation]") {
  const Pressed& p = suite_case();
  const double z = p.probe_depth, a = p.expected.contact_radius;
  const double expected = hertz::axial_compression(p.expected, z);
  // The derivation's own check: the whole axis gives Hertz's approach.
  REQUIRE(hertz::axial_compression(p.expected, 1e6 * kRadius) == Approx(p.expected.approach).epsilon(1e-6));
  // The same force spread over the contact radius the mesh made (its
  // moment radius): near the contact the compression goes as 1 / a.
  const double spread = hertz::axial_compression(hertz::spread_over(p.expected, p.contact_radius_moment), z);
  // The tolerance. The probe node lies a distance r off the axis (its depth
  // z is its own): for the remote, point-load part of the field, u_z ~
  // 2 (1 - nu) / rho + z^2 / rho^3 (Boussinesq, rho^2 = z^2 + r^2) changes by
  // (2.5 - nu) / (3 - 2 nu) (r / z)^2 < (r / z)^2 of itself, and that part is
  // below delta. The sphere is not the half-space (its free surface and the
  // weight below the probe): an error of order (a / R)(z / R).
  const double off_axis = std::pow(p.probe_offset / z, 2) * p.expected.approach / expected;
  const double tolerance = off_axis + a / kRadius * z / kRadius;
  const double measured = body_approach(p);
  CAPTURE(p.tetrahedra, p.steps, z, p.probe_offset, p.expected.approach, expected, spread, p.probe_approach, measured,
          p.pole_penetration, p.penalty_compliance, tolerance);
  REQUIRE(std::abs(p.contact_force / p.weight - 1.0) < 1e-4);
  // The body's approach is the half-space's under the load the contact
  // carries, and Hertz's within what the mesh's contact radius changes.
  CHECK(std::abs(measured / spread - 1.0) < tolerance);
  CHECK(std::abs(measured / expected - 1.0) < tolerance + std::abs(spread / expected - 1.0));
  // The penalty spring's compliance is the lowest node's penetration (the
  // plane is rigid), and it is what separates the two approaches.
  CHECK(p.pole_penetration == Approx(p.penalty_compliance).epsilon(1e-6));
}

// bench/hertz.sh: the same on finer meshes, printed as measured / closed form.
TEST_CASE("Hertz sphere on a plane, fine meshes", "[.][hertz_bench]") {
  // (h / R, a / R): refinement at a / R = 0.2, then a / R = 0.15.
  const auto [h_over_r, ratio] = GENERATE(table<double, double>({{0.2, 0.2}, {0.15, 0.2}, {0.1, 0.2}, {0.075, 0.2},
                                                                 {0.1, 0.15}, {0.075, 0.15}}));
  const Setup setup{.element_size = h_over_r * kRadius, .contact_ratio = ratio};
  const Pressed p = press(setup);
  const double a = p.expected.contact_radius, delta = p.expected.approach;
  const double expected = hertz::axial_compression(p.expected, p.probe_depth);
  const double spread = hertz::axial_compression(hertz::spread_over(p.expected, p.contact_radius_moment), p.probe_depth);
  const double boussinesq = 2.0 * (3.0 - 2.0 * kPoisson) / (3.0 * std::numbers::pi * (1.0 - kPoisson)) * a / kRadius;
  fmt::print(
      "a/R {:.2f} h/R {:.3f} tets {:6} steps {:5} touching {:3} | a_H {:.4f} m: edge [{:.4f}, {:.4f}] ({:+.3f}, {:+.3f} a), "
      "moment {:.4f} ({:+.3f}) | delta_H {:.3e} m, penalty F/k {:.3e} ({:.3f} delta) | probe z {:.3f} a, off axis {:.2f} a: "
      "body approach / closed form {:.4f} (with the penalty {:.4f}; / the same over the moment radius {:.4f}) | centre: body approach / delta_H {:.4f}, half-space "
      "estimate 1 - {:.3f} = {:.4f}\n",
      a / kRadius, h_over_r, p.tetrahedra, p.steps, p.touching, a, p.contact_radius_in, p.contact_radius_out,
      p.contact_radius_in / a - 1.0, p.contact_radius_out / a - 1.0, p.contact_radius_moment, p.contact_radius_moment / a - 1.0,
      delta, p.penalty_compliance, p.penalty_compliance / delta, p.probe_depth / a, p.probe_offset / a,
      body_approach(p) / expected, p.probe_approach / expected, body_approach(p) / spread, (p.centre_approach - p.penalty_compliance) / delta, boussinesq,
      1.0 - boussinesq);
  std::fflush(stdout);
  CHECK(std::abs(p.contact_force / p.weight - 1.0) < 1e-4);
}
