// The paper's hopper filling (scenarios/hopper.toml): the scenario as a user
// runs it, checked for what the paper and the issue fix.
#include <catch2/catch.hpp>

#include <cmath>

#include "support/scenarios.hpp"
#include "support/paths.hpp"

namespace {

gfem::Scenario hopper() { return gfem::load_scenario(std::string(gfem_test::gfem_source_dir()) + "/scenarios/hopper.toml"); }

}  // namespace

TEST_CASE("the hopper scenario has the paper's 8768 spheres in 13 close-packed layers", "[hopper]") {
  const gfem::Scenario s = hopper();
  // Wang et al. (2006): 8768 ore spheres, r = 10 mm. 13 hcp layers: seven A
  // layers of 28 rows (14 of 25, 14 of 24) and six B layers of 27 rows.
  const int a_layer = 14 * 25 + 14 * 24, b_layer = 13 * 25 + 14 * 24;
  REQUIRE(7 * a_layer + 6 * b_layer == 8768);
  CHECK(s.model.spheres.size() == 8768);
  CHECK(s.run.dt == 1e-5);
  CHECK(s.run.end_time == 1.5);
  REQUIRE(s.walls.size() == 2);
  CHECK(s.walls[0].name == "hopper");
  CHECK(s.walls[1].name == "bin");
  CHECK(s.walls[0].element_count > 0);
  CHECK(s.walls[1].element_count > 0);
  // Every sphere starts above the hopper's top rim (z = 0.8 m), at rest.
  for (std::size_t i = 0; i < s.model.spheres.size(); ++i) {
    const std::uint32_t node = s.model.spheres.node[i];
    CHECK(s.model.nodes.position[node].z() - s.model.spheres.radius[i] > 0.8);
    CHECK(s.model.nodes.velocity[node].isZero());
  }
  // Stable: dt is below the shells' and the spheres' stable steps.
  CHECK(s.run.dt < s.time_step.element_step[gfem::kind_index<gfem::ShellKind>]);
  CHECK(s.run.dt < s.time_step.rayleigh_step);
}

TEST_CASE("a short hopper run loses nothing, stays finite and falls freely", "[hopper]") {
  gfem::Scenario s = hopper();
  const gfem::CensusPlan census = s.census;
  gfem::Simulation sim = gfem::test::simulation_from(std::move(s));
  const double t_end = 0.05;  // s: the block falls 12 mm, the walls wait
  gfem::RunPlan plan;
  plan.end_time = t_end;
  plan.census = census;
  const gfem::RunSummary r = gfem::run_to_end(sim, plan);
  INFO(r.failure);
  REQUIRE_FALSE(r.failed);
  CHECK(r.census.lost == 0);
  std::uint32_t counted = r.census.elsewhere;
  for (const std::uint32_t n : r.census.in_region) counted += n;
  CHECK(counted == 8768);
  const auto& nodes = sim.model().nodes;
  double mean_drop = 0.0;
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    REQUIRE(nodes.position[v].allFinite());
    REQUIRE(nodes.velocity[v].allFinite());
  }
  gfem::Scenario start = hopper();
  for (std::size_t i = 0; i < 8768; ++i)
    mean_drop += start.model.nodes.position[start.model.spheres.node[i]].z() - nodes.position[sim.model().spheres.node[i]].z();
  mean_drop /= 8768.0;
  // The block, touching but unloaded, falls as one body: g t^2 / 2 at the
  // end of the last step (the positions are those of t_end).
  const double t = static_cast<double>(sim.steps()) * sim.dt();
  CHECK(mean_drop == Approx(0.5 * 9.81 * t * t).epsilon(1e-3));
}
