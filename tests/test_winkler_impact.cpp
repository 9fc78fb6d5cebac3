// The Winkler law F = k_n V in a real impact: the force follows the lens
// volume of the overlap, and the calibrated dashpot gives back the input e.
#include <catch2/catch.hpp>

#include <cmath>

#include "solver/contact/overlap_volume.hpp"
#include "support/scenarios.hpp"

namespace {

std::string head_on(double restitution) {
  return R"(
[run]
dt = 2e-8
end_time = 2e-4

[[material]]
name = "glass"
young = 4.8e10
poisson = 0.2
density = 2800.0

[[interaction]]
materials = ["glass", "glass"]
normal = "winkler"
stiffness = 1e15   # N/m3
restitution = )" + std::to_string(restitution) + R"(
friction = 0.0

[[sphere]]
material = "glass"
radius = 0.01
position = [-0.0102, 0.0, 0.0]
velocity = [2.0, 0.0, 0.0]

[[sphere]]
material = "glass"
radius = 0.006
position = [0.0062, 0.0, 0.0]
velocity = [-2.0, 0.0, 0.0]
)";
}

}  // namespace

TEST_CASE("a Winkler contact pushes with k_n times the lens volume", "[contact][winkler]") {
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(head_on(1.0)));
  gfem::SynchronisedState state;
  int compared = 0;
  for (int n = 0; n < 10000; ++n) {
    sim.step();
    sim.synchronised(state);
    const double d = (state.position[1] - state.position[0]).norm();
    const double volume = gfem::sphere_lens_volume(0.01, 0.006, d);
    if (volume == 0.0) continue;
    // Elastic (e = 1): no dashpot, so the force is the spring's alone.
    CHECK(sim.model().nodes.contact_force[1].x() == Approx(1e15 * volume).epsilon(1e-9));
    ++compared;
  }
  CHECK(compared > 100);
}

TEST_CASE("a damped Winkler impact rebounds with the input restitution", "[contact][winkler][validation]") {
  const double e = GENERATE(0.3, 0.6, 0.9);
  CAPTURE(e);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(head_on(e)));
  const auto track = gfem::test::track_sphere(sim, 1, 2e-4);
  const auto other = [&] {
    gfem::Simulation again = gfem::test::simulation_from(gfem::test::scenario_from(head_on(e)));
    return gfem::test::track_sphere(again, 0, 2e-4);
  }();
  REQUIRE(track.f.back().norm() == 0.0);  // the contact is over
  const double approach = 4.0;            // m/s
  const double separation = track.v.back().x() - other.v.back().x();
  // Calibrated for V = pi R* delta^2; the lens departs from it by O(delta / R).
  CHECK(separation / approach == Approx(e).epsilon(5e-3));
}
