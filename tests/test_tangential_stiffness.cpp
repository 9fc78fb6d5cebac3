// The tangential spring set as a fraction of the normal one: at 2/7 the
// tangential-rotational oscillation of a sphere stuck on a wall is exactly as
// fast as its normal bounce (Schaefer, Dippel & Wolf, J. Phys. I France 6,
// 1996), so friction no longer sets a smaller stable step than the normal
// contact (with Mindlin's spring the mode is about 1.8 times faster).
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>

#include "support.hpp"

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
