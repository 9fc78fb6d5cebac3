// Node-to-surface contact between deformable bodies (docs/solids.md,
// "Contact between bodies"): two bars colliding end on, a block on an
// incline, action and reaction, and the same bits on any thread count and
// after a restart. Expected values are derived here from closed forms.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "support/input.hpp"
#include "support/solid_contact.hpp"
#include "solver/state_hash.hpp"
#include "support/scenarios.hpp"
#include "tasks/checkpoint.hpp"
#include "tasks/thread_limit.hpp"

namespace {

using namespace gfem::test::solid_contact;
using gfem::Vec3;

// Two equal bars 0.01 x 0.01 x 0.1 m (1 x 1 x 10 cubes of 1 cm), E = 1e7 Pa,
// rho = 1000 kg/m3, nu = 0: c = sqrt(E / rho) = 100 m/s. The striker
// (z in [0, L]) moves at v0 = 1 m/s onto the target at rest 0.1 mm away.
constexpr double kYoung = 1e7, kDensity = 1000.0, kBarLength = 0.1, kSpeed = 1.0, kGap = 1e-4;
std::string bars_toml(double penalty = 0.1) {
  const std::string factor = fmt::format("contact_penalty = {}\n", penalty);
  return fmt::format("[run]\ndt = 1e-5\nend_time = 4e-3\nskin = 5e-4\n") + rubber_toml(kYoung, kDensity, 0.0, 1.0) +
         box_toml("striker", Vec3::Zero(), {0.01, 0.01, kBarLength}, 0.01, {0.0, 0.0, kSpeed}, factor) +
         box_toml("target", {0.0, 0.0, kBarLength + kGap}, {0.01, 0.01, kBarLength}, 0.01, Vec3::Zero(), factor);
}

struct Collision {
  double contact_time = 0.0;       // s, from the first touch to the last step with 1 % of the largest force
  Vec3 striker_velocity, target_velocity;  // m/s, mean (momentum / mass) at the end
  double worst_imbalance = 0.0;    // |F_striker + F_target| / |F_striker|, worst step
  double largest_force = 0.0;      // N, on the striker
};

Collision collide_bars(double penalty = 0.1) {
  const gfem::Scenario s = gfem::test::scenario_from(bars_toml(penalty));
  gfem::Simulation sim = gfem::test::simulation_from(s);
  const Body striker = body_of(s, 0), target = body_of(s, 1);
  Collision c;
  std::int64_t first = -1;
  std::vector<double> force;  // N, on the striker, per step from the first touch
  const std::uint64_t steps = gfem::steps_to_reach(s.run.end_time, s.run.dt);
  while (sim.steps() < steps) {
    sim.step();
    if (sim.report().node_contacts.touching == 0 && first < 0) continue;
    if (first < 0) first = static_cast<std::int64_t>(sim.steps());
    const Vec3 on_striker = contact_force_on(sim.model().nodes, striker);
    force.push_back(std::abs(on_striker.z()));  // along the bars: the impact's force
    const Vec3 on_target = contact_force_on(sim.model().nodes, target);
    c.largest_force = std::max(c.largest_force, std::abs(on_striker.z()));
    if (on_striker.norm() > 0.0) c.worst_imbalance = std::max(c.worst_imbalance, (on_striker + on_target).norm() / on_striker.norm());
  }
  REQUIRE(first > 0);
  // The ends, at rest against each other after the impact, may still touch
  // lightly (1e-4 N against 5 N): the impact ends with the last step above
  // 1 % of the largest force.
  std::size_t last = 0;
  for (std::size_t k = 0; k < force.size(); ++k)
    if (force[k] > 0.01 * c.largest_force) last = k;
  REQUIRE(last + 1 < force.size());  // it ended before the run did
  c.contact_time = static_cast<double>(last + 1) * s.run.dt;
  const auto& nodes = sim.model().nodes;
  c.striker_velocity = momentum_of(nodes, striker) / mass_of(nodes, striker);
  c.target_velocity = momentum_of(nodes, target) / mass_of(nodes, target);
  return c;
}

}  // namespace

TEST_CASE("two equal bars colliding end on touch for 2 L / c, and the target leaves with v0", "[solid][contact]") {
  const Collision c = collide_bars();
  // The striker's compression wave runs to its free end and back: 2 L / c.
  const double expected_time = 2.0 * kBarLength / std::sqrt(kYoung / kDensity);
  CAPTURE(c.contact_time, expected_time, c.striker_velocity.z(), c.target_velocity.z());
  // The penalty springs add compliance (measured +6.5 % at f = 0.1), and
  // the mesh's dispersion spreads the returning wave over some steps.
  CHECK(std::abs(c.contact_time / expected_time - 1.0) < 0.1);
  CHECK(std::abs(c.striker_velocity.z()) < 0.03 * kSpeed);
  CHECK(std::abs(c.target_velocity.z() / kSpeed - 1.0) < 0.03);
  // nu = 0 and a frictionless law: the continuum moves nothing sideways; the
  // Freudenthal mesh is not symmetric about the bar's axis, and does a little.
  CHECK(c.striker_velocity.head<2>().norm() < 0.01 * kSpeed);
}

TEST_CASE("the contact forces on two colliding bars are equal and opposite at every step", "[solid][contact]") {
  const Collision c = collide_bars();
  CAPTURE(c.largest_force);
  REQUIRE(c.largest_force > 0.0);
  CHECK(c.worst_imbalance < 1e-12);
}

namespace {

// A 0.04 x 0.04 x 0.02 m block (2 x 2 x 1 cubes) resting on the plane z = 0,
// gravity tilted by theta about y: the plane is an incline of angle theta.
constexpr double kG = 9.81;
std::string incline_toml(double theta, double friction) {
  const Vec3 g(kG * std::sin(theta), 0.0, -kG * std::cos(theta));
  return fmt::format("[run]\ndt = 4e-5\nend_time = 0.08\ngravity = [{}, 0.0, {}]\n", g.x(), g.z()) +
         rubber_toml(kYoung, kDensity, friction, 0.3) + R"(
[[plane]]
material = "rubber"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)" + box_toml("block", Vec3::Zero(), {0.04, 0.04, 0.02}, 0.02, Vec3::Zero());
}

struct Slide {
  double acceleration = 0.0;  // m/s2, down the incline, mean between t1 and t2
  double drift = 0.0;         // m, of the centre of mass down the incline from t1 to t2
  double tangential_compliance = 0.0;  // m/N, of the penalty springs under the block and of its shear
};

Slide slide(double theta, double friction) {
  const gfem::Scenario s = gfem::test::scenario_from(incline_toml(theta, friction));
  gfem::Simulation sim = gfem::test::simulation_from(s);
  const Body block = body_of(s, 0);
  const auto& nodes = sim.model().nodes;
  constexpr double t1 = 0.02, t2 = 0.08;
  const std::uint64_t n1 = gfem::steps_to_reach(t1, s.run.dt), n2 = gfem::steps_to_reach(t2, s.run.dt);
  while (sim.steps() < n1) sim.step();
  const double v1 = momentum_of(nodes, block).x() / mass_of(nodes, block);
  const Vec3 start = centre_of_mass(nodes, block);
  while (sim.steps() < n2) sim.step();
  const double v2 = momentum_of(nodes, block).x() / mass_of(nodes, block);
  Slide out;
  // v(n - 1/2) after n steps is the velocity at (n - 1/2) dt.
  out.acceleration = (v2 - v1) / (static_cast<double>(n2 - n1) * s.run.dt);
  out.drift = centre_of_mass(nodes, block).x() - start.x();
  double springs = 0.0;
  for (std::size_t k = 0; k < s.model.contact_nodes.size(); ++k)
    if (nodes.position[s.model.contact_nodes.node[k]].z() < 1e-3) springs += nodes.mass[s.model.contact_nodes.node[k]] * s.model.contact_nodes.penalty_eigenvalue[k];
  const double area = 0.04 * 0.04, height = 0.02, shear_modulus = kYoung / 2.0;  // nu = 0
  out.tangential_compliance = 1.0 / springs + height / (shear_modulus * area);
  return out;
}

}  // namespace

TEST_CASE("a block on an incline steeper than its friction angle slides at g (sin theta - mu cos theta)",
          "[solid][contact]") {
  const double theta = GENERATE(30.0, 40.0) * std::numbers::pi / 180.0;
  constexpr double kMu = 0.3;
  CAPTURE(theta);
  REQUIRE(std::tan(theta) > kMu);
  const Slide r = slide(theta, kMu);
  const double expected = kG * (std::sin(theta) - kMu * std::cos(theta));
  CAPTURE(r.acceleration, expected);
  CHECK(std::abs(r.acceleration / expected - 1.0) < 0.02);
}

TEST_CASE("a block on an incline below its friction angle stays at rest", "[solid][contact]") {
  const double theta = GENERATE(5.0, 10.0, 15.0) * std::numbers::pi / 180.0;
  CAPTURE(theta);
  constexpr double kMu = 0.3;
  REQUIRE(std::tan(theta) < kMu);
  const Slide r = slide(theta, kMu);
  // Between t1 and t2 it may only sway on its springs: the weight's share
  // down the slope, m g sin theta, over the tangential springs under it and
  // its own shear is the lean; a step load swings between 0 and twice it.
  const double mass = kDensity * 0.04 * 0.04 * 0.02;
  const double bound = 2.0 * mass * kG * std::sin(theta) * r.tangential_compliance;
  CAPTURE(r.drift, bound, r.acceleration);
  CHECK(std::abs(r.drift) < bound);
  // Without friction it would have slid g sin theta t^2 / 2 in those 0.06 s.
  CHECK(std::abs(r.drift) < 1e-3 * 0.5 * kG * std::sin(theta) * 0.06 * 0.06);
}

namespace {

// A 0.12 x 0.12 x 0.06 m box (2 cm cells) dropped at 0.5 m/s and
// sliding at 0.1 m/s onto a 0.2 x 0.2 x 0.1 m box pinned at its base, off its
// nodes, with friction: enough nodes, contacts and elements that 2 and 4
// threads split every stage.
std::string boxes_toml() {
  return std::string("[run]\ndt = 5e-5\nend_time = 0.0075\ngravity = [0.0, 0.0, -9.81]\n") +
         rubber_toml(kYoung, kDensity, 0.3, 0.5) +
         box_toml("base", Vec3::Zero(), {0.2, 0.2, 0.1}, 0.02, Vec3::Zero(),
                  "\n[[solid_mesh.support]]\nnode_set = \"z0\"\nfix = \"pinned\"\n") +
         box_toml("drop", {0.043, 0.037, 0.1005}, {0.12, 0.12, 0.06}, 0.02, {0.1, 0.0, -0.5});
}

std::uint64_t boxes_hash(int threads, std::uint64_t steps, std::uint64_t* touching = nullptr) {
  const gfem::ThreadLimit limit(threads);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(boxes_toml()));
  std::uint64_t contacts = 0;
  while (sim.steps() < steps) {
    sim.step();
    contacts += sim.report().node_contacts.touching;
  }
  if (touching) *touching = contacts;
  return gfem::state_hash(sim.model().nodes);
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

TEST_CASE("solids in contact give the same state hash on 1, 2 and 4 threads", "[solid][contact][determinism]") {
  constexpr std::uint64_t kSteps = 150;  // contact from about step 10
  std::uint64_t touching = 0;
  const std::uint64_t serial = boxes_hash(1, kSteps, &touching);
  CAPTURE(touching);
  REQUIRE(touching > 1000);
  const int threads = GENERATE(2, 4);
  CAPTURE(threads);
  CHECK(fmt::format("{:016x}", boxes_hash(threads, kSteps)) == fmt::format("{:016x}", serial));
}

TEST_CASE("solids in contact resume from a checkpoint to the same bits", "[solid][contact][checkpoint]") {
  const TempDir dir("restart_solid_contact");
  const gfem::Scenario s = gfem::test::scenario_from(boxes_toml());
  constexpr std::uint64_t kRestart = 32, kLast = 120;  // contact from about step 20
  const int threads = GENERATE(1, 2);
  CAPTURE(threads);
  const gfem::ThreadLimit limit(threads);
  const std::uint64_t expected = boxes_hash(threads, kLast);
  gfem::Simulation first_part = gfem::test::simulation_from(s);
  while (first_part.steps() < kRestart) first_part.step();
  REQUIRE(first_part.report().node_contacts.touching > 0);
  gfem::CheckpointIdentity identity;
  identity.scenario_crc = s.source_crc;
  const auto file = dir.path / "checkpoint.gfem";
  gfem::write_checkpoint(file, first_part, identity, {});
  gfem::Simulation resumed = gfem::test::simulation_from(s);
  const gfem::Checkpoint checkpoint = gfem::read_checkpoint(file, identity, s.model);
  CHECK(checkpoint.node_contacts.size() == first_part.report().node_contacts.touching);
  gfem::restore(resumed, checkpoint);
  while (resumed.steps() < kLast) resumed.step();
  CHECK(fmt::format("{:016x}", gfem::state_hash(resumed.model().nodes)) == fmt::format("{:016x}", expected));
}

TEST_CASE("a solid whose material has no interaction with a plane it may touch is refused", "[solid][contact][input]") {
  const std::string toml = std::string("[run]\ndt = 1e-5\nend_time = 1e-3\n") +
                           rubber_toml(kYoung, kDensity, 0.3, 0.5) + R"(
[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = 7800.0

[[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)" + box_toml("block", Vec3::Zero(), {0.04, 0.04, 0.02}, 0.02, Vec3::Zero());
  using namespace gfem::test::input;
  require_refused(toml, spot_of(toml, "material = \"rubber\"\ncorner", "\"rubber\""),
                  {"no [[interaction]]", "'rubber', 'steel'", "a plane"});
}
