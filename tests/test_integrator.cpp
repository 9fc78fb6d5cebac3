// The central-difference update against closed forms: free flight, mass-
// proportional damping, and the rotation of a sphere that slides into rolling.
#include <catch2/catch.hpp>

#include <cmath>

#include "support/scenarios.hpp"

namespace {

std::string one_sphere(const std::string& run_extra, const std::string& sphere_extra) {
  return R"(
[run]
dt = 1e-4
end_time = 0.5
allow_unstable_dt = true  # no contact in the free-flight cases
)" + run_extra + R"(

[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = 7800.0

[[interaction]]
materials = ["steel", "steel"]
normal = "hertz"
restitution = 0.9
friction = 0.3

[[sphere]]
material = "steel"
radius = 0.01
position = [0.1, 0.2, 0.3]
)" + sphere_extra;
}

}  // namespace

TEST_CASE("free flight under gravity follows x0 + v0 t + g t^2 / 2", "[integrator][validation]") {
  const gfem::Vec3 x0(0.1, 0.2, 0.3), v0(1.5, -0.5, 4.0), g(0.0, 0.0, -9.81);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(
      one_sphere("gravity = [0.0, 0.0, -9.81]", "velocity = [1.5, -0.5, 4.0]\nspin = [3.0, 0.0, -7.0]")));
  const auto track = gfem::test::track_sphere(sim, 0, 0.5);
  for (std::size_t n = 0; n < track.t.size(); n += 250) {
    const double t = track.t[n];
    CAPTURE(t);
    const gfem::Vec3 x = x0 + v0 * t + 0.5 * g * t * t;
    const gfem::Vec3 v = v0 + g * t;
    CHECK((track.x[n] - x).norm() < 1e-12);
    CHECK((track.v[n] - v).norm() < 1e-12);
    CHECK((track.w[n] - gfem::Vec3(3.0, 0.0, -7.0)).norm() < 1e-12);
  }
}

TEST_CASE("mass-proportional damping decays the velocity as exp(-alpha t)", "[integrator][validation]") {
  const double alpha = GENERATE(1.0, 10.0);  // 1/s
  CAPTURE(alpha);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(
      one_sphere("mass_damping = " + std::to_string(alpha), "velocity = [2.0, 0.0, 0.0]\nspin = [0.0, 5.0, 0.0]")));
  const auto track = gfem::test::track_sphere(sim, 0, 0.5);
  for (std::size_t n = 0; n < track.t.size(); n += 500) {
    const double decay = std::exp(-alpha * track.t[n]);
    CAPTURE(track.t[n]);
    // The trapezoidal damping term is second order: (alpha dt)^2 relative per unit time.
    CHECK(track.v[n].x() == Approx(2.0 * decay).epsilon(1e-5));
    CHECK(track.w[n].y() == Approx(5.0 * decay).epsilon(1e-5));
    // Position: the integral of the velocity, 2 (1 - e^{-alpha t}) / alpha.
    CHECK(track.x[n].x() - 0.1 == Approx(2.0 * (1.0 - decay) / alpha).epsilon(1e-5));
  }
}

TEST_CASE("a sphere sliding on a floor rolls at 5/7 of its speed after 2 v0 / (7 mu g)",
          "[integrator][validation][friction]") {
  // Coulomb friction decelerates the centre by mu g and spins the sphere up
  // by 5 mu g / (2 R) until v = omega R: v = 5/7 v0 at t = 2 v0 / (7 mu g).
  const double v0 = 1.0, mu = 0.3, g = 9.81, radius = 0.01;
  std::string toml = one_sphere("gravity = [0.0, 0.0, -9.81]\n", "velocity = [1.0, 0.0, 0.0]\n") + R"(
[[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)";
  // Rest the sphere on the floor with its static overlap, so it does not bounce.
  const double e_star = 1.0 / (2.0 * (1.0 - 0.09) / 2e11);
  const double mass = 4.0 / 3.0 * M_PI * std::pow(radius, 3) * 7800.0;
  const double static_overlap = std::pow(mass * g / (4.0 / 3.0 * e_star * std::sqrt(radius)), 2.0 / 3.0);
  toml.replace(toml.find("position = [0.1, 0.2, 0.3]"), 26,
               "position = [0.0, 0.0, " + std::to_string(radius - static_overlap) + "]");
  toml.replace(toml.find("dt = 1e-4"), 9, "dt = 2e-7");
  toml.replace(toml.find("end_time = 0.5"), 14, "end_time = 0.14");
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  const auto track = gfem::test::track_sphere(sim, 0, 0.14);

  const double t_roll = 2.0 * v0 / (7.0 * mu * g);
  std::size_t rolling_from = track.t.size();
  for (std::size_t n = 0; n < track.t.size(); ++n)
    if (std::abs(track.v[n].x() - track.w[n].y() * radius) < 1e-3 * v0) {
      rolling_from = n;
      break;
    }
  INFO("final v " << track.v.back().transpose() << " w " << track.w.back().transpose() << " z "
                   << track.x.back().z());
  REQUIRE(rolling_from < track.t.size());
  CHECK(track.t[rolling_from] == Approx(t_roll).epsilon(0.01));
  CHECK(track.v.back().x() == Approx(5.0 / 7.0 * v0).epsilon(2e-3));
  CHECK(track.w.back().y() * radius == Approx(5.0 / 7.0 * v0).epsilon(2e-3));
  // Halfway to rolling the centre has lost mu g t of speed.
  const std::size_t half = rolling_from / 2;
  CHECK(track.v[half].x() == Approx(v0 - mu * g * track.t[half]).epsilon(2e-3));
}
