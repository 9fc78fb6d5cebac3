// Copies of the model for frames and VTK files: what a FrameData holds is
// the model's state, with contacts counted and forces as the contact law
// gives them.
#include <catch2/catch.hpp>

#include <cmath>

#include "../support/scenarios.hpp"
#include "render/frame_capture.hpp"
#include "solver/elements/shell_quad.hpp"

using namespace gfem;
using namespace gfem::test;

namespace {

// Two ore spheres pressed together by 0.2 mm and a third resting 0.1 mm
// into a steel floor, at rest, without gravity.
const std::string kPressedSpheres = R"([run]
dt = 1e-7
end_time = 1e-7
initial_overlap_tolerance = 0.05
)" + kOreAndSteelToml + R"(
[[sphere]]
material = "ore"
radius = 0.01
position = [0.0, 0.0, 0.1]

[[sphere]]
material = "ore"
radius = 0.01
position = [0.0198, 0.0, 0.1]

[[sphere]]
material = "ore"
radius = 0.01
position = [0.5, 0.0, 0.0099]

[[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)";

}  // namespace

TEST_CASE("the layers of a close-packed block are its hcp layers", "[render]") {
  // Radius 5 mm, gap 0.1 mm: pitch a = 10.1 mm, layers a sqrt(2/3) apart.
  const Scenario s = scenario_from(frictional_grains_toml("0.01", "[0.05, 0.05, 0.05]"));
  const double a = 2 * 0.005 + 1e-4;
  const double layer_spacing = a * std::sqrt(2.0 / 3.0);
  const auto expected_layers = static_cast<std::uint32_t>(std::floor((0.05 - 2 * 0.005) / layer_spacing)) + 1;
  const std::vector<std::uint32_t> layer = render::initial_layers(s.model, s.model.gravity);
  const render::FrameCapture capture(s.model, s.model.gravity, false);
  CHECK(capture.layer_count() == expected_layers);
  for (std::size_t i = 0; i < s.model.spheres.size(); ++i) {
    const double z = s.model.nodes.position[s.model.spheres.node[i]].z();
    CAPTURE(i, z);
    CHECK(layer[i] == static_cast<std::uint32_t>(std::lround((z - 0.005) / layer_spacing)));
  }
}

TEST_CASE("a capture counts each sphere's touching contacts and gives the Hertz force of a pressed pair",
          "[render]") {
  const Scenario s = scenario_from(kPressedSpheres);
  const render::FrameCapture capture(s.model, s.model.gravity, true);
  Simulation sim = simulation_from(s);
  sim.step();
  SynchronisedState state;
  sim.synchronised(state);
  const render::FrameData frame = capture.capture(sim, state, 0);

  CHECK(frame.step == 0);
  CHECK(frame.time == 0.0);
  REQUIRE(frame.particles.size() == 3);
  CHECK(frame.particles.contacts == std::vector<std::uint32_t>{1, 1, 1});
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3& x = state.position[sim.model().spheres.node[i]];
    CHECK(frame.particles.position[i] == render::Point3{x.x(), x.y(), x.z()});
  }

  // Hertz at rest: F = 4/3 E* sqrt(R*) delta^1.5, E* = E / (2 (1 - nu^2)), R* = R / 2.
  REQUIRE(frame.contacts.size() == 1);
  CHECK(frame.contacts.pair[0] == std::array<std::uint32_t, 2>{0, 1});
  const double e_star = 6.25e10 / (2.0 * (1.0 - 0.2 * 0.2));
  const double expected_n = 4.0 / 3.0 * e_star * std::sqrt(0.005) * std::pow(0.0002, 1.5);
  CHECK(frame.contacts.normal_force[0] == Approx(expected_n).epsilon(1e-9));

  // Love-Weber of sphere 0: the pair's force f along -x at b = (r - delta/2) +x:
  // sigma_xx = -(r - delta/2) F / V (compression negative).
  const double volume = 4.0 / 3.0 * M_PI * std::pow(0.01, 3);
  CHECK(frame.particles.stress[0][0] == Approx(-(0.01 - 0.0001) * expected_n / volume).epsilon(1e-9));
}

TEST_CASE("a capture of shell walls gives each facet its element's largest von Mises stress", "[render]") {
  const Scenario s = scenario_from(frictional_grains_toml("0.002", "[0.02, 0.02, 0.02]") + R"(
[[material]]
name = "steel"
young = 2.1e11
poisson = 0.3
density = 7.86e5

[[interaction]]
materials = ["grain", "steel"]
normal = "hertz"
restitution = 0.6
friction = 0.4

[[shell_mesh]]
name = "plate"
shape = "plate"
material = "steel"
thickness = 0.002
element_size = 0.02
corner = [-0.01, -0.01, -0.002]
edge_a = [0.04, 0.0, 0.0]
edge_b = [0.0, 0.04, 0.0]

[[shell_mesh.support]]
node_set = "boundary"
fix = "pinned"
)");
  const render::FrameCapture capture(s.model, s.model.gravity, false);
  Simulation sim = simulation_from(s);
  SynchronisedState state;
  for (int n = 0; n < 100; ++n) sim.step();
  sim.synchronised(state);
  const render::FrameData frame = capture.capture(sim, state, 99);
  const Model& m = sim.model();
  REQUIRE(frame.walls.size() == m.facets.size());
  REQUIRE(gfem::shell_elements(m).size() == m.facets.size());
  double largest = 0.0;
  for (std::size_t e = 0; e < gfem::shell_elements(m).size(); ++e) {
    const ShellStress stress = shell_stress(gfem::shell_elements(m), e, m.materials);
    const double expected = std::max({stress.von_mises[0], stress.von_mises[1], stress.von_mises[2]});
    CAPTURE(e);
    CHECK(frame.walls.von_mises[e] == expected);
    largest = std::max(largest, expected);
  }
  CHECK(largest > 0.0);  // the plate bends under its own weight
  // Displacements are from t = 0: the pinned boundary has not moved.
  double boundary_motion = 0.0, largest_motion = 0.0;
  for (std::size_t i = 0; i < frame.walls.position.size(); ++i) {
    const auto& d = frame.walls.displacement[i];
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    largest_motion = std::max(largest_motion, length);
    const auto& x = frame.walls.position[i];
    if (std::abs(x[0] + 0.01) < 1e-9 || std::abs(x[1] + 0.01) < 1e-9) boundary_motion = std::max(boundary_motion, d[2]);
  }
  CHECK(boundary_motion == 0.0);
  CHECK(largest_motion > 0.0);
}
