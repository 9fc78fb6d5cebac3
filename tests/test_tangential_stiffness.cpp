// The tangential spring set as a fraction of the normal one: at 2/7 the
// tangential-rotational oscillation of a sphere stuck on a wall is exactly as
// fast as its normal bounce (Schaefer, Dippel & Wolf, J. Phys. I France 6,
// 1996), so friction no longer sets a smaller stable step than the normal
// contact (with Mindlin's spring the mode is about 1.8 times faster).
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "scenarios/scenario_error.hpp"
#include "support/scenarios.hpp"

TEST_CASE("with k_t = 2/7 k_n a stuck sphere's tangential oscillation has the normal period", "[contact][validation]") {
  const double k = 1e5, r = 0.01, rho = 7800.0, g = 9.81;  // N/m, m, kg/m3, m/s2
  const double mass = rho * 4.0 / 3.0 * M_PI * r * r * r;
  const double overlap = mass * g / k;  // at rest under its weight
  const std::string toml = fmt::format(R"(
[run]
dt = 2e-7
end_time = 0.02
gravity = [0.0, 0.0, -9.81]
initial_overlap_tolerance = 0.01  # it starts at its static overlap, 3e-4 of r

[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = {}

[[interaction]]
materials = ["steel", "steel"]
normal = "hooke"
stiffness = {}
restitution = 1.0
friction = 10.0
tangential_stiffness_ratio = 0.2857142857142857

[[sphere]]
material = "steel"
radius = {}
position = [0.0, 0.0, {:.17g}]
velocity = [1e-3, 0.0, 0.0]

[[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)",
                                       rho, k, r, r - overlap);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  const auto track = gfem::test::track_sphere(sim, 0, 0.02);
  // Slip velocity of the contact point: v_x - w_y (r - delta/2). Rolling
  // (the zero-frequency mode) leaves it alone; the spring's mode oscillates it.
  const double lever = r - 0.5 * overlap;
  std::vector<double> crossings;  // s, upward zero crossings, interpolated
  for (std::size_t n = 1; n < track.t.size(); ++n) {
    const double a = track.v[n - 1].x() - track.w[n - 1].y() * lever;
    const double b = track.v[n].x() - track.w[n].y() * lever;
    if (a < 0.0 && b >= 0.0) crossings.push_back(track.t[n - 1] + (track.t[n] - track.t[n - 1]) * a / (a - b));
  }
  REQUIRE(crossings.size() >= 4);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double normal_period = 2.0 * M_PI * std::sqrt(mass / k);
  CAPTURE(period, normal_period, crossings.size());
  CHECK(period == Approx(normal_period).epsilon(2e-3));
}

namespace {

// The stuck sphere above, its spring k_t = `ratio` k_n (Hooke), at `dt`, on
// a soft steel-like material (E = 2e7 Pa) whose Rayleigh step (1.1e-3 s)
// stays above the steps tried; `speed` m/s along x at the start.
std::string stuck_sphere(double ratio, double dt, bool allow_unstable, double damping_ratio = 0.0, double speed = 1e-3) {
  const double k = 1e5, r = 0.01, rho = 7800.0, g = 9.81;
  const double mass = rho * 4.0 / 3.0 * M_PI * r * r * r;
  const double overlap = mass * g / k;
  return fmt::format(R"(
[run]
dt = {:.17g}
end_time = 1.0
gravity = [0.0, 0.0, -9.81]
initial_overlap_tolerance = 0.01
allow_unstable_dt = {}

[[material]]
name = "ball"
young = 2e7
poisson = 0.3
density = {}

[[material]]
name = "floor"
young = 2e7
poisson = 0.3
density = 7800.0

[[interaction]]  # frictionless: no stick mode, so the estimate is the wall's
materials = ["ball", "ball"]
normal = "hooke"
stiffness = {}
restitution = 1.0

[[interaction]]
materials = ["ball", "floor"]
normal = "hooke"
stiffness = {}
restitution = 1.0
friction = 10.0
tangential_stiffness_ratio = {}
tangential_damping_ratio = {}

[[sphere]]
material = "ball"
radius = {}
position = [0.0, 0.0, {:.17g}]
velocity = [{}, 0.0, 0.0]

[[plane]]
material = "floor"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)",
                     dt, allow_unstable ? "true" : "false", rho, k, k, ratio, damping_ratio, r, r - overlap, speed);
}

// Over a run of `steps`: the largest slip speed of the contact point,
// v_x - w_y (r - delta/2), in each half, and the largest tangential force.
struct StickMode {
  double first_half = 0.0, second_half = 0.0;  // m/s
  double largest_tangential_force = 0.0;       // N
};
StickMode stick_mode(const std::string& toml, std::size_t steps) {
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  const auto track = gfem::test::track_sphere(sim, 0, static_cast<double>(steps) * sim.dt());
  const double lever = 0.01;  // r; the overlap (3e-4 r) changes the amplitudes by less than the test asks
  StickMode a;
  for (std::size_t n = 0; n < track.t.size(); ++n) {
    double& half = n < track.t.size() / 2 ? a.first_half : a.second_half;
    half = std::max(half, std::abs(track.v[n].x() - track.w[n].y() * lever));
    a.largest_tangential_force = std::max(a.largest_tangential_force, std::abs(track.f[n].x()));
  }
  return a;
}

}  // namespace

// The stuck contact's tangential spring with the sphere's rotation has
// omega_t^2 = 3.5 k_t / m (solver/contact/tangential_step.hpp); with k_t = k_n
// its step 2 / omega_t is 0.53 of the normal spring's, and gfem check knows it.
// A tangential dashpot of ratio xi (C_s = 2 xi sqrt(m k_t)) is zeta = xi
// sqrt(3.5) of the mode's critical (its mass is m / 3.5), and its lagging
// force shortens the limit to (2 / omega_t)(sqrt(1 + zeta^2) - zeta).
TEST_CASE("gfem check's tangential-rotational step is where a stuck sphere's stick mode goes unstable",
          "[contact][validation][input]") {
  const double k = 1e5, mass = 7800.0 * 4.0 / 3.0 * M_PI * 1e-6;
  const double xi = GENERATE(0.0, 0.3);
  const double zeta = xi * std::sqrt(3.5);
  const double step = 2.0 * std::sqrt(mass / (3.5 * k)) * (std::sqrt(1.0 + zeta * zeta) - zeta);  // k_t = k
  CAPTURE(xi, zeta, step);
  const auto stuck_sphere = [&](double ratio, double dt, bool allow_unstable) {
    return ::stuck_sphere(ratio, dt, allow_unstable, xi);
  };
  const gfem::Scenario below = gfem::test::scenario_from(stuck_sphere(1.0, 0.95 * step, false));
  CHECK(below.time_step.tangential_exact.step == Approx(step).epsilon(1e-12));
  CHECK(below.time_step.tangential_estimated.step == 0.0);
  CHECK(below.time_step.tangential_exact.step < below.time_step.critical_contact_step);  // the normal spring's is longer
  // Above it the scenario is refused, as above the normal spring's step.
  CHECK_THROWS_WITH(gfem::test::scenario_from(stuck_sphere(1.0, 1.05 * step, false)),
                    Catch::Contains("tangential-rotational step") && Catch::Contains("allow_unstable_dt"));
  // The run: at 0.95 of it the stick mode keeps its amplitude (decays, with
  // the dashpot); at 1.05 (the normal mode still stable: omega_n dt <= 2.1 /
  // sqrt(3.5) = 1.12) it grows, undamped by 1.9 a step: |lambda| of
  // lambda^2 - (2 - (omega dt)^2) lambda + 1 = 0, (omega dt)^2 = 4.41.
  const StickMode stable = stick_mode(stuck_sphere(1.0, 0.95 * step, false), 400);
  const StickMode unstable = stick_mode(stuck_sphere(1.0, 1.05 * step, true), 400);
  const double coulomb_bound = 10.0 * mass * 9.81;  // N, mu m g
  CAPTURE(stable.first_half, stable.second_half, stable.largest_tangential_force, unstable.largest_tangential_force,
          coulomb_bound);
  CHECK(stable.second_half <= 1.01 * stable.first_half);  // kept (xi = 0) or decaying
  CHECK(stable.largest_tangential_force < 0.1 * coulomb_bound);
  // Unstable, the force alternates and grows until the Coulomb bound lets
  // the contact slide.
  CHECK(unstable.largest_tangential_force == Approx(coulomb_bound).epsilon(1e-6));
}

TEST_CASE("with Mindlin's spring the tangential-rotational step is estimated at the fastest impact's overlap, and warned of",
          "[contact][input]") {
  const double r = 0.01, rho = 7800.0, young = 2e8, nu = 0.3, speed = 1.0;
  const double mass = rho * 4.0 / 3.0 * M_PI * r * r * r;
  const std::string toml = fmt::format(R"(
[run]
dt = {{}}
end_time = 1e-3

[[material]]
name = "ball"
young = {}
poisson = {}
density = {}

[[material]]
name = "floor"
young = {}
poisson = {}
density = {}

[[interaction]]  # frictionless: no stick mode, so the estimate is the wall's
materials = ["ball", "ball"]
normal = "hertz"
restitution = 0.9

[[interaction]]
materials = ["ball", "floor"]
normal = "hertz"
restitution = 0.9
friction = 0.5

[[sphere]]
material = "ball"
radius = {}
position = [0.0, 0.0, 0.02]
velocity = [0.0, 0.0, {}]

[[plane]]
material = "floor"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)",
                                       young, nu, rho, young, nu, rho, r, -speed);
  // Against a wall of the same material (E = 2e8 Pa: the Rayleigh step,
  // 3.4e-4 s, stays above the steps tried): E* = E / (2 (1 - nu^2)),
  // G* = G / (2 (2 - nu)) (the law's, Mindlin's), R* = r, m* = m (the balls'
  // law is frictionless: the wall's pair alone); the impact at twice the speed
  // (Johnson eq. 11.24): delta = (15 m v^2 / (16 E* sqrt(R)))^(2/5).
  const double e_star = young / (2.0 * (1.0 - nu * nu));
  const double g_star = young / (2.0 * (1.0 + nu)) / (2.0 * (2.0 - nu));
  const double delta = std::pow(15.0 * mass * 4.0 * speed * speed / (16.0 * e_star * std::sqrt(r)), 0.4);
  const double kt = 8.0 * g_star * std::sqrt(r * delta);
  const double step = 2.0 * std::sqrt(mass / (3.5 * kt));
  const gfem::Scenario quiet = gfem::test::scenario_from(fmt::format(fmt::runtime(toml), 0.5 * step));
  CAPTURE(step, delta, kt);
  CHECK(quiet.time_step.tangential_estimated.step == Approx(step).epsilon(1e-9));
  CHECK(quiet.time_step.tangential_exact.step == 0.0);
  const auto warned = [](const gfem::Scenario& s) {
    return std::any_of(s.warnings.begin(), s.warnings.end(),
                       [](const std::string& w) { return w.find("tangential-rotational step") != std::string::npos; });
  };
  CHECK_FALSE(warned(quiet));
  // Above it: a warning, not a refusal (the overlap was a guess).
  const gfem::Scenario loud = gfem::test::scenario_from(fmt::format(fmt::runtime(toml), 1.2 * step));
  CHECK(warned(loud));
}

// The exact steps are refused above, the estimated ones warned of, each kind
// apart: a smaller estimate (two balls' Mindlin contact at an impact) must
// not hide an exact step (the ball on the floor, Hooke with a ratio) that dt
// exceeds.
TEST_CASE("an exact tangential-rotational step refuses a dt above it though a smaller estimate warns",
          "[contact][input]") {
  const double r = 0.01, rho = 7800.0, k = 9.3e3;
  const double mass = rho * 4.0 / 3.0 * M_PI * r * r * r;
  const double exact = 2.0 * std::sqrt(mass / (3.5 * k));  // about 2e-3 s
  const std::string toml = fmt::format(R"(
[run]
dt = {:.17g}
end_time = 1e-2

[[material]]
name = "ball"
young = 2e6
poisson = 0.3
density = {}

[[interaction]]
materials = ["ball", "ball"]
normal = "hertz"
restitution = 0.9
friction = 0.5

[[interaction]]
materials = ["ball", "ball_floor"]
normal = "hooke"
stiffness = {}
restitution = 0.9
friction = 0.5
tangential_stiffness_ratio = 1.0

[[material]]
name = "ball_floor"
young = 2e6
poisson = 0.3
density = {}

[[sphere]]
material = "ball"
radius = {}
position = [0.0, 0.0, 0.05]
velocity = [0.0, 0.0, -1.0]

[[plane]]
material = "ball_floor"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)",
                                       1.25 * exact, rho, k, rho, r);
  CAPTURE(exact);
  CHECK_THROWS_WITH(gfem::test::scenario_from(toml),
                    Catch::Contains("tangential-rotational step") && Catch::Contains("hooke contact") &&
                        Catch::Contains("allow_unstable_dt"));
  // Allowed to run anyway, both are reported: the estimate is the smaller.
  std::string allowed = toml;
  allowed.replace(allowed.find("end_time = 1e-2"), 15, "end_time = 1e-2\nallow_unstable_dt = true");
  const gfem::Scenario s = gfem::test::scenario_from(allowed);
  CHECK(s.time_step.tangential_exact.step == Approx(exact).epsilon(1e-12));
  CHECK(s.time_step.tangential_estimated.step > 0.0);
  CHECK(s.time_step.tangential_estimated.step < s.time_step.tangential_exact.step);
}
