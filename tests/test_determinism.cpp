// Determinism is a contract (docs/architecture.md rule 2): the same scenario
// gives the same bits on any number of threads.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "solver/state_hash.hpp"
#include "support/scenarios.hpp"
#include "tasks/thread_limit.hpp"

namespace {

// A dense, frictional pile in a box: many contacts, rebuilds and history.
std::string pile_scenario() {
  return gfem::test::frictional_grains_toml("0.06", "[0.1, 0.1, 0.1]") + R"([[plane]]
material = "grain"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[plane]]
material = "grain"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.2, 0.0]

[[plane]]
material = "grain"
point = [0.1, 0.1, 0.0]
normal = [-1.0, 0.0, 0.1]

[[plane]]
material = "grain"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]

[[plane]]
material = "grain"
point = [0.1, 0.1, 0.0]
normal = [0.0, -1.0, 0.0]
)";
}

std::uint64_t hash_after_run(int threads) {
  const gfem::ThreadLimit limit(threads);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(pile_scenario()));
  const std::uint64_t steps = gfem::steps_to_reach(0.06, sim.dt());
  std::uint64_t touching = 0;
  for (std::uint64_t n = 0; n < steps; ++n) {
    sim.step();
    touching += sim.touching_contacts();
  }
  INFO("contacts summed over steps: " << touching << ", rebuilds: " << sim.contacts().rebuild_count);
  REQUIRE(touching > 1000);  // the test must exercise contacts
  REQUIRE(sim.contacts().rebuild_count > 1);
  return gfem::state_hash(sim.model().nodes);
}

}  // namespace

TEST_CASE("the state hash is the same on 1, 2 and 4 threads", "[determinism]") {
  const std::uint64_t serial = hash_after_run(1);
  const int threads = GENERATE(2, 4);
  CAPTURE(threads);
  CHECK(fmt::format("{:016x}", hash_after_run(threads)) == fmt::format("{:016x}", serial));
}

TEST_CASE("the state hash changes when one bit of the state changes", "[determinism]") {
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(pile_scenario()));
  const std::uint64_t before = gfem::state_hash(sim.model().nodes);
  auto& x = sim.model().nodes.position[7].x();
  x = std::nextafter(x, 1.0);
  CHECK(gfem::state_hash(sim.model().nodes) != before);
}
