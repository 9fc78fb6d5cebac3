// Determinism with solids (docs/architecture.md rule 2): spheres landing on
// a deforming block of tetrahedra give the same bits on any number of
// threads and after a checkpoint restart, the solid's stresses included.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "support/scenario_texts.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "solver/state_hash.hpp"
#include "support/scenarios.hpp"
#include "tasks/checkpoint.hpp"
#include "tasks/step_graph.hpp"
#include "tasks/thread_limit.hpp"

namespace {

namespace fs = std::filesystem;

// Two hcp layers of soft balls (radius 1 cm) released 1 micrometre above a
// 0.2 x 0.2 x 0.05 m rubber block of 8 x 8 x 2 cells (768 tetrahedra: more
// than one chunk of the element loop, GrainSizes::elements) pinned at its
// base. The lower layer presses into the block at once, the upper lands on
// it within 250 steps; by step 800 the block is stressed and the balls are
// in contact with it and with each other.
const std::string kBallsOnBlock = R"([run]
dt = 2e-5
end_time = 0.03
gravity = [0.0, 0.0, -9.81]

)" + test_scenarios::kBallAndRubberToml + R"(

[[interaction]]
materials = ["ball", "ball"]
normal = "hertz"
restitution = 0.5
friction = 0.4

[[interaction]]
materials = ["ball", "rubber"]
normal = "hertz"
restitution = 0.5
friction = 0.6

[[sphere_block]]
material = "ball"
radius = 0.01
lattice = "hcp"
min = [0.03, 0.03, 0.050001]
max = [0.17, 0.17, 0.09]
gap = 1e-5

[[solid_mesh]]
name = "block"
shape = "box"
material = "rubber"
corner = [0.0, 0.0, 0.0]
size = [0.2, 0.2, 0.05]
element_size = 0.025

[[solid_mesh.support]]
node_set = "z0"
fix = "pinned"
)";

constexpr std::uint64_t kRestartStep = 800, kLastStep = 1200;

struct RunEnd {
  std::uint64_t hash = 0;
  std::vector<gfem::TetState> solid;  // the tetrahedra's stresses at the end
};

RunEnd run_to(gfem::Simulation& sim, std::uint64_t last_step) {
  while (sim.steps() < last_step) sim.step();
  return {gfem::state_hash(sim.model().nodes), gfem::solid_elements(sim.model()).state};
}

bool same_stresses(const std::vector<gfem::TetState>& a, const std::vector<gfem::TetState>& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](const auto& x, const auto& y) { return x.stress == y.stress; });
}

std::string hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

gfem::CheckpointIdentity identity_of(const gfem::Scenario& s) {
  gfem::CheckpointIdentity identity;
  identity.scenario_crc = s.source_crc;
  return identity;
}

}  // namespace

TEST_CASE("spheres on a deforming solid give the same state hash and stresses on 1, 2 and 4 threads",
          "[solid][determinism]") {
  const gfem::Scenario s = gfem::test::scenario_from(kBallsOnBlock);
  REQUIRE(gfem::solid_elements(s.model).size() > gfem::GrainSizes{}.elements);
  RunEnd serial;
  {
    const gfem::ThreadLimit limit(1);
    gfem::Simulation sim = gfem::test::simulation_from(s);
    serial = run_to(sim, kLastStep);
    INFO("the run must have the spheres pressing the solid");
    REQUIRE(sim.contacts().facet_contacts.pairs.size() > 10);
    REQUIRE(sim.touching_contacts() > 10);
  }
  const int threads = GENERATE(2, 4);
  CAPTURE(threads);
  const gfem::ThreadLimit limit(threads);
  gfem::Simulation sim = gfem::test::simulation_from(s);
  const RunEnd parallel = run_to(sim, kLastStep);
  CHECK(hex(parallel.hash) == hex(serial.hash));
  CHECK(same_stresses(parallel.solid, serial.solid));
}

TEST_CASE("a run of spheres on a deforming solid resumes from a checkpoint with the solid's stresses, to the same bits",
          "[solid][checkpoint][determinism]") {
  const fs::path file = fs::temp_directory_path() / fmt::format("gfem_test_solid_restart_{}.gfem", ::getpid());
  const gfem::Scenario s = gfem::test::scenario_from(kBallsOnBlock);
  const gfem::ThreadLimit limit(2);
  gfem::Simulation whole = gfem::test::simulation_from(s);
  const RunEnd expected = run_to(whole, kLastStep);

  gfem::Simulation first_part = gfem::test::simulation_from(s);
  run_to(first_part, kRestartStep);
  REQUIRE(first_part.touching_contacts() > 10);
  const std::vector<gfem::TetState> at_checkpoint = gfem::solid_elements(first_part.model()).state;
  REQUIRE_FALSE(same_stresses(at_checkpoint, gfem::solid_elements(s.model).state));  // stressed, not the initial zero
  gfem::write_checkpoint(file, first_part, identity_of(s), {});

  gfem::Simulation resumed = gfem::test::simulation_from(s);
  gfem::restore(resumed, gfem::read_checkpoint(file, identity_of(s), s.model));
  // The restored solid carries the stresses it had, bit for bit: the updated
  // Lagrangian stress is history that the nodes alone cannot give back.
  CHECK(same_stresses(gfem::solid_elements(resumed.model()).state, at_checkpoint));
  const RunEnd after_restart = run_to(resumed, kLastStep);
  CHECK(hex(after_restart.hash) == hex(expected.hash));
  CHECK(same_stresses(after_restart.solid, expected.solid));

  // Without those stresses the run goes elsewhere: the restart is equal
  // because they were restored, not because they do not matter.
  gfem::Simulation forgetful = gfem::test::simulation_from(s);
  gfem::restore(forgetful, gfem::read_checkpoint(file, identity_of(s), s.model));
  for (auto& state : gfem::solid_elements(forgetful.model()).state) state = gfem::TetState{};
  CHECK(hex(run_to(forgetful, kLastStep).hash) != hex(expected.hash));
  fs::remove(file);
}
