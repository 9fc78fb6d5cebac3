// Cohesion (solver/contact/cohesion.hpp) against closed forms derived here.
// SJKR adds F_c = k_c A to a Hooke contact, A = pi a^2 the area of the
// circle where the undeformed surfaces cross. On a wall a^2 = delta (2 r -
// delta); between spheres a^2 = r1^2 - x^2 with x = (d^2 - r2^2 + r1^2)/(2 d),
// which is 2 R* delta to first order. So near first touch the contact is a
// spring of k - 2 pi k_c R*, plus a stiffening pi k_c delta^2 on a wall: a
// bounce lasts pi sqrt(m* / (k - 2 pi k_c R*)), and as the force is
// conservative (potential -k_c V) an undamped bounce returns at its speed.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "solver/contact/cohesion.hpp"
#include "support/input.hpp"
#include "support/scenarios.hpp"

using namespace gfem::test::input;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double kDensity = 7800.0, kStiffness = 1e5, kG = 9.81;  // kg/m3, N/m, m/s2

double mass_of(double r) { return kDensity * 4.0 / 3.0 * pi * r * r * r; }

// Steel spheres with a Hooke contact of restitution e and SJKR k_c (none for 0).
std::string cohesive_toml(double dt, double end_time, const gfem::Vec3& gravity, double restitution,
                          double energy_density, const std::string& bodies) {
  return fmt::format(R"([run]
dt = {}
end_time = {}
gravity = [{:.17g}, {:.17g}, {:.17g}]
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
restitution = {}
{}
{})",
                     dt, end_time, gravity.x(), gravity.y(), gravity.z(), kDensity, kStiffness, restitution,
                     energy_density > 0.0
                         ? fmt::format("cohesion = \"sjkr\"\ncohesion_energy_density = {:.17g}\n", energy_density)
                         : std::string(),
                     bodies);
}

std::string sphere(double r, const gfem::Vec3& x, const gfem::Vec3& v) {
  return fmt::format("[[sphere]]\nmaterial = \"steel\"\nradius = {}\nposition = [{:.17g}, {:.17g}, {:.17g}]\n"
                     "velocity = [{:.17g}, {:.17g}, {:.17g}]\n\n",
                     r, x.x(), x.y(), x.z(), v.x(), v.y(), v.z());
}

const std::string kFloor = "[[plane]]\nmaterial = \"steel\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";

// Contact duration and rebound speed of the first sphere's bounce along z
// on the floor, or of two spheres along x.
struct Bounce {
  double duration = 0.0;       // s
  double speed_after = 0.0;    // m/s, the first sphere's speed once apart
};

Bounce bounce(gfem::Simulation& sim, double dt, std::uint64_t steps) {
  Bounce b;
  std::uint64_t touching_steps = 0;
  bool started = false, ended = false;
  for (std::uint64_t n = 0; n < steps && !ended; ++n) {
    sim.step();
    const bool touching = sim.touching_contacts() > 0;
    if (touching) started = true, ++touching_steps;
    if (started && !touching) ended = true;
  }
  REQUIRE(ended);
  b.duration = static_cast<double>(touching_steps) * dt;
  b.speed_after = sim.model().nodes.velocity[sim.model().spheres.node[0]].norm();
  return b;
}

}  // namespace

TEST_CASE("cohesion: the SJKR area between two spheres is that of the circle where their surfaces cross",
          "[contact][cohesion]") {
  const double r1 = 0.01, r2 = GENERATE(0.01, 0.004);
  const double delta = GENERATE(1e-6, 1e-4, 2e-3);
  CAPTURE(r2, delta);
  const gfem::CohesionLaw law{gfem::CohesionModel::sjkr, 2.0e5};
  const double d = r1 + r2 - delta;
  // The circle's radius is the altitude onto d of the triangle of sides r1,
  // r2, d (Heron's area).
  const double s = 0.5 * (r1 + r2 + d);
  const double triangle = std::sqrt(s * (s - r1) * (s - r2) * (s - d));
  const double a = 2.0 * triangle / d;
  const gfem::CohesionResponse c = gfem::cohesion_response(law, r1, r2, delta);
  CHECK(c.force == Approx(law.energy_density * pi * a * a).epsilon(1e-9));
  // On a wall: the cap's circle, a^2 = r^2 - (r - delta)^2.
  const gfem::CohesionResponse wall = gfem::cohesion_response(law, r1, 0.0, delta);
  CHECK(wall.force == Approx(law.energy_density * pi * (r1 * r1 - (r1 - delta) * (r1 - delta))).epsilon(1e-9));
  // The potential is -k_c V, V the cap's volume pi delta^2 (3 r - delta) / 3.
  CHECK(wall.energy == Approx(-law.energy_density * pi * delta * delta * (3.0 * r1 - delta) / 3.0).epsilon(1e-12));
}

TEST_CASE("cohesion: a sphere resting on a floor sinks to k delta = m g + k_c pi delta (2 r - delta)",
          "[contact][cohesion]") {
  const double r = 0.01, m = mass_of(r);
  const double kc = GENERATE(0.0, 5e5, 1e6);  // J/m3; below k / (2 pi r) = 1.59e6 the rest is stable
  CAPTURE(kc);
  const double dt = 2e-6;
  gfem::Simulation sim = gfem::test::simulation_from(accepted(
      cohesive_toml(dt, 1.0, gfem::Vec3(0.0, 0.0, -kG), 0.2, kc, sphere(r, gfem::Vec3(0.0, 0.0, r), gfem::Vec3::Zero()) + kFloor)));
  for (int n = 0; n < 60000; ++n) sim.step();
  // pi k_c delta^2 + (k - 2 pi k_c r) delta - m g = 0, the positive root.
  const double a = pi * kc, b = kStiffness - 2.0 * pi * kc * r, c = -m * kG;
  const double expected = a > 0.0 ? (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a) : m * kG / kStiffness;
  const double overlap = r - sim.model().nodes.position[sim.model().spheres.node[0]].z();
  CAPTURE(expected, overlap, m * kG / kStiffness);
  CHECK(overlap == Approx(expected).epsilon(1e-4));
}

TEST_CASE("cohesion: an undamped bounce on a floor lasts pi sqrt(m / (k - 2 pi k_c r)) and returns at its speed",
          "[contact][cohesion]") {
  const double r = 0.01, m = mass_of(r), v0 = 0.01;  // m/s: the overlap stays below 1e-4 r
  const double kc = GENERATE(0.0, 1e6);
  CAPTURE(kc);
  const double k_near = kStiffness - 2.0 * pi * kc * r;
  const double duration = pi * std::sqrt(m / k_near);
  const double dt = duration / 2000.0;
  gfem::Simulation sim = gfem::test::simulation_from(accepted(cohesive_toml(
      dt, 1.0, gfem::Vec3::Zero(), 1.0, kc, sphere(r, gfem::Vec3(0.0, 0.0, r + 1e-7), gfem::Vec3(0.0, 0.0, -v0)) + kFloor)));
  const Bounce b = bounce(sim, dt, 100000);
  CAPTURE(b.duration, duration, b.speed_after);
  CHECK(b.duration == Approx(duration).epsilon(2e-3));
  CHECK(b.speed_after == Approx(v0).epsilon(1e-4));
}

TEST_CASE("cohesion: two spheres of unequal radii bounce for pi sqrt(m* / (k - 2 pi k_c R*))", "[contact][cohesion]") {
  const double r1 = 0.01, r2 = 0.004, m1 = mass_of(r1), m2 = mass_of(r2), v0 = 0.01;
  const double r_eff = r1 * r2 / (r1 + r2), m_eff = m1 * m2 / (m1 + m2);
  const double kc = 2e6;  // 2 pi k_c R* = 0.36 k
  const double duration = pi * std::sqrt(m_eff / (kStiffness - 2.0 * pi * kc * r_eff));
  const double dt = duration / 2000.0;
  // The first sphere comes at v0 onto the second at rest.
  gfem::Simulation sim = gfem::test::simulation_from(accepted(cohesive_toml(
      dt, 1.0, gfem::Vec3::Zero(), 1.0, kc,
      sphere(r1, gfem::Vec3::Zero(), gfem::Vec3(v0, 0.0, 0.0)) +
          sphere(r2, gfem::Vec3(r1 + r2 + 1e-7, 0.0, 0.0), gfem::Vec3::Zero()))));
  const Bounce b = bounce(sim, dt, 100000);
  // Elastic and central: the first leaves at v0 (m1 - m2) / (m1 + m2).
  CAPTURE(b.duration, duration);
  CHECK(b.duration == Approx(duration).epsilon(2e-3));
  CHECK(b.speed_after == Approx(v0 * (m1 - m2) / (m1 + m2)).epsilon(1e-3));
}

TEST_CASE("cohesion: bad cohesion keys are refused at the key", "[contact][cohesion][input]") {
  const std::string good = cohesive_toml(1e-6, 1e-5, gfem::Vec3::Zero(), 0.5, 1e5,
                                         sphere(0.01, gfem::Vec3::Zero(), gfem::Vec3::Zero()));
  const std::string unknown = with(good, "cohesion = \"sjkr\"", "cohesion = \"glue\"");
  require_refused(unknown, spot_of(unknown, "cohesion = \"glue\"", "\"glue\""), {"unknown model 'glue'", "sjkr"});
  const std::string missing = with(good, "cohesion_energy_density = 100000\n", "");
  require_refused(missing, spot_of(missing, "cohesion = \"sjkr\"", "\"sjkr\""), {"needs cohesion_energy_density"});
  const std::string orphan = with(good, "cohesion = \"sjkr\"\n", "");
  require_refused(orphan, spot_of(orphan, "cohesion_energy_density = 100000", "100000"), {"name the model"});
  const std::string negative = with(good, "cohesion_energy_density = 100000", "cohesion_energy_density = -1");
  require_refused(negative, spot_of(negative, "cohesion_energy_density = -1", "-1"), {"cohesion_energy_density"});
}
