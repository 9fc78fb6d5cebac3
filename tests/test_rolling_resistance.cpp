// Rolling resistance (solver/contact/rolling_resistance.hpp) against closed
// forms derived here. A solid sphere (I = 2/5 m r^2) on a plane, rolling
// without slip, turns about its contact point with inertia I + m L^2 (L the
// lever, centre to contact point): the moment of a couple M about that point
// gives dw/dt = -M / (I + m L^2) and a = L dw/dt. For CDT, M = mu_r R* F_n
// (R* = r on a plane), so a = -mu_r r F_n L / (I + m L^2), -5/7 mu_r g when
// L = r. EPSD's spring k_r = 2.25 k_n mu_r^2 R*^2 holds a couple M below the
// cap mu_r R* F_n at a rotation theta = M / k_r; above the cap it rolls as
// CDT does. Gravity tilted by alpha stands in for a slope: its pull along
// the plane, m g sin(alpha), is carried by friction at the contact point, a
// couple m g sin(alpha) L about the centre that the rolling couple balances.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "support/input.hpp"
#include "solver/state_hash.hpp"
#include "support/scenarios.hpp"
#include "tasks/checkpoint.hpp"
#include "tasks/thread_limit.hpp"

namespace {

constexpr double pi = std::numbers::pi;
constexpr double kRadius = 0.01, kDensity = 7800.0, kStiffness = 1e5, kG = 9.81;  // m, kg/m3, N/m, m/s2
constexpr double kDt = 2e-6;                                                     // s

double sphere_mass() { return kDensity * 4.0 / 3.0 * pi * std::pow(kRadius, 3); }
double sphere_inertia() { return 0.4 * sphere_mass() * kRadius * kRadius; }

// A steel sphere resting on the plane z = 0 at its static overlap under the
// normal part of gravity g (cos alpha), rolling along x at speed v0 without
// slip; Hooke contact, its normal and tangential modes damped, stuck by mu 0.5.
// The floor is a [[plane]] or, with facet_floor, a rigid plate of 25 mm
// facets whose upper face lies at z = 0 (the sphere-facet path).
struct Roller {
  double alpha, v0;
  std::string rolling_lines;
  bool facet_floor = false;

  std::string floor() const {
    return facet_floor ? R"([[shell_mesh]]
name = "floor"
shape = "plate"
material = "steel"
rigid = true
thickness = 0.004
element_size = 0.025
corner = [-0.1, -0.1, -0.002]
edge_a = [0.2, 0.0, 0.0]
edge_b = [0.0, 0.2, 0.0]
)"
                       : R"([[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)";
  }

  double normal_force() const { return sphere_mass() * kG * std::cos(alpha); }
  double overlap() const { return normal_force() / kStiffness; }
  double lever() const { return kRadius - 0.5 * overlap(); }

  std::string toml() const {
    const double m = sphere_mass();
    return fmt::format(R"([run]
dt = {}
end_time = 1.0
gravity = [{:.17g}, 0.0, {:.17g}]
initial_overlap_tolerance = 0.01

[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = {}

[[interaction]]
materials = ["steel", "steel"]
normal = "hooke"
stiffness = {}
normal_damping = {:.17g}
friction = 0.5
tangential_stiffness_ratio = 0.2857142857142857
tangential_damping_ratio = 0.3
{}

[[sphere]]
material = "steel"
radius = {}
position = [0.0, 0.0, {:.17g}]
velocity = [{:.17g}, 0.0, 0.0]
spin = [0.0, {:.17g}, 0.0]

{})",
                       kDt, kG * std::sin(alpha), -kG * std::cos(alpha), kDensity, kStiffness,
                       std::sqrt(m * kStiffness), rolling_lines, kRadius, kRadius - overlap(), v0, v0 / lever(),
                       floor());
  }
};

// The track of sphere 0 and the largest rise of the total energy above its
// value after the first step (J).
struct Run {
  gfem::test::Track track;
  double energy_rise = 0.0;
  double first_energy = 0.0, last_energy = 0.0;
};

Run run_for(gfem::Simulation& sim, double duration) {
  Run r;
  gfem::SynchronisedState state;
  const std::uint64_t steps = gfem::steps_to_reach(duration, sim.dt());
  const std::uint32_t node = sim.model().spheres.node[0];
  for (std::uint64_t n = 0; n < steps; ++n) {
    sim.step();
    sim.synchronised(state);
    const double e = sim.energies(state).total();
    if (n == 0) r.first_energy = e;
    r.energy_rise = std::max(r.energy_rise, e - r.first_energy);
    r.last_energy = e;
    r.track.t.push_back(sim.time() - sim.dt());
    r.track.x.push_back(state.position[node]);
    r.track.v.push_back(state.velocity[node]);
    r.track.w.push_back(state.angular_velocity[node]);
  }
  return r;
}

std::size_t index_at(const gfem::test::Track& t, double time) {
  return static_cast<std::size_t>(std::lower_bound(t.t.begin(), t.t.end(), time) - t.t.begin());
}

// The spin turned through by the sphere about y over the track (rad), from the
// half-step angular velocities.
double rotation_y(const gfem::test::Track& t, std::size_t from, std::size_t to) {
  double theta = 0.0;
  for (std::size_t n = from; n < to; ++n) theta += t.w[n].y() * kDt;
  return theta;
}

}  // namespace

TEST_CASE("a sphere rolling on a plane under constant_torque decelerates at mu_r r F_n L / (I + m L^2) and stops",
          "[contact][rolling][validation]") {
  const double mu_r = GENERATE(0.05, 0.1);
  const bool facet_floor = GENERATE(false, true);
  CAPTURE(facet_floor);
  const Roller roller{0.0, 0.05, fmt::format("rolling_model = \"constant_torque\"\nrolling_friction = {}", mu_r),
                      facet_floor};
  const double m = sphere_mass(), L = roller.lever();
  const double deceleration = mu_r * kRadius * roller.normal_force() * L / (sphere_inertia() + m * L * L);
  const double stop_time = roller.v0 / deceleration;
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(roller.toml()));
  const Run run = run_for(sim, stop_time + 0.05);
  const auto& t = run.track;
  const std::size_t a = index_at(t, 0.1 * stop_time), b = index_at(t, 0.8 * stop_time);
  const double measured = (t.v[a].x() - t.v[b].x()) / (t.t[b] - t.t[a]);
  CAPTURE(mu_r, measured, deceleration, 5.0 / 7.0 * mu_r * kG, stop_time);
  CHECK(measured == Approx(deceleration).epsilon(2e-3));
  // Stopped, and staying so. When it stops, the tangential spring lets go of
  // the friction force m a it held: the centre swings back and forth on it
  // (omega = sqrt(k_t / m), the spin held by the couple), decaying with the
  // tangential dashpot as exp(-0.3 omega t), e^-8 after 0.03 s. Over the 0.02
  // s after that it neither moves nor turns: no chatter about w = 0.
  const std::size_t settled = index_at(t, stop_time + 0.03);
  double fastest = 0.0, fastest_spin = 0.0;
  for (std::size_t n = settled; n < t.t.size(); ++n) {
    fastest = std::max(fastest, std::abs(t.v[n].x()));
    fastest_spin = std::max(fastest_spin, t.w[n].norm());
  }
  const double drift = std::abs(t.x.back().x() - t.x[settled].x());
  CAPTURE(fastest, fastest_spin, drift);
  CHECK(fastest < 1e-5 * roller.v0);
  CHECK(fastest_spin * L < 1e-5 * roller.v0);
  CHECK(drift < 1e-9);
  // Dissipated, never created (beyond the round-off of the sums).
  CAPTURE(run.first_energy, run.last_energy, run.energy_rise);
  CHECK(run.energy_rise <= 1e-12 * std::abs(run.first_energy));
  CHECK(run.last_energy < run.first_energy - 0.9 * 0.5 * m * roller.v0 * roller.v0);
}

TEST_CASE("without rolling resistance a sphere keeps rolling on a plane at its speed", "[contact][rolling][validation]") {
  const Roller roller{0.0, 0.05, ""};
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(roller.toml()));
  const Run run = run_for(sim, 0.05);
  CAPTURE(run.track.v.back().x());
  CHECK(std::abs(run.track.v.back().x() - roller.v0) < 1e-9 * roller.v0);
  CHECK(run.track.x.back().x() == Approx(roller.v0 * 0.05).epsilon(1e-3));
}

TEST_CASE("under a couple below mu_r R* F_n an epsd contact turns by M / k_r and returns when it is lifted",
          "[contact][rolling][validation]") {
  const double mu_r = 0.1, alpha = std::atan(0.5 * mu_r);  // half the slope it can hold
  const Roller roller{alpha, 0.0, fmt::format("rolling_model = \"epsd\"\nrolling_friction = {}\nrolling_damping_ratio = 0.5", mu_r)};
  const double m = sphere_mass();
  const double couple = m * kG * std::sin(alpha) * roller.lever();                    // N m, about the centre
  const double kr = 2.25 * kStiffness * mu_r * mu_r * kRadius * kRadius;             // N m/rad
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(roller.toml()));
  const Run loaded = run_for(sim, 0.15);
  const double theta = rotation_y(loaded.track, 0, loaded.track.t.size());
  CAPTURE(theta, couple / kr, loaded.energy_rise, loaded.first_energy);
  CHECK(theta == Approx(couple / kr).epsilon(2e-3));
  CHECK(loaded.energy_rise <= 1e-12 * std::abs(loaded.first_energy));
  // Lift the couple: the same state, contact history and spring included,
  // continued under gravity normal to the plane (as a restart would).
  const Roller level{0.0, 0.0, roller.rolling_lines};
  gfem::Simulation after = gfem::test::simulation_from(gfem::test::scenario_from(level.toml()));
  const gfem::NodeStore& n = sim.model().nodes;
  after.restore_state(sim.steps(), n.position, n.velocity, n.angular_velocity, sim.contacts().sphere_pairs,
                      sim.contacts().plane_pairs, sim.contacts().facet_contacts);
  REQUIRE(after.contacts().plane_pairs.rolling.at(0).norm() == Approx(couple).epsilon(1e-3));
  const Run lifted = run_for(after, 0.15);
  const double back = rotation_y(lifted.track, 0, lifted.track.t.size());
  CAPTURE(back);
  CHECK(theta + back == Approx(0.0).margin(2e-3 * theta));
  CHECK(lifted.energy_rise <= 1e-12 * std::abs(lifted.first_energy));
}

TEST_CASE("above mu_r R* F_n an epsd contact rolls with the capped couple", "[contact][rolling][validation]") {
  const double mu_r = 0.1, alpha = std::atan(2.0 * mu_r);  // twice the slope it can hold
  const bool facet_floor = GENERATE(false, true);
  CAPTURE(facet_floor);
  const Roller roller{alpha, 0.0,
                      fmt::format("rolling_model = \"epsd\"\nrolling_friction = {}\nrolling_damping_ratio = 0.5", mu_r),
                      facet_floor};
  const double m = sphere_mass(), L = roller.lever();
  const double cap = mu_r * kRadius * roller.normal_force();
  const double acceleration = (m * kG * std::sin(alpha) * L - cap) * L / (sphere_inertia() + m * L * L);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(roller.toml()));
  const Run run = run_for(sim, 0.1);
  const auto& t = run.track;
  const std::size_t a = index_at(t, 0.03), b = index_at(t, 0.09);
  const double measured = (t.v[b].x() - t.v[a].x()) / (t.t[b] - t.t[a]);
  gfem::Vec3 rolling = gfem::Vec3::Zero();  // the touching contact's spring
  for (const gfem::PairList* pairs : {&sim.contacts().plane_pairs, &sim.contacts().facet_contacts.pairs})
    for (std::size_t p = 0; p < pairs->size(); ++p)
      if (pairs->record[p].touching) rolling = pairs->rolling[p];
  CAPTURE(measured, acceleration, rolling.norm(), cap);
  CHECK(measured == Approx(acceleration).epsilon(2e-3));
  CHECK(rolling.norm() == Approx(cap).epsilon(1e-9));
  CHECK(run.energy_rise <= 1e-12 * std::abs(run.first_energy));
}

TEST_CASE("a rolling couple between two spheres turns them both, equal and opposite", "[contact][rolling]") {
  const double mu_r = 0.2;
  const std::string toml = fmt::format(R"([run]
dt = 1e-6
end_time = 1.0
initial_overlap_tolerance = 0.1

[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = 7800.0

[[interaction]]
materials = ["steel", "steel"]
normal = "hooke"
stiffness = 1e5
restitution = 1.0
rolling_model = "constant_torque"
rolling_friction = {}

[[sphere]]
material = "steel"
radius = 0.01
position = [0.0, 0.0, 0.0]
spin = [0.0, 3.0, 4.0]

[[sphere]]
material = "steel"
radius = 0.02
position = [0.0299, 0.0, 0.0]
spin = [0.0, -1.0, 0.0]
)",
                                       mu_r);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  sim.step();
  const gfem::ForceRecord& r = sim.contacts().sphere_pairs.record.at(0);
  REQUIRE(r.touching);
  // Frictionless: the couple is the whole torque. The normal is x; the
  // relative spin (0, 4, 4) rolls along (0, 4, 4) less its x part, i.e. all of it.
  const double overlap = 0.03 - 0.0299, r_eff = 0.01 * 0.02 / 0.03;
  const double couple = mu_r * r_eff * 1e5 * overlap;
  const gfem::Vec3 expected = -couple * gfem::Vec3(0.0, 1.0, 1.0).normalized();
  CAPTURE(r.torque_first.transpose(), r.torque_second.transpose(), expected.transpose());
  CHECK((r.torque_first - expected).norm() < 1e-12 * couple);
  CHECK((r.torque_second + expected).norm() < 1e-12 * couple);
}

namespace {

// The frictional pile of the determinism tests with rolling resistance:
// epsd between the grains, constant_torque against the walls.
std::string rolling_pile() {
  std::string toml = gfem::test::frictional_grains_toml("0.06", "[0.05, 0.05, 0.05]");
  toml = gfem::test::input::with(toml, "friction = 0.4\n",
                                 "friction = 0.4\nrolling_model = \"epsd\"\nrolling_friction = 0.3\n"
                                 "rolling_damping_ratio = 0.3\n");
  return toml + R"(
[[material]]
name = "wall"
young = 1e8
poisson = 0.3
density = 2500.0

[[interaction]]
materials = ["grain", "wall"]
normal = "hertz"
restitution = 0.6
friction = 0.4
rolling_model = "constant_torque"
rolling_friction = 0.2
)" + gfem::test::open_box_toml("wall", gfem::Vec3::Zero(), gfem::Vec3(0.05, 0.05, 0.2));
}

std::uint64_t run_steps(gfem::Simulation& sim, std::uint64_t until_step) {
  while (sim.steps() < until_step) sim.step();
  return gfem::state_hash(sim.model().nodes);
}

std::size_t with_rolling_spring(const gfem::PairList& pairs) {
  std::size_t n = 0;
  for (const gfem::Vec3& m : pairs.rolling) n += !m.isZero();
  return n;
}

constexpr std::uint64_t kPileSteps = 3000;

}  // namespace

TEST_CASE("a pile with rolling resistance ends in the same bits on 1 and 2 threads and after a checkpoint",
          "[contact][rolling][determinism][checkpoint]") {
  const gfem::Scenario scenario = gfem::test::scenario_from(rolling_pile());
  std::uint64_t serial = 0;
  {
    const gfem::ThreadLimit limit(1);
    gfem::Simulation whole = gfem::test::simulation_from(scenario);
    serial = run_steps(whole, kPileSteps);
  }
  const gfem::ThreadLimit limit(2);
  gfem::Simulation two = gfem::test::simulation_from(scenario);
  CHECK(fmt::format("{:016x}", run_steps(two, kPileSteps)) == fmt::format("{:016x}", serial));

  gfem::Simulation first_part = gfem::test::simulation_from(scenario);
  run_steps(first_part, 2 * kPileSteps / 3);
  INFO("epsd springs are loaded at the checkpoint");
  REQUIRE(with_rolling_spring(first_part.contacts().sphere_pairs) > 20);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / fmt::format("gfem_test_rolling_{}.gfem", ::getpid());
  gfem::CheckpointIdentity identity;
  identity.scenario_crc = scenario.source_crc;
  gfem::write_checkpoint(file, first_part, identity, {});
  gfem::Simulation resumed = gfem::test::simulation_from(scenario);
  gfem::restore(resumed, gfem::read_checkpoint(file, identity, scenario.model));
  std::filesystem::remove(file);
  CHECK(fmt::format("{:016x}", run_steps(resumed, kPileSteps)) == fmt::format("{:016x}", serial));
}

TEST_CASE("grains with epsd rolling on a shell bin resume from a checkpoint to the same bits",
          "[contact][rolling][determinism][checkpoint][shell]") {
  const bool rigid = GENERATE(true, false);
  CAPTURE(rigid);
  std::string toml = gfem::test::pile_in_shell_bin_toml(rigid);
  toml = gfem::test::input::with(toml, "materials = [\"grain\", \"sheet\"]",
                                 "materials = [\"grain\", \"sheet\"]\nrolling_model = \"epsd\"\n"
                                 "rolling_friction = 0.3\nrolling_damping_ratio = 0.3");
  const gfem::Scenario scenario = gfem::test::scenario_from(toml);
  constexpr std::uint64_t kLast = 1500, kAt = 500;  // at 500 steps the grains lie on the floor
  gfem::Simulation whole = gfem::test::simulation_from(scenario);
  const std::uint64_t expected = run_steps(whole, kLast);
  gfem::Simulation first_part = gfem::test::simulation_from(scenario);
  run_steps(first_part, kAt);
  INFO("epsd springs on facet contacts at the checkpoint");
  REQUIRE(with_rolling_spring(first_part.contacts().facet_contacts.pairs) > 5);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / fmt::format("gfem_test_rolling_bin_{}.gfem", ::getpid());
  gfem::CheckpointIdentity identity;
  identity.scenario_crc = scenario.source_crc;
  gfem::write_checkpoint(file, first_part, identity, {});
  gfem::Simulation resumed = gfem::test::simulation_from(scenario);
  gfem::restore(resumed, gfem::read_checkpoint(file, identity, scenario.model));
  std::filesystem::remove(file);
  CHECK(fmt::format("{:016x}", run_steps(resumed, kLast)) == fmt::format("{:016x}", expected));
}

TEST_CASE("a checkpoint of an older format is refused for a model with an epsd law", "[contact][rolling][checkpoint]") {
  const gfem::Scenario scenario = gfem::test::scenario_from(rolling_pile());
  gfem::Simulation sim = gfem::test::simulation_from(scenario);
  run_steps(sim, 10);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / fmt::format("gfem_test_rolling_old_{}.gfem", ::getpid());
  gfem::CheckpointIdentity identity;
  identity.scenario_crc = scenario.source_crc;
  gfem::write_checkpoint(file, sim, identity, {});
  // The format version is the header's 4 bytes after the 8-byte magic (tasks/checkpoint.hpp).
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    const std::uint32_t six = 6;
    f.seekp(8);
    f.write(reinterpret_cast<const char*>(&six), sizeof six);
  }
  CHECK_THROWS_WITH(gfem::read_checkpoint(file, identity, scenario.model),
                    Catch::Matchers::Contains("checkpoint format 6 holds no rolling resistance history") &&
                        Catch::Matchers::Contains("epsd"));
  std::filesystem::remove(file);
}

namespace {
using namespace gfem::test::input;

// A valid scenario whose interaction is Hooke's, e = 0.5, and `law_lines`
// (support/input.hpp).
std::string scenario_with(const std::string& law_lines) { return one_sphere_with_law("restitution = 0.5\n" + law_lines); }
}  // namespace

TEST_CASE("rolling resistance keys are refused at their key when wrong, missing or without their model",
          "[contact][rolling][input]") {
  SECTION("unknown model") {
    const std::string toml = scenario_with("rolling_model = \"sds\"");
    require_refused(toml, spot_of(toml, "rolling_model = \"sds\"", "\"sds\""),
                    {"[[interaction]] #1.rolling_model", "unknown model 'sds'", "\"none\"", "\"constant_torque\"",
                     "\"epsd\""});
  }
  SECTION("a model without rolling_friction") {
    const std::string toml = scenario_with("rolling_model = \"epsd\"");
    require_refused(toml, spot_of(toml, "rolling_model = \"epsd\"", "\"epsd\""), {"needs rolling_friction"},
                    Column::ignore);
  }
  SECTION("rolling_friction zero or negative") {
    const std::string value = GENERATE(as<std::string>{}, "0.0", "-0.1");
    const std::string line = "rolling_friction = " + value;
    const std::string toml = scenario_with("rolling_model = \"constant_torque\"\n" + line);
    require_refused(toml, spot_of(toml, line, value), {"[[interaction]] #1.rolling_friction"});
  }
  SECTION("rolling_friction without a model") {
    const std::string toml = scenario_with("rolling_friction = 0.1");
    require_refused(toml, spot_of(toml, "rolling_friction = 0.1", "0.1"),
                    {"[[interaction]] #1.rolling_friction", "constant_torque", "epsd"});
  }
  SECTION("rolling_damping_ratio with constant_torque") {
    const std::string toml =
        scenario_with("rolling_model = \"constant_torque\"\nrolling_friction = 0.1\nrolling_damping_ratio = 0.2");
    require_refused(toml, spot_of(toml, "rolling_damping_ratio = 0.2", "0.2"),
                    {"[[interaction]] #1.rolling_damping_ratio", "epsd"});
  }
  SECTION("none by default") {
    CHECK(accepted(scenario_with("")).model.interactions.get(0, 0).rolling.model == gfem::RollingModel::none);
  }
}
