// Moving walls (docs/scenarios.md, "Moving walls"): a rigid mesh, a plane or
// a support follows its closed-form motion to round-off however many steps
// it takes; the wall's velocity at the contact drags spheres by friction (a
// sphere on a belt); a plane that comes towards spheres rebuilds the lists;
// a restart gives the same bits; gfem check counts the wall's speed; bad
// motions are refused where they are written.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>

#include "solver/state_hash.hpp"
#include "support/input.hpp"
#include "support/paths.hpp"
#include "support/program.hpp"
#include "support/scenarios.hpp"
#include "tasks/checkpoint.hpp"

namespace fs = std::filesystem;

namespace {

using gfem::Vec3;
using gfem::test::input::accepted;
using gfem::test::input::require_refused;
using gfem::test::input::spot_of;

constexpr double kGravity = 9.81;  // m/s2

// x rotated by angle about the axis (unit k) through c: Rodrigues' formula,
// written out apart from the code's rotation matrix.
Vec3 rotated(const Vec3& x, const Vec3& c, const Vec3& k, double angle) {
  const Vec3 r = x - c;
  return c + std::cos(angle) * r + std::sin(angle) * k.cross(r) + (1.0 - std::cos(angle)) * k.dot(r) * k;
}

// The frictional grains in a rigid open box (a square drum) turning about
// the x axis through its centre at `omega` rad/s.
std::string square_drum(double omega) {
  return gfem::test::frictional_grains_toml("0.02", "[0.03, 0.03, 0.03]") + fmt::format(R"(
[[material]]
name = "steel"
young = 1e8
poisson = 0.3
density = 7800.0

[[interaction]]
materials = ["grain", "steel"]
normal = "hertz"
restitution = 0.6
friction = 0.4

[[shell_mesh]]
name = "drum"
shape = "open_box"
material = "steel"
thickness = 0.002
element_size = 0.02
floor_centre = [0.015, 0.015, -0.004]
width_x = 0.08
width_y = 0.08
height = 0.08
rigid = true
motion = {{ kind = "rotate", axis_point = [0.015, 0.015, 0.036], axis = [1.0, 0.0, 0.0], angular_velocity = {} }}
)", omega);
}

}  // namespace

TEST_CASE("a rotating rigid wall's nodes are where the closed-form rotation puts them after many steps",
          "[moving_walls]") {
  constexpr double kOmega = 8.0;  // rad/s: 1 rad in the 6250 steps
  const gfem::Scenario s = accepted(square_drum(kOmega));
  REQUIRE(s.model.motions.node_sets.size() == 1);
  const gfem::MovingNodes& drum = s.model.motions.node_sets[0];
  gfem::Simulation sim = gfem::test::simulation_from(s);
  constexpr std::uint64_t kSteps = 6250;
  while (sim.steps() < kSteps) sim.step();
  const Vec3 c(0.015, 0.015, 0.036), k = Vec3::UnitX();
  const double angle = kOmega * sim.time();
  double worst = 0.0, worst_velocity = 0.0, worst_synchronised = 0.0;  // m, m/s, m
  gfem::SynchronisedState state;
  sim.synchronised(state);
  for (std::size_t i = 0; i < drum.nodes.size(); ++i) {
    const std::uint32_t v = drum.nodes[i];
    const Vec3 expected = rotated(drum.reference[i], c, k, angle);
    worst = std::max(worst, (sim.model().nodes.position[v] - expected).norm());
    // The frames and VTK files draw the synchronised state, of t(n) = t - dt.
    worst_synchronised = std::max(
        worst_synchronised, (state.position[v] - rotated(drum.reference[i], c, k, angle - kOmega * sim.dt())).norm());
    // v(n+1/2), the chord of the last step: omega x r at its middle, to (omega dt)^2 / 24.
    const Vec3 middle = rotated(drum.reference[i], c, k, angle - 0.5 * kOmega * sim.dt());
    worst_velocity = std::max(worst_velocity, (sim.model().nodes.velocity[v] - kOmega * k.cross(middle - c)).norm());
  }
  CAPTURE(angle, worst, worst_synchronised, worst_velocity);
  CHECK(angle == Approx(1.0).epsilon(1e-12));
  const double size = 0.1;  // m, the drum's reach from the axis, about
  CHECK(worst < 1e-15 * 64 * size);          // round-off of one evaluation, not of 6250 steps
  CHECK(worst_synchronised < 1e-12 * size);  // x(n+1) - dt v(n+1/2): the chord's round-off
  const double chord = kOmega * sim.dt();
  CHECK(worst_velocity < kOmega * size * (chord * chord / 24.0 + 1e-9));
  // The grains stayed inside: the drum's facets held them.
  CHECK_FALSE(sim.report().failed());
}

namespace {

// A sphere (r 10 mm) resting on a belt: a plane that starts moving along x
// at belt_speed at t = 0.01 s (a window: a gate's start). Hertz with e 0.2,
// mu 0.5.
std::string sphere_on_belt(double belt_speed, const std::string& end_time);

// The same belt as a rigid plate of two triangles, 1 m square, its upper
// face (half its 2 mm thickness above its mid-surface) at z = 0.
std::string sphere_on_plate_belt(double belt_speed, const std::string& end_time) {
  const std::string plane_belt = sphere_on_belt(belt_speed, end_time);
  return plane_belt.substr(0, plane_belt.find("[[plane]]")) + fmt::format(R"([[shell_mesh]]
name = "belt"
shape = "plate"
corner = [-0.5, -0.5, -0.001]
edge_a = [1.0, 0.0, 0.0]
edge_b = [0.0, 1.0, 0.0]
facets = "triangles"
material = "grain"
thickness = 0.002
rigid = true
motion = {{ kind = "translate", velocity = [{}, 0.0, 0.0], start = 0.01 }}
)", belt_speed);
}

std::string sphere_on_belt(double belt_speed, const std::string& end_time) {
  return fmt::format(R"([run]
dt = 1e-5
end_time = {}
gravity = [0.0, 0.0, -9.81]

[[material]]
name = "grain"
young = 1e8
poisson = 0.3
density = 2500.0

[[interaction]]
materials = ["grain", "grain"]
normal = "hertz"
restitution = 0.2
friction = 0.5

[[sphere]]
material = "grain"
radius = 0.01
position = [0.0, 0.0, 0.01]

[[plane]]
material = "grain"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
motion = {{ kind = "translate", velocity = [{}, 0.0, 0.0], start = 0.01 }}
)", end_time, belt_speed);
}

}  // namespace

TEST_CASE("a sphere on a belt accelerates at mu g until it rolls, at 2/7 of the belt's speed",
          "[moving_walls][friction][facet]") {
  // Sliding, friction mu m g drives the centre (a = mu g) and spins the
  // sphere (alpha = 5 mu g / (2 r)); the contact point's slip V - v - omega r
  // ends when 7/2 mu g t = V: at t* = 2 V / (7 mu g), v = 2 V / 7, the
  // centre having gone mu g t*^2 / 2 on the belt's way.
  constexpr double kBelt = 0.35, kMu = 0.5, kRadius = 0.01, kStart = 0.01;  // m/s, -, m, s
  const double t_star = 2.0 * kBelt / (7.0 * kMu * kGravity);
  const std::string belt = GENERATE(as<std::string>(), "plane", "rigid plate");
  CAPTURE(belt);
  gfem::Simulation sim = gfem::test::simulation_from(
      accepted(belt == "plane" ? sphere_on_belt(kBelt, "0.06") : sphere_on_plate_belt(kBelt, "0.06")));
  const gfem::test::Track track = gfem::test::track_sphere(sim, 0, kStart + t_star + 0.02);
  double worst_sliding = 0.0;  // m/s, against mu g t while it slides
  std::size_t at_t_star = 0;
  for (std::size_t n = 0; n < track.t.size(); ++n) {
    const double tau = track.t[n] - kStart;  // s since the belt started
    if (tau > 0.1 * t_star && tau < 0.9 * t_star)
      worst_sliding = std::max(worst_sliding, std::abs(track.v[n].x() - kMu * kGravity * tau));
    if (tau <= t_star) at_t_star = n;
  }
  // Rolling, the contact's tangential spring rings about the rolling state
  // (undamped): its mean over the last 10 ms, from 10 ms after t*.
  Vec3 v_end = Vec3::Zero(), w_end = Vec3::Zero();
  std::size_t rolling = 0;
  for (std::size_t n = 0; n < track.t.size(); ++n)
    if (track.t[n] > kStart + t_star + 0.01) {
      v_end += track.v[n];
      w_end += track.w[n];
      ++rolling;
    }
  REQUIRE(rolling > 0);
  v_end /= static_cast<double>(rolling);
  w_end /= static_cast<double>(rolling);
  const double travelled = track.x[at_t_star].x() - track.x[0].x();
  CAPTURE(t_star, worst_sliding, v_end, w_end, travelled);
  CHECK(worst_sliding < 1e-3 * kMu * kGravity * t_star);
  CHECK(v_end.x() == Approx(2.0 * kBelt / 7.0).epsilon(2e-3));
  // Rolling without slip on the belt: v - omega_y r = V (omega_y < 0).
  CHECK(v_end.x() - w_end.y() * kRadius == Approx(kBelt).epsilon(2e-3));
  CHECK(travelled == Approx(0.5 * kMu * kGravity * t_star * t_star).epsilon(5e-3));
}

TEST_CASE("a plane that comes towards a sphere faster than the skin allows rebuilds the lists and pushes it",
          "[moving_walls][detection]") {
  // A wall from x = +0.1 m at -1 m/s, towards a sphere resting at x = 0 on a
  // floor: it starts far out of every list (skin 2 mm by default: r / 5)
  // and must still push the sphere, whose centre stays a radius off it.
  constexpr double kSpeed = 1.0, kRadius = 0.01;
  const std::string text = sphere_on_belt(0.0, "0.12") + R"(
[[plane]]
material = "grain"
point = [0.1, 0.0, 0.0]
normal = [-1.0, 0.0, 0.0]
motion = { kind = "translate", velocity = [-1.0, 0.0, 0.0], stop = 0.12 }
)";
  gfem::Simulation sim = gfem::test::simulation_from(accepted(text));
  const gfem::test::Track track = gfem::test::track_sphere(sim, 0, 0.12);
  const double wall_x = 0.1 - kSpeed * track.t.back();
  CAPTURE(wall_x, track.x.back(), track.v.back());
  CHECK_FALSE(sim.report().failed());
  CHECK(track.x.back().x() < wall_x - 0.9 * kRadius);
  CHECK(track.v.back().x() < -0.5 * kSpeed);  // carried along
}

TEST_CASE("a restart in the middle of a run with moving walls ends in the same bits", "[moving_walls][checkpoint]") {
  // The square drum turning, on a vibrating floor plane below it: nodes and
  // a plane driven, contacts with history on both.
  const std::string text = square_drum(8.0) + R"(
[[plane]]
material = "steel"
point = [0.0, 0.0, -0.06]
normal = [0.0, 0.0, 1.0]
motion = { kind = "vibrate", direction = [0.0, 0.0, 1.0], amplitude = 0.002, frequency = 50.0, phase = 0.5 }
)";
  const gfem::Scenario s = accepted(text);
  REQUIRE(s.model.motions.planes.size() == 1);
  constexpr std::uint64_t kHalf = 400, kEnd = 800;
  gfem::Simulation whole = gfem::test::simulation_from(s);
  while (whole.steps() < kEnd) whole.step();

  const gfem_test::TempDir dir("moving_walls_restart");
  const fs::path file = dir / "checkpoint.gfem";
  gfem::CheckpointIdentity identity;
  identity.scenario_crc = s.source_crc;
  {
    gfem::Simulation first = gfem::test::simulation_from(s);
    while (first.steps() < kHalf) first.step();
    gfem::write_checkpoint(file, first, identity, {});
  }
  gfem::Simulation resumed = gfem::test::simulation_from(s);
  gfem::restore(resumed, gfem::read_checkpoint(file, identity, s.model));
  while (resumed.steps() < kEnd) resumed.step();
  CHECK(resumed.contacts().rebuild_count > 1);
  CHECK(gfem::state_hash(resumed.model().nodes) == gfem::state_hash(whole.model().nodes));
  CHECK(resumed.model().planes[0].point == whole.model().planes[0].point);
}

TEST_CASE("a run with moving walls gives the same bits on 1 and 2 threads", "[moving_walls][determinism]") {
  // The drum's nodes and a vibrating plane, rebuilds triggered by both.
  const gfem::Scenario s = accepted(square_drum(8.0) + R"(
[[plane]]
material = "steel"
point = [0.0, 0.0, -0.006]
normal = [0.0, 0.0, 1.0]
motion = { kind = "vibrate", direction = [0.0, 0.0, 1.0], amplitude = 0.004, frequency = 80.0 }
)");
  const gfem::RunSummary one = gfem::test::run_on_threads(s, 1, 0.01);
  const gfem::RunSummary two = gfem::test::run_on_threads(s, 2, 0.01);
  CHECK(one.state_hash == two.state_hash);
}

TEST_CASE("gfem check counts a moving wall's speed as a sphere's in the contact-time estimate", "[moving_walls][check]") {
  // A belt at 2 m/s under a sphere at rest is estimated as the same sphere
  // thrown at 2 m/s on a plane at rest, and as a shorter contact than at
  // 0.5 m/s (Hertz: t_c ~ v^-1/5).
  const std::string belt = sphere_on_belt(2.0, "0.02");
  const gfem::Scenario moving = accepted(belt);
  std::string thrown = gfem::test::input::with(belt, "position = [0.0, 0.0, 0.01]",
                                               "position = [0.0, 0.0, 0.01]\nvelocity = [2.0, 0.0, 0.0]");
  thrown = gfem::test::input::with(thrown, "velocity = [2, 0.0, 0.0]", "velocity = [0.0, 0.0, 0.0]");
  const gfem::Scenario still = accepted(thrown);
  const gfem::Scenario slow = accepted(sphere_on_belt(0.5, "0.02"));
  CAPTURE(moving.time_step.smallest_contact_time, still.time_step.smallest_contact_time,
          slow.time_step.smallest_contact_time);
  CHECK(moving.time_step.smallest_contact_time == still.time_step.smallest_contact_time);
  REQUIRE(moving.time_step.smallest_contact_time > 0.0);
  CHECK(moving.time_step.fastest_wall_speed == 2.0);
  CHECK(moving.time_step.smallest_contact_time / slow.time_step.smallest_contact_time ==
        Approx(std::pow(2.0 / 0.5, -0.2)).epsilon(1e-9));
}

TEST_CASE("gfem check takes the shipped rotating drum and names its wall's fastest point", "[moving_walls][cli]") {
  // drum.stl's rim vertices lie on R = 0.1 m; omega = 1 rad/s.
  const gfem_test::TempDir dir("moving_walls_check");
  const fs::path scenario = fs::path(gfem_test::gfem_source_dir()) / "scenarios" / "rotating_drum.toml";
  const gfem_test::Result r = gfem_test::gfem(dir, "check " + gfem_test::quoted(scenario));
  CAPTURE(r.out, r.err);
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains(fmt::format("moving_walls: 1 (0 planes; fastest point {:.4g} m/s)", 1.0 * 0.1)));
}

TEST_CASE("a motion is refused where it is wrong", "[moving_walls][input]") {
  const std::string belt = sphere_on_belt(0.35, "0.02");
  SECTION("an unknown kind") {
    const std::string text = gfem::test::input::with(belt, "kind = \"translate\"", "kind = \"slide\"");
    require_refused(text, spot_of(text, "\"slide\""), {"[[plane]] #1.motion.kind", "unknown motion 'slide'", "\"rotate\""});
  }
  SECTION("a key of another kind") {
    const std::string text = gfem::test::input::with(belt, "velocity = [0.35", "amplitude = 0.1, velocity = [0.35");
    require_refused(text, spot_of(text, "amplitude"), {"unknown key 'amplitude'", "velocity"});
  }
  SECTION("a stop before the start") {
    const std::string text = gfem::test::input::with(belt, "start = 0.01", "start = 0.01, stop = 0.005");
    require_refused(text, spot_of(text, "0.005"), {"motion.stop", "later than start"});
  }
  SECTION("a rotation about no axis") {
    const std::string text = gfem::test::input::with(
        belt, "kind = \"translate\", velocity = [0.35, 0.0, 0.0]",
        "kind = \"rotate\", axis_point = [0.0, 0.0, 0.0], axis = [0.0, 0.0, 0.0], angular_velocity = 1.0");
    require_refused(text, spot_of(text, "axis = [", "["), {"motion.axis", "non-zero"});
  }
  SECTION("a motion on a deforming shell mesh") {
    std::string text = gfem::test::pile_in_shell_bin_toml(false);
    text = gfem::test::input::with_line_after(text, "rigid = false",
                                              "motion = { kind = \"translate\", velocity = [0.1, 0.0, 0.0] }");
    require_refused(text, spot_of(text, "{ kind = \"translate\""), {"rigid = true", "support"});
  }
  SECTION("a support's motion on a rigid wall") {
    std::string text = gfem::test::pile_in_shell_bin_toml(true);
    text = gfem::test::input::with_line_after(text, "fix = \"clamped\"",
                                              "motion = { kind = \"translate\", velocity = [0.1, 0.0, 0.0] }");
    require_refused(text, spot_of(text, "{ kind = \"translate\""), {"moves as a whole"});
  }
}

TEST_CASE("each kind of motion places a point by its formula, held before start and after stop", "[moving_walls]") {
  // Inside its window [0.1, 0.3] s a motion moves X by its closed form of
  // tau = t - 0.1; its velocity is the time derivative of that place (a
  // central difference, to (h / T)^2); outside, the place is that of the
  // nearer end and the velocity zero.
  const Vec3 X(0.3, -0.2, 0.5);
  gfem::WallMotion m;
  m.start = 0.1;
  m.stop = 0.3;
  const std::string kind = GENERATE(as<std::string>(), "translate", "rotate", "vibrate", "history");
  CAPTURE(kind);
  std::function<Vec3(double)> expected;  // m, at tau
  if (kind == "translate") {
    m.kind = gfem::MotionKind::translate;
    m.velocity = Vec3(1.0, -2.0, 0.5);
    expected = [&](double tau) { return Vec3(X + tau * m.velocity); };
  } else if (kind == "rotate") {
    m.kind = gfem::MotionKind::rotate;
    m.axis_point = Vec3(0.1, 0.1, 0.0);
    m.axis = Vec3(1.0, 2.0, 2.0) / 3.0;
    m.angular_velocity = 5.0;
    expected = [&](double tau) { return rotated(X, m.axis_point, m.axis, 5.0 * tau); };
  } else if (kind == "vibrate") {
    m.kind = gfem::MotionKind::vibrate;
    m.direction = Vec3::UnitZ();
    m.amplitude = 0.01;
    m.frequency = 20.0;
    m.phase = 0.7;
    expected = [&](double tau) {
      return Vec3(X + 0.01 * (std::sin(2.0 * std::numbers::pi * 20.0 * tau + 0.7) - std::sin(0.7)) * Vec3::UnitZ());
    };
  } else {
    m.kind = gfem::MotionKind::history;
    m.times = {0.05, 0.15};
    m.displacements = {Vec3(0.01, 0.0, 0.0), Vec3(0.01, 0.02, 0.0)};
    expected = [&](double tau) {
      const Vec3 u = tau <= 0.05 ? Vec3(0.01 * tau / 0.05, 0.0, 0.0)
                     : tau <= 0.15 ? Vec3(0.01, 0.02 * (tau - 0.05) / 0.1, 0.0)
                                   : Vec3(0.01, 0.02, 0.0);
      return Vec3(X + u);
    };
  }
  for (const double t : {0.0, 0.05, 0.1, 0.12, 0.17, 0.2, 0.26, 0.3, 0.5}) {
    const double tau = std::clamp(t, 0.1, 0.3) - 0.1;
    const Vec3 x = m.placement(t).place(X);
    CAPTURE(t, x, expected(tau));
    CHECK((x - expected(tau)).norm() < 1e-15);
    const bool moving = t >= 0.1 && t < 0.3;
    const Vec3 v = m.velocity_at(t, x);
    if (!moving) {
      CHECK(v.isZero());
      continue;
    }
    constexpr double h = 1e-6;  // s
    const Vec3 slope = (expected(tau + h) - expected(tau - h)) / (2.0 * h);
    CAPTURE(v, slope);
    CHECK((v - slope).norm() < 1e-6 * std::max(1.0, slope.norm()));  // (no time is at a history's kink)
  }
  // Before its start the place is the given one, bit for bit.
  CHECK(m.placement(0.05).place(X) == X);
}
