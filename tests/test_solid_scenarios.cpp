// Solids in runs: a tetrahedral block from [[solid_mesh]] falls, settles
// under its own weight, carries a sphere, and resumes from a checkpoint.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <map>

#include "support/scenario_texts.hpp"
#include "support/input.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "solver/state_hash.hpp"
#include "support/scenarios.hpp"
#include "tasks/checkpoint.hpp"
#include "tasks/thread_limit.hpp"

namespace {

using gfem::test::input::with;

constexpr double kG = 9.81;
constexpr double kRho = 1000.0;  // kg/m3, the block's
constexpr double kHeight = 0.4;  // m, the column's

// A 0.1 x 0.1 x 0.4 m column of 1 x 1 x 4 cells (24 tetrahedra), E = 1e7 Pa,
// nu = 0: c = 100 m/s, first axial mode of the column on its base c / (4 H)
// = 62.5 Hz (omega 393 1/s); mass damping 400 1/s is about half critical.
const std::string kColumn = R"([run]
dt = 1e-4
end_time = 0.15
gravity = [0.0, 0.0, -9.81]
mass_damping = 400.0

)" + test_scenarios::kRubberColumn;

// A soft sphere (radius 2 cm, 0.0793 kg) dropped 2 mm onto a 0.2 x 0.2 x
// 0.1 m block of 4 x 4 x 2 cells pinned at its base, off its nodes and edges;
// mass damping settles it within end_time.
const std::string kSphereOnBlock = R"([run]
dt = 5e-5
end_time = 0.15
gravity = [0.0, 0.0, -9.81]
mass_damping = 100.0

)" + test_scenarios::kBallAndRubberToml + R"(

[[interaction]]
materials = ["ball", "ball"]
normal = "hertz"
restitution = 0.5
friction = 0.3

[[interaction]]
materials = ["ball", "rubber"]
normal = "hertz"
restitution = 0.5
friction = 0.3

[[sphere]]
material = "ball"
radius = 0.02
position = [0.0913, 0.1037, 0.122]

[[solid_mesh]]
name = "block"
shape = "box"
material = "rubber"
corner = [0.0, 0.0, 0.0]
size = [0.2, 0.2, 0.1]
element_size = 0.05

[[solid_mesh.support]]
node_set = "z0"
fix = "pinned"
)";

void run_until(gfem::Simulation& sim, double time_s, double dt) {
  while (static_cast<double>(sim.steps()) * dt < time_s - 0.5 * dt) sim.step();
}

struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / fmt::format("gfem_test_{}_{}", name, ::getpid())) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

}  // namespace

TEST_CASE("a free solid block under gravity falls at g without stress", "[solid]") {
  const gfem::Scenario s =
      gfem::test::scenario_from(with(with(kColumn, "mass_damping = 400.0", "mass_damping = 0.0"),
                                     "[[solid_mesh.support]]\nnode_set = \"z0\"\nfix = \"z\"\n", ""));
  gfem::Simulation sim = gfem::test::simulation_from(s);
  constexpr std::uint64_t kSteps = 300;
  while (sim.steps() < kSteps) sim.step();
  const auto& nodes = sim.model().nodes;
  // Every node starts at rest, and the half-step velocity after n steps is
  // -g n dt (the first kick is a half step: v(1/2) = -g dt / 2, then full).
  const double expected = -kG * s.run.dt * (static_cast<double>(kSteps) - 0.5);
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    CHECK(nodes.velocity[v].z() == Approx(expected).epsilon(1e-12));
    CHECK(nodes.velocity[v].head<2>().norm() == 0.0);
  }
  double largest = 0.0;
  for (const auto& state : gfem::solid_elements(sim.model()).state)
    for (const double c : state.stress) largest = std::max(largest, std::abs(c));
  CHECK(largest < 1e-9 * kRho * kG * kHeight);
}

TEST_CASE("a column on its base settles to the stress of its own weight, rho g (H - z)", "[solid]") {
  const gfem::Scenario s = gfem::test::scenario_from(kColumn);
  gfem::Simulation sim = gfem::test::simulation_from(s);
  run_until(sim, s.run.end_time, s.run.dt);
  const gfem::TetElements& tets = gfem::solid_elements(sim.model());
  const auto& x = sim.model().nodes.position;
  const double base = kRho * kG * kHeight;  // Pa, at the base
  // Linear tetrahedra carry a constant stress: each is within a few percent
  // of the base stress of the exact value at its centroid, and the mean over
  // each cell's six (one layer) is the exact value at the layer's middle, as
  // a linear bar element's is at its midpoint.
  std::map<int, std::pair<double, int>> layers;
  double worst_element = 0.0, worst_layer = 0.0, worst_lateral = 0.0;
  for (std::size_t e = 0; e < tets.size(); ++e) {
    double z = 0.0;
    for (const std::uint32_t v : tets.nodes[e]) z += 0.25 * x[v].z();
    const auto& sigma = tets.state[e].stress;
    worst_element = std::max(worst_element, std::abs(sigma[gfem::kTetZZ] + kRho * kG * (kHeight - z)) / base);
    worst_lateral = std::max({worst_lateral, std::abs(sigma[gfem::kTetXX]) / base, std::abs(sigma[gfem::kTetYY]) / base});
    auto& layer = layers[static_cast<int>(std::floor(z / 0.1))];
    layer.first += sigma[gfem::kTetZZ];
    ++layer.second;
  }
  for (const auto& [k, sum] : layers) {
    const double mean = sum.first / sum.second, exact = -kRho * kG * (kHeight - 0.1 * (k + 0.5));
    worst_layer = std::max(worst_layer, std::abs(mean - exact) / base);
  }
  CAPTURE(worst_element, worst_layer, worst_lateral);
  CHECK(layers.size() == 4);
  CHECK(worst_element < 0.03);
  CHECK(worst_layer < 0.005);
  CHECK(worst_lateral < 0.03);
}

TEST_CASE("a sphere dropped on a supported solid block rests on it with its weight", "[solid]") {
  const gfem::Scenario s = gfem::test::scenario_from(kSphereOnBlock);
  gfem::Simulation sim = gfem::test::simulation_from(s);
  run_until(sim, s.run.end_time, s.run.dt);
  const auto& nodes = sim.model().nodes;
  const std::uint32_t sphere_node = sim.model().spheres.node[0];
  const double weight = nodes.mass[sphere_node] * kG;
  CAPTURE(weight, nodes.contact_force[sphere_node].transpose());
  CHECK(nodes.contact_force[sphere_node].z() == Approx(weight).epsilon(0.005));
  CHECK(nodes.contact_force[sphere_node].head<2>().norm() < 0.02 * weight);
  CHECK(std::abs(nodes.velocity[sphere_node].z()) < 1e-3);
}

TEST_CASE("the forces a sphere puts on a solid's facet nodes are minus its own", "[solid]") {
  const gfem::Scenario s = gfem::test::scenario_from(kSphereOnBlock);
  gfem::Simulation sim = gfem::test::simulation_from(s);
  run_until(sim, 0.05, s.run.dt);  // landed (2 mm of fall take 0.02 s), still bouncing
  const auto& nodes = sim.model().nodes;
  const std::uint32_t sphere_node = sim.model().spheres.node[0];
  const gfem::WallSource& block = s.walls[0];
  gfem::Vec3 on_block = gfem::Vec3::Zero();
  for (std::uint32_t v = block.first_node; v < block.first_node + block.node_count; ++v) on_block += nodes.contact_force[v];
  const gfem::Vec3 on_sphere = nodes.contact_force[sphere_node];
  CAPTURE(on_sphere.transpose(), on_block.transpose());
  REQUIRE(on_sphere.norm() > 0.0);
  CHECK((on_block + on_sphere).norm() < 1e-12 * on_sphere.norm());
}

TEST_CASE("a run with a solid block resumes from a checkpoint to the same bits on 1 and 2 threads", "[solid][checkpoint]") {
  const TempDir dir("restart_solid");
  const gfem::Scenario s = gfem::test::scenario_from(kSphereOnBlock);
  constexpr std::uint64_t kRestart = 700, kLast = 1200;  // the sphere touches from about step 400
  std::uint64_t one_thread = 0;
  for (const int threads : {1, 2}) {
    CAPTURE(threads);
    const gfem::ThreadLimit limit(threads);
    gfem::Simulation whole = gfem::test::simulation_from(s);
    while (whole.steps() < kLast) whole.step();
    const std::uint64_t expected = gfem::state_hash(whole.model().nodes);
    if (threads == 1) one_thread = expected;
    CHECK(expected == one_thread);

    gfem::Simulation first_part = gfem::test::simulation_from(s);
    while (first_part.steps() < kRestart) first_part.step();
    REQUIRE(first_part.touching_contacts() > 0);
    REQUIRE(gfem::solid_elements(first_part.model()).state[0].stress != gfem::TetState{}.stress);
    gfem::CheckpointIdentity identity;
    identity.scenario_crc = s.source_crc;
    const auto file = dir.path / "checkpoint.gfem";
    gfem::write_checkpoint(file, first_part, identity, {});
    gfem::Simulation resumed = gfem::test::simulation_from(s);
    gfem::restore(resumed, gfem::read_checkpoint(file, identity, s.model));
    while (resumed.steps() < kLast) resumed.step();
    CHECK(fmt::format("{:016x}", gfem::state_hash(resumed.model().nodes)) == fmt::format("{:016x}", expected));
  }
}

// Format 4 came before the tetrahedra: a file of it cannot belong to a model
// with them, and is refused by name.
TEST_CASE("a format 4 checkpoint is refused for a model with tetrahedra", "[solid][checkpoint][input]") {
  const TempDir dir("format_4_solid");
  const gfem::Scenario s = gfem::test::scenario_from(kSphereOnBlock);
  gfem::Simulation sim = gfem::test::simulation_from(s);
  while (sim.steps() < 10) sim.step();
  gfem::CheckpointIdentity identity;
  identity.scenario_crc = s.source_crc;
  const auto file = dir.path / "checkpoint.gfem";
  gfem::write_checkpoint(file, sim, identity, {});
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  constexpr std::size_t kVersionAt = 8;  // after the magic (tasks/checkpoint.hpp)
  const std::uint32_t four = 4;
  std::memcpy(bytes.data() + kVersionAt, &four, sizeof four);
  {
    std::ofstream out(file, std::ios::binary);
    out << bytes;
  }
  CHECK_THROWS_WITH(gfem::read_checkpoint(file, identity, s.model),
                    Catch::Matchers::Contains("checkpoint format 4 holds no tetrahedra, and this scenario has 192"));
}
