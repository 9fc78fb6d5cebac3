// Spheres against walls made of facets, in the running step: a flat mesh
// must act exactly as the plane it lies in, wherever the sphere touches it
// and whichever edges and vertices it crosses, and every contact force on a
// sphere must come back, equal and opposite, on the wall's nodes.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>

#include "solver/contact/facet_contacts.hpp"
#include "support/scenarios.hpp"

namespace {

// An ore sphere (r 10 mm) thrown at the floor z = 0 with a sideways speed
// and spin, so that it slides, then rolls, over several facet edges and a
// vertex. The floor is a [[plane]] or a rigid plate of 25 mm facets whose
// upper face lies at z = 0.
std::string sphere_on_floor(bool facet_floor, const std::string& velocity, const std::string& spin) {
  const std::string floor =
      facet_floor ? R"(
[[shell_mesh]]
name = "floor"
shape = "plate"
material = "steel"
rigid = true
thickness = 0.004       # m: the upper face at z = 0
element_size = 0.025    # m
corner = [-0.1, -0.1, -0.002]
edge_a = [0.2, 0.0, 0.0]
edge_b = [0.0, 0.2, 0.0]
)"
                  : R"(
[[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)";
  return R"(
[run]
dt = 2e-6
end_time = 0.06
gravity = [0.0, 0.0, -9.81]
)" + gfem::test::kOreAndSteelToml + R"(
[[sphere]]
material = "ore"
radius = 0.01
position = [-0.0374, -0.0251, 0.0102]
velocity = )" + velocity + R"(
spin = )" + spin + "\n" + floor;
}

}  // namespace

TEST_CASE("a sphere bouncing and rolling over a flat facet mesh moves as it does on the plane", "[facet][validation]") {
  // Oblique impacts (sliding), and a sphere set down rolling across edges.
  const auto [velocity, spin] = GENERATE(table<std::string, std::string>({
      {"[2.0, 1.0, -1.0]", "[0.0, 0.0, 30.0]"},
      {"[0.5, 0.5, -0.3]", "[-50.0, 50.0, 0.0]"},
      {"[1.2, 0.7, 0.0]", "[-70.0, 120.0, 0.0]"},
  }));
  CAPTURE(velocity, spin);
  gfem::Simulation on_plane = gfem::test::simulation_from(gfem::test::scenario_from(sphere_on_floor(false, velocity, spin)));
  gfem::Simulation on_mesh = gfem::test::simulation_from(gfem::test::scenario_from(sphere_on_floor(true, velocity, spin)));
  REQUIRE(on_mesh.model().facets.size() == 64);
  const auto plane = gfem::test::track_sphere(on_plane, 0, 0.06);
  const auto mesh = gfem::test::track_sphere(on_mesh, 0, 0.06);
  REQUIRE(plane.t.size() == mesh.t.size());
  double largest_force = 0.0;
  for (const auto& f : plane.f) largest_force = std::max(largest_force, f.norm());
  REQUIRE(largest_force > 0.0);
  // The sphere crosses edges of the 25 mm facets (and, on the diagonal
  // paths, passes near vertices): the position varies continuously.
  const gfem::Vec3 travel = plane.x.back() - plane.x.front();
  CHECK(std::max(std::abs(travel.x()), std::abs(travel.y())) > 0.025);
  const auto worst = gfem::test::largest_difference(mesh, plane);
  CAPTURE(largest_force, worst.force, worst.position, worst.spin);
  // The closest point on a facet is computed differently from a plane's
  // signed distance, so the two agree to round-off, not to the bit.
  CHECK(worst.force < 1e-7 * largest_force);
  CHECK(worst.position < 1e-10);
  CHECK(worst.spin < 1e-6);
}

TEST_CASE("the contact force on a sphere rolling across facet edges has no jump", "[facet]") {
  // Set down at the static Hertz overlap, where the contact carries the
  // weight exactly, rolling without slip in x (v = w r): the force should stay
  // the weight. An edge or vertex that doubled or dropped the contact, or a
  // friction history lost on the way, would show as a step.
  const double r = 0.01, g = 9.81;
  const double e_star = 1.0 / ((1.0 - 0.2 * 0.2) / 6.25e10 + (1.0 - 0.29 * 0.29) / 2.1e11);
  const double mass = 2367.0 * 4.0 / 3.0 * M_PI * r * r * r;
  const double overlap = std::pow(3.0 * mass * g / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  std::string toml = sphere_on_floor(true, "[1.0, 0.0, 0.0]", "[0.0, 100.0, 0.0]");
  const std::string start = "position = [-0.0374, -0.0251, 0.0102]";
  toml.replace(toml.find(start), start.size(), fmt::format("position = [-0.0374, -0.025, {:.17g}]", r - overlap));
  std::string on_plane_toml = sphere_on_floor(false, "[1.0, 0.0, 0.0]", "[0.0, 100.0, 0.0]");
  on_plane_toml.replace(on_plane_toml.find(start), start.size(),
                        fmt::format("position = [-0.0374, -0.025, {:.17g}]", r - overlap));
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  gfem::Simulation reference = gfem::test::simulation_from(gfem::test::scenario_from(on_plane_toml));
  const auto track = gfem::test::track_sphere(sim, 0, 0.06);
  const auto plane = gfem::test::track_sphere(reference, 0, 0.06);
  const double weight = mass * g;
  double largest_normal_step = 0.0, largest_difference = 0.0;
  for (std::size_t n = 1; n < track.t.size(); ++n) {
    largest_normal_step = std::max(largest_normal_step, std::abs(track.f[n].z() - track.f[n - 1].z()));
    largest_difference = std::max(largest_difference, (track.f[n] - plane.f[n]).norm());
  }
  const double crossed = track.x.back().x() - track.x.front().x();
  CAPTURE(weight, overlap, largest_normal_step, largest_difference, crossed);
  CHECK(crossed > 0.05);  // two facet edges at least, and along y = -0.025 m, an edge itself
  CHECK(std::abs(track.f.front().z() - weight) < 1e-6 * weight);
  CHECK(largest_normal_step < 1e-6 * weight);
  // Rolling leaves a micro-slip friction force of ~1e-4 of the weight that
  // changes sign now and then; on the mesh it is the plane's, step for step.
  CHECK(largest_difference < 1e-9 * weight);
}

TEST_CASE("the forces on the wall's nodes balance the contact forces on the spheres at every step", "[facet]") {
  // A handful of spheres rain onto a plate, rigid (its nodes fixed; the
  // gather still writes the contact force each of them receives) or a
  // deforming shell clamped at its boundary.
  const bool rigid = GENERATE(true, false);
  CAPTURE(rigid);
  std::string toml = sphere_on_floor(true, "[0.5, 0.3, -1.0]", "[0.0, 0.0, 0.0]");
  if (!rigid) {
    toml.replace(toml.find("rigid = true"), 12, "rigid = false");
    toml += "\n[[shell_mesh.support]]\nnode_set = \"boundary\"\nfix = \"clamped\"\n";
  }
  toml += R"(
[[sphere_block]]
material = "ore"
radius = 0.008
lattice = "cubic"
min = [-0.06, -0.06, 0.03]
max = [0.06, 0.06, 0.07]
gap = 1e-3
velocity = [0.2, -0.1, -1.5]
)";
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  const auto& nodes = sim.model().nodes;
  std::uint64_t contact_steps = 0;
  for (int n = 0; n < 15000; ++n) {
    sim.step();
    gfem::Vec3 total = gfem::Vec3::Zero();
    double scale = 0.0;
    for (std::size_t v = 0; v < nodes.size(); ++v) {
      total += nodes.contact_force[v];
      scale += nodes.contact_force[v].norm();
    }
    if (sim.report().facet_contacts.touching > 0) ++contact_steps;
    if (total.norm() > 1e-12 * std::max(scale, 1.0)) {
      CAPTURE(n, total.norm(), scale);
      FAIL_CHECK("momentum is not balanced");
      break;
    }
  }
  CHECK(contact_steps > 1000);
  if (!rigid) {
    double largest_deflection = 0.0;  // the plate did deform: its nodes follow the spheres'
    for (std::size_t v = sim.model().spheres.size(); v < nodes.size(); ++v)
      largest_deflection = std::max(largest_deflection, std::abs(nodes.position[v].z() + 0.002));
    CHECK(largest_deflection > 0.0);
  }
}

TEST_CASE("spheres touch a shell from either side", "[facet]") {
  // The same impact from above and, mirrored (gravity and velocity up),
  // from below the plate: the contact surface lies half a thickness off the
  // mid-surface on both faces.
  const std::string above = sphere_on_floor(true, "[0.5, 0.2, -1.0]", "[0.0, 0.0, 0.0]");
  std::string below = above;
  below.replace(below.find("gravity = [0.0, 0.0, -9.81]"), 27, "gravity = [0.0, 0.0, 9.81]");
  below.replace(below.find("position = [-0.0374, -0.0251, 0.0102]"), 37, "position = [-0.0374, -0.0251, -0.0142]");
  below.replace(below.find("velocity = [0.5, 0.2, -1.0]"), 27, "velocity = [0.5, 0.2, 1.0]");
  gfem::Simulation up = gfem::test::simulation_from(gfem::test::scenario_from(above));
  gfem::Simulation down = gfem::test::simulation_from(gfem::test::scenario_from(below));
  const auto a = gfem::test::track_sphere(up, 0, 0.02);
  const auto b = gfem::test::track_sphere(down, 0, 0.02);
  double largest = 0.0, worst = 0.0;
  for (std::size_t n = 0; n < a.t.size(); ++n) {
    largest = std::max(largest, a.f[n].norm());
    // Mirror in the plate's mid-plane z = -0.002.
    const gfem::Vec3 mirrored(b.x[n].x(), b.x[n].y(), -0.004 - b.x[n].z());
    worst = std::max(worst, (mirrored - a.x[n]).norm());
    CHECK(b.f[n].z() == Approx(-a.f[n].z()).margin(1e-9 * std::max(1.0, largest)));
  }
  CAPTURE(largest, worst);
  CHECK(largest > 1.0);  // it did bounce
  CHECK(worst < 1e-10);
}

TEST_CASE("a facet contact's moments balance about any point: the wall takes the friction's moment about its "
          "mid-surface", "[facet][shell]") {
  // One sphere pressed into a thick shell plate while it slides across it:
  // the friction force acts on the contact surface, half a thickness off the
  // mid-surface the shell's nodes carry, so their rotations must take its
  // moment. Summed over the sphere's node and the facet's corners,
  // x cross f + torque must vanish for any thickness and either face.
  const double thickness = GENERATE(0.002, 0.01, 0.03);  // m
  const double side = GENERATE(1.0, -1.0);                // above or below the plate
  CAPTURE(thickness, side);
  const double radius = 0.01, overlap = 2e-4;             // m
  const double centre_z = side * (0.5 * thickness + radius - overlap);
  const double start_z = side * (0.5 * thickness + radius + 1e-3);  // the input refuses initial overlaps
  const std::string toml = "[run]\ndt = 1e-6\nend_time = 1e-6\n" + gfem::test::kOreAndSteelToml + fmt::format(R"(
[[sphere]]
material = "ore"
radius = {}
position = [0.0113, -0.0071, {}]
velocity = [0.8, 0.3, 0.0]
spin = [5.0, -3.0, 2.0]

[[shell_mesh]]
name = "plate"
shape = "plate"
material = "steel"
thickness = {}
element_size = 0.05
corner = [-0.05, -0.05, 0.0]
edge_a = [0.1, 0.0, 0.0]
edge_b = [0.0, 0.1, 0.0]
)",
                                                                                                         radius, start_z,
                                                                                                         thickness);
  gfem::Scenario scenario = gfem::test::scenario_from(toml);
  gfem::Model& model = scenario.model;
  REQUIRE(model.spheres.size() == 1);
  model.nodes.position[model.spheres.node[0]].z() = centre_z;
  const gfem::Vec3 centre = model.nodes.position[model.spheres.node[0]];
  gfem::FacetContactList list;
  for (std::uint32_t f = 0; f < model.facets.size(); ++f) {
    list.resize(list.size() + 1);
    list.pairs.first.back() = 0;
    list.pairs.second.back() = f;
    list.pairs.key.back() = gfem::pair_key(model.spheres.id[0], f);
  }
  list.sphere_start = {0, list.size()};
  const gfem::ContactTally tally = gfem::compute_facet_contacts(model, list, 1e-6, 0, 1);
  REQUIRE(tally.touching == 1);
  gfem::FacetIncidence incidence;
  gfem::build_facet_incidence(incidence, list, model);
  gfem::Vec3 total_force = gfem::Vec3::Zero(), total_moment = gfem::Vec3::Zero();
  gfem::Vec3 friction_on_sphere = gfem::Vec3::Zero();
  for (std::size_t v = 0; v < model.nodes.size(); ++v) {
    gfem::Vec3 force = gfem::Vec3::Zero(), torque = gfem::Vec3::Zero();
    gfem::add_facet_records(incidence, list, v, force, torque);
    total_force += force;
    total_moment += model.nodes.position[v].cross(force) + torque;
    if (v == model.spheres.node[0]) friction_on_sphere = gfem::Vec3(force.x(), force.y(), 0.0);
  }
  // The scale of the moments: the friction force times the lever arms.
  const double scale = friction_on_sphere.norm() * (radius + thickness + centre.norm());
  CAPTURE(friction_on_sphere.norm(), total_force.norm(), total_moment.norm(), scale);
  REQUIRE(friction_on_sphere.norm() > 0.0);
  CHECK(total_force.norm() < 1e-12 * scale / radius);
  CHECK(total_moment.norm() < 1e-12 * scale);
}
