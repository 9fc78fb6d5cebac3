// Contact laws one piece at a time (Wang et al. 2006, section 2.3): the
// Hertz normal force, the effective moduli, the Winkler overlap volumes, the
// restitution damping, and the co-rotated Coulomb tangential force.
// Every expected value is worked out here from published closed forms
// (Hertz and the effective moduli: Johnson, Contact Mechanics, 1985, ch. 11;
// Mindlin's k_t = 8 G* sqrt(R* delta): Mindlin 1949; the Hertz dashpot:
// Tsuji, Tanaka & Ishida 1992, Powder Technology 71:239; the linear
// dashpot's zeta(e): the damped oscillator) or from an independent
// computation, never copied from what the solver printed.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "solver/contact/contact_law.hpp"
#include "solver/material.hpp"
#include "solver/contact/overlap_volume.hpp"
#include "solver/contact/restitution.hpp"
#include "support/scenarios.hpp"

namespace {

using gfem::Vec3;
constexpr double pi = std::numbers::pi;

gfem::Material material(double young, double poisson, double density = 1000.0) {
  return gfem::Material{std::string("m"), young, poisson, density};
}

// 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 (Johnson).
double expected_effective_young(const gfem::Material& a, const gfem::Material& b) {
  return 1.0 / ((1.0 - a.poisson * a.poisson) / a.young + (1.0 - b.poisson * b.poisson) / b.young);
}

// 1/G* = (2 - nu1)/G1 + (2 - nu2)/G2, G = E / (2 (1 + nu)).
double expected_effective_shear(const gfem::Material& a, const gfem::Material& b) {
  const double ga = a.young / (2.0 * (1.0 + a.poisson));
  const double gb = b.young / (2.0 * (1.0 + b.poisson));
  return 1.0 / ((2.0 - a.poisson) / ga + (2.0 - b.poisson) / gb);
}

// The linear spring-dashpot damping ratio for restitution e.
double expected_zeta(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(pi * pi + l * l);
}

double relative_error(double measured, double expected) { return std::abs(measured - expected) / std::abs(expected); }

// Composite Simpson rule of f over [a, b] with n (even) intervals.
template <class F>
double simpson(F&& f, double a, double b, int n = 64) {
  if (b <= a) return 0.0;
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

// Volume shared by two balls (centres on the z axis at 0 and d) by summing
// the areas of the intersection's cross-sections along the axis: at height z
// the section is the smaller of the two discs. The integrand has a kink where
// the spheres' surfaces meet, so the integral is split there; each piece is a
// quadratic in z, which Simpson's rule integrates without error.
double numerical_lens_volume(double r1, double r2, double d) {
  auto section = [&](double z) {
    const double a1 = r1 * r1 - z * z;
    const double a2 = r2 * r2 - (z - d) * (z - d);
    return pi * std::max(0.0, std::min(a1, a2));
  };
  const double low = std::max(-r1, d - r2), high = std::min(r1, d + r2);
  if (high <= low) return 0.0;
  double kink = d > 0.0 ? (d * d + r1 * r1 - r2 * r2) / (2.0 * d) : low;
  kink = std::clamp(kink, low, high);
  return simpson(section, low, kink) + simpson(section, kink, high);
}

// A ball of radius r cut by a plane at depth h: the discs from z = r - h to r.
double numerical_cap_volume(double r, double h) {
  const double low = std::max(-r, r - h);
  return simpson([&](double z) { return pi * std::max(0.0, r * r - z * z); }, low, r);
}

}  // namespace

// ---------------------------------------------------------------------------
// Effective moduli and the Hertz force

TEST_CASE("E* is the harmonic combination (1-nu1^2)/E1 + (1-nu2^2)/E2", "[contact]") {
  const auto [e1, nu1, e2, nu2] = GENERATE(table<double, double, double, double>({
      {4.8e10, 0.20, 4.8e10, 0.20},  // glass on glass
      {7.0e10, 0.30, 1.0e20, 0.25},  // aluminium on a (nearly) rigid wall
      {3.8e11, 0.23, 1.0e11, 0.25},  // aluminium oxide on cast iron
  }));
  const gfem::Material a = material(e1, nu1), b = material(e2, nu2);
  CAPTURE(e1, nu1, e2, nu2);
  const double expected = expected_effective_young(a, b);
  CHECK(relative_error(gfem::effective_young(a, b), expected) < 1e-14);
  CHECK(relative_error(gfem::effective_young(b, a), expected) < 1e-14);
  // The law for the pair carries the same modulus.
  gfem::ContactLaw given(gfem::NormalModel::hertz);
  CHECK(relative_error(gfem::make_contact_law(given, a, b).effective_young, expected) < 1e-14);
}

TEST_CASE("E* of a body on a rigid wall is the body's own E/(1-nu^2)", "[contact]") {
  const gfem::Material body = material(7.0e10, 0.3), wall = material(1.0e20, 0.25);
  CHECK(relative_error(gfem::effective_young(body, wall), 7.0e10 / (1.0 - 0.09)) < 1e-8);
  CHECK(relative_error(gfem::effective_shear(body, wall), 7.0e10 / (2.0 * 1.3) / (2.0 - 0.3)) < 1e-8);
}

TEST_CASE("G* is the harmonic combination (2-nu1)/G1 + (2-nu2)/G2", "[contact]") {
  const auto [e1, nu1, e2, nu2] = GENERATE(table<double, double, double, double>({
      {4.8e10, 0.20, 4.8e10, 0.20},
      {3.8e11, 0.23, 1.0e20, 0.25},
      {2.1e11, 0.30, 7.0e10, 0.33},
  }));
  const gfem::Material a = material(e1, nu1), b = material(e2, nu2);
  CAPTURE(e1, nu1, e2, nu2);
  const double expected = expected_effective_shear(a, b);
  CHECK(relative_error(gfem::effective_shear(a, b), expected) < 1e-14);
  gfem::ContactLaw given(gfem::NormalModel::hertz);
  CHECK(relative_error(gfem::make_contact_law(given, a, b).effective_shear, expected) < 1e-14);
}

TEST_CASE("The elastic Hertz force is (4/3) E* sqrt(R*) delta^1.5", "[contact]") {
  const double r_eff = GENERATE(1e-3, 5e-3, 0.1);
  const double delta_over_r = GENERATE(1e-6, 1e-4, 1e-2);
  const gfem::Material glass = material(4.8e10, 0.20), steel = material(2.1e11, 0.30);
  gfem::ContactLaw given(gfem::NormalModel::hertz);
  given.restitution = 1.0;  // no damping
  const gfem::ContactLaw law = gfem::make_contact_law(given, glass, steel);

  const double delta = delta_over_r * r_eff;
  const double e_eff = expected_effective_young(glass, steel);
  const double expected = 4.0 / 3.0 * e_eff * std::sqrt(r_eff) * std::pow(delta, 1.5);
  gfem::NormalGeometry g;
  g.delta = delta;
  g.delta_rate = 3.0;  // approaching; must not matter without damping
  g.r_eff = r_eff;
  g.m_eff = 0.01;
  const gfem::NormalResponse response = gfem::normal_response(law, g);
  CAPTURE(r_eff, delta, expected, response.force);
  CHECK(relative_error(response.force, expected) < 1e-12);
  // dF/d(delta) = 2 E* sqrt(R* delta); stored energy = integral of F = (2/5) F delta.
  CHECK(relative_error(response.stiffness, 2.0 * e_eff * std::sqrt(r_eff * delta)) < 1e-12);
  CHECK(relative_error(response.elastic_energy, 0.4 * expected * delta) < 1e-12);
}

TEST_CASE("The Hertz dashpot is alpha sqrt(m* k_H) delta^(1/4) delta_dot with Tsuji's alpha", "[contact]") {
  const double e = GENERATE(0.1, 0.5, 0.9);
  const gfem::Material glass = material(4.8e10, 0.20);
  gfem::ContactLaw given(gfem::NormalModel::hertz);
  given.restitution = e;
  const gfem::ContactLaw law = gfem::make_contact_law(given, glass, glass);

  gfem::NormalGeometry g;
  g.delta = 1e-6;
  g.delta_rate = -2.0;  // separating
  g.r_eff = 5e-3;
  g.m_eff = 5.9e-3;
  const double k_hertz = 4.0 / 3.0 * expected_effective_young(glass, glass) * std::sqrt(g.r_eff);
  const double alpha = std::sqrt(5.0) * expected_zeta(e);
  const double expected = k_hertz * std::pow(g.delta, 1.5) +
                          alpha * std::sqrt(g.m_eff * k_hertz) * std::pow(g.delta, 0.25) * g.delta_rate;
  CAPTURE(e, alpha, expected);
  CHECK(relative_error(gfem::normal_response(law, g).force, expected) < 1e-12);
}

// ---------------------------------------------------------------------------
// Winkler overlap volumes

TEST_CASE("The lens volume of two spheres matches the integral of its cross-sections", "[contact]") {
  const auto [r1, r2] = GENERATE(table<double, double>({{1.0, 1.0}, {1.0, 0.5}, {0.3, 2.0}, {2e-3, 5e-3}}));
  // From just touching to deeply overlapping, and past the point where the
  // plane of intersection crosses the smaller centre.
  const double depth = GENERATE(1e-3, 0.1, 0.5, 0.9);
  const double d = (r1 + r2) - depth * 2.0 * std::min(r1, r2);
  CAPTURE(r1, r2, d);
  REQUIRE(d > std::abs(r1 - r2));  // a true lens; containment is checked below
  const double expected = numerical_lens_volume(r1, r2, d);
  CAPTURE(expected);
  CHECK(relative_error(gfem::sphere_lens_volume(r1, r2, d), expected) < 1e-10);
  CHECK(relative_error(gfem::sphere_lens_volume(r2, r1, d), expected) < 1e-10);
}

TEST_CASE("The lens volume is zero for spheres apart or just touching", "[contact]") {
  const auto [r1, r2] = GENERATE(table<double, double>({{1.0, 1.0}, {1.0, 0.5}, {2e-3, 5e-3}}));
  CAPTURE(r1, r2);
  CHECK(gfem::sphere_lens_volume(r1, r2, r1 + r2) == 0.0);
  CHECK(gfem::sphere_lens_volume(r1, r2, 1.5 * (r1 + r2)) == 0.0);
  CHECK(numerical_lens_volume(r1, r2, r1 + r2) == 0.0);
}

TEST_CASE("The lens volume of a sphere inside another is the smaller ball", "[contact]") {
  const auto [r1, r2] = GENERATE(table<double, double>({{1.0, 0.5}, {0.3, 2.0}, {1.0, 1.0}}));
  const double fraction = GENERATE(0.0, 0.5, 1.0);  // of |r1 - r2|, the largest distance still inside
  const double d = fraction * std::abs(r1 - r2);
  const double r_small = std::min(r1, r2);
  const double ball = 4.0 / 3.0 * pi * r_small * r_small * r_small;
  CAPTURE(r1, r2, d);
  CHECK(relative_error(gfem::sphere_lens_volume(r1, r2, d), ball) < 1e-14);
  if (d > 0.0) CHECK(relative_error(numerical_lens_volume(r1, r2, d), ball) < 1e-10);
}

TEST_CASE("The lens volume of a small overlap tends to pi R* delta^2", "[contact]") {
  const auto [r1, r2] = GENERATE(table<double, double>({{1.0, 1.0}, {1.0, 0.5}, {2e-3, 5e-3}}));
  const double delta_over_r = GENERATE(1e-4, 1e-6);
  const double r_eff = r1 * r2 / (r1 + r2);
  const double delta = delta_over_r * std::min(r1, r2);
  const double volume = gfem::sphere_lens_volume(r1, r2, r1 + r2 - delta);
  CAPTURE(r1, r2, delta, volume);
  // The next term is of relative order delta / R.
  CHECK(relative_error(volume, pi * r_eff * delta * delta) < 3.0 * delta_over_r);
}

TEST_CASE("The cap volume matches the integral of its cross-sections", "[contact]") {
  const double r = GENERATE(1.0, 2.5e-3);
  const double depth = GENERATE(1e-3, 0.1, 0.5, 1.0, 1.7);  // h / r
  const double h = depth * r;
  CAPTURE(r, h);
  CHECK(relative_error(gfem::sphere_cap_volume(r, h), numerical_cap_volume(r, h)) < 1e-10);
}

TEST_CASE("The cap volume is zero untouched, the whole ball past the far side, pi R delta^2 when shallow",
          "[contact]") {
  const double r = GENERATE(1.0, 2.5e-3);
  const double ball = 4.0 / 3.0 * pi * r * r * r;
  CAPTURE(r);
  CHECK(gfem::sphere_cap_volume(r, 0.0) == 0.0);
  CHECK(gfem::sphere_cap_volume(r, -0.1 * r) == 0.0);
  CHECK(relative_error(gfem::sphere_cap_volume(r, 2.0 * r), ball) < 1e-14);
  CHECK(relative_error(gfem::sphere_cap_volume(r, 3.0 * r), ball) < 1e-14);
  // A plane is a sphere of infinite radius: R* = r.
  const double h = 1e-6 * r;
  CHECK(relative_error(gfem::sphere_cap_volume(r, h), pi * r * h * h) < 3e-6);
}

// ---------------------------------------------------------------------------
// Restitution damping

TEST_CASE("The linear dashpot 2 zeta sqrt(m* k) gives restitution exp(-pi zeta / sqrt(1 - zeta^2))",
          "[contact]") {
  const double e = GENERATE(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9);
  const double zeta = expected_zeta(e);
  CAPTURE(e, zeta);
  // The formula and its inverse agree.
  CHECK(std::abs(std::exp(-pi * zeta / std::sqrt(1.0 - zeta * zeta)) - e) < 1e-12);
  CHECK(std::abs(gfem::linear_damping_ratio(e) - zeta) < 1e-14);
  CHECK(std::abs(gfem::power_law_restitution(1.0, 2.0 * zeta) - e) < 1e-4);
}

TEST_CASE("Tsuji's alpha makes the damped Hertz spring hit restitution e", "[contact]") {
  const double e = GENERATE(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9);
  const double alpha = std::sqrt(5.0) * expected_zeta(e);
  CAPTURE(e, alpha);
  CHECK(std::abs(gfem::tsuji_alpha(e) - alpha) < 1e-14);
  CHECK(std::abs(gfem::power_law_restitution(1.5, gfem::tsuji_alpha(e)) - e) < 1e-4);
}

TEST_CASE("The calibrated damping of the exponent-2 (Winkler) law gives back e", "[contact]") {
  const double e = GENERATE(0.1, 0.3, 0.5, 0.7, 0.9);
  const double a = gfem::power_law_damping_for_restitution(2.0, e);
  CAPTURE(e, a);
  CHECK(a > 0.0);
  CHECK(std::abs(gfem::power_law_restitution(2.0, a) - e) < 1e-4);
}

TEST_CASE("The numerical calibration reproduces the closed forms of exponents 1 and 1.5", "[contact]") {
  const double e = GENERATE(0.2, 0.5, 0.8);
  CAPTURE(e);
  CHECK(gfem::power_law_damping_for_restitution(1.0, e) == Approx(2.0 * expected_zeta(e)).epsilon(1e-3));
  CHECK(gfem::power_law_damping_for_restitution(1.5, e) ==
        Approx(std::sqrt(5.0) * expected_zeta(e)).epsilon(1e-3));
}

TEST_CASE("No damping for e = 1, and an undamped contact gives e = 1", "[contact]") {
  const double p = GENERATE(1.0, 1.5, 2.0);
  CAPTURE(p);
  CHECK(gfem::power_law_damping_for_restitution(p, 1.0) == 0.0);
  CHECK(std::abs(gfem::power_law_restitution(p, 0.0) - 1.0) < 1e-4);
}

// ---------------------------------------------------------------------------
// Tangential force: co-rotation and Coulomb's bound

TEST_CASE("A co-rotated tangential force keeps its length and ends perpendicular to the new normal",
          "[contact]") {
  const double angle_deg = GENERATE(1.0, 30.0, 60.0, 120.0, 170.0);
  const double twist = GENERATE(0.0, 0.4, -2.0);
  const Vec3 old_normal = Vec3(1.0, 2.0, -0.5).normalized();
  const Vec3 force = old_normal.cross(Vec3(0.3, -1.0, 0.8)).normalized() * 7.5;  // in the old plane
  // A finite rotation about an axis not perpendicular to anything in particular.
  const Eigen::AngleAxisd rotation(angle_deg * pi / 180.0, Vec3(0.2, -0.7, 0.4).normalized());
  const Vec3 new_normal = rotation * old_normal;

  const Vec3 rotated = gfem::corotate_tangential({force, old_normal}, new_normal, twist);
  CAPTURE(angle_deg, twist, rotated.transpose());
  CHECK(std::abs(rotated.norm() - force.norm()) < 1e-12 * force.norm());
  CHECK(std::abs(rotated.dot(new_normal)) < 1e-12 * force.norm());
}

TEST_CASE("Co-rotation by a tilt alone is the rotation of the force; a twist turns it about the normal",
          "[contact]") {
  const double angle = GENERATE(0.01, 0.5, 1.5);
  const Vec3 old_normal = Vec3::UnitX();
  const Vec3 force(0.0, 2.0, 1.0);
  // Rotation about an axis perpendicular to the normal: the smallest one.
  const Eigen::AngleAxisd tilt(angle, Vec3(0.0, 0.6, 0.8));
  const Vec3 new_normal = tilt * old_normal;
  CAPTURE(angle);
  CHECK((gfem::corotate_tangential({force, old_normal}, new_normal, 0.0) - tilt * force).norm() <
        1e-12 * force.norm());
  // A pure twist about the unchanged normal.
  const Eigen::AngleAxisd twist(angle, old_normal);
  CHECK((gfem::corotate_tangential({force, old_normal}, old_normal, angle) - twist * force).norm() <
        1e-12 * force.norm());
}

TEST_CASE("No stored history co-rotates to no force", "[contact]") {
  CHECK(gfem::corotate_tangential({Vec3::Zero(), Vec3::UnitZ()}, Vec3::UnitX(), 0.3).isZero());
  CHECK(gfem::corotate_tangential({Vec3(1.0, 0.0, 0.0), Vec3::Zero()}, Vec3::UnitZ(), 0.0).isZero());
}

TEST_CASE("The trial tangential force is returned to mu |F_n| along its own direction", "[contact]") {
  const double mu = GENERATE(0.1, 0.5, 1.0);
  const double normal_force = 20.0;
  const double bound = mu * normal_force;
  const Vec3 stored(3.0, 0.0, 0.0);
  const Vec3 slip(0.0, 2e-3, 1e-3);
  const double kt = 1e4;
  const Vec3 trial = stored - kt * slip;  // |trial| = 22.6 N > every bound mu 20 N here
  const Vec3 f = gfem::tangential_force(stored, slip, kt, bound);
  CAPTURE(mu, trial.norm(), f.transpose());
  REQUIRE(trial.norm() > bound);
  CHECK(std::abs(f.norm() - bound) < 1e-12 * bound);
  CHECK((f.normalized() - trial.normalized()).norm() < 1e-12);
}

TEST_CASE("A trial tangential force inside the Coulomb bound is kept as it is", "[contact]") {
  const Vec3 stored(3.0, 0.0, 0.0), slip(0.0, 2e-4, 0.0);
  const double kt = 1e4;
  const Vec3 f = gfem::tangential_force(stored, slip, kt, 100.0);
  CHECK((f - (stored - kt * slip)).norm() < 1e-14);
}

TEST_CASE("Mindlin's tangential stiffness is 8 G* sqrt(R* delta) unless a constant is given", "[contact]") {
  const gfem::Material a = material(3.8e11, 0.23), b = material(1.0e20, 0.25);
  gfem::ContactLaw given(gfem::NormalModel::hertz);
  const gfem::ContactLaw mindlin = gfem::make_contact_law(given, a, b);
  const double r_eff = 2.5e-3, delta = 4e-6;
  CHECK(relative_error(gfem::tangential_stiffness(mindlin, r_eff, delta),
                       8.0 * expected_effective_shear(a, b) * std::sqrt(r_eff * delta)) < 1e-12);
  given.tangential_stiffness = 3.5e5;
  CHECK(gfem::tangential_stiffness(gfem::make_contact_law(given, a, b), r_eff, delta) == 3.5e5);
}

// ---------------------------------------------------------------------------
// A contact pair in rigid rotation, through the whole step
//
// Two touching steel spheres with friction are first slid a little against
// each other to store a tangential force, then carried as one rigid body
// about an axis through their contact point. Nothing in a rigid motion
// strains the contact, so the normal force and the length of the tangential
// force must not change; the force must only turn with the pair.
//
// Free flight cannot carry the pair round a circle (no force holds the
// centres on it), so the motion is prescribed: before every step the test
// puts both spheres where the rigid rotation has them, with the velocities
// v = w x (x - c) and spin w, and lets the real step (detection, contact
// kernel, co-rotation, history carry over list rebuilds) compute the contact.

namespace {

struct PairReading {
  double normal_force;  // N, > 0 pushing apart
  Vec3 tangential;      // N, on sphere 0
  Vec3 normal;          // from sphere 0 to sphere 1
};

PairReading read_pair(const gfem::Simulation& sim) {
  const gfem::PairList& pairs = sim.contacts().sphere_pairs;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    if (pairs.first[p] != 0 || pairs.second[p] != 1 || !pairs.record[p].touching) continue;
    const Vec3 n = pairs.history[p].normal;
    return {-pairs.record[p].force.dot(n), pairs.history[p].force, n};
  }
  FAIL("spheres 0 and 1 are not touching");
  return {};
}

}  // namespace

TEST_CASE("A contact pair in rigid rotation keeps its normal force and the length of its tangential force",
          "[contact]") {
  const double total_angle = GENERATE(0.5, 2.0);  // rad, of the rigid rotation
  const double radius = 0.01, overlap = 1e-5;   // m
  const double kn = 1e6, kt = 4e5, mu = 0.5;   // F_n = 10 N, bound 5 N
  const double dt = 1e-6;                       // s
  const std::string toml = fmt::format(R"(
[run]
dt = {dt}
end_time = 1.0
initial_overlap_tolerance = 0.01
[[material]]
name = "steel"
young = 2.1e11
poisson = 0.3
density = 7800.0
[[interaction]]
materials = ["steel", "steel"]
normal = "hooke"
stiffness = {kn}
restitution = 1.0
friction = {mu}
tangential_stiffness = {kt}
[[sphere]]
material = "steel"
radius = {r}
position = [{x0}, 0.0, 0.0]
[[sphere]]
material = "steel"
radius = {r}
position = [{x1}, 0.0, 0.0]
)",
                                       fmt::arg("dt", dt), fmt::arg("kn", kn), fmt::arg("mu", mu),
                                       fmt::arg("kt", kt), fmt::arg("r", radius),
                                       fmt::arg("x0", -(radius - 0.5 * overlap)),
                                       fmt::arg("x1", radius - 0.5 * overlap));
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  auto& nodes = sim.model().nodes;
  const std::uint32_t n0 = sim.model().spheres.node[0], n1 = sim.model().spheres.node[1];

  // 1. Preload: slide sphere 0 along +y relative to sphere 1 by `slip` over 100 steps.
  const double slip = 1e-5;  // m; k_t slip = 4 N < mu F_n = 5 N
  const int preload_steps = 100;
  const Vec3 half_rate = Vec3::UnitY() * (0.5 * slip / (preload_steps * dt));
  const Vec3 start0 = nodes.position[n0], start1 = nodes.position[n1];
  for (int n = 0; n < preload_steps; ++n) {
    nodes.position[n0] = start0 + half_rate * (n * dt);
    nodes.position[n1] = start1 - half_rate * (n * dt);
    nodes.velocity[n0] = half_rate;
    nodes.velocity[n1] = -half_rate;
    nodes.angular_velocity[n0] = nodes.angular_velocity[n1] = Vec3::Zero();
    sim.step();
  }
  const PairReading preloaded = read_pair(sim);
  CAPTURE(preloaded.normal_force, preloaded.tangential.transpose());
  // Sanity of the preload: the spring stretched by the slip, against it.
  REQUIRE(preloaded.tangential.norm() == Approx(kt * slip).epsilon(0.02));
  REQUIRE(preloaded.tangential.y() < 0.0);

  // 2. Rigid rotation about an axis through the contact point, oblique to the
  // normal so that it both tilts the normal and twists the pair about it.
  const Vec3 x0 = nodes.position[n0], x1 = nodes.position[n1];  // where the last step put them
  const Vec3 centre = 0.5 * (x0 + x1);                          // equal radii: the contact point
  const int steps = 3000;
  const Vec3 axis = Vec3(0.6, 0.48, 0.64).normalized();
  const Vec3 spin = axis * (total_angle / (steps * dt));
  CAPTURE(total_angle, spin.transpose());

  // The first rotated step fixes the reference (the normal moved from the
  // preload's last state to x0, x1 and is re-read there).
  double f_n0 = 0.0, f_t0 = 0.0;
  double worst_normal = 0.0, worst_length = 0.0, worst_perpendicular = 0.0;
  Vec3 first_tangential = Vec3::Zero();
  for (int n = 0; n <= steps; ++n) {
    const Eigen::AngleAxisd rotation(total_angle * n / steps, axis);
    const Vec3 p0 = centre + rotation * (x0 - centre), p1 = centre + rotation * (x1 - centre);
    nodes.position[n0] = p0;
    nodes.position[n1] = p1;
    nodes.velocity[n0] = spin.cross(p0 - centre);
    nodes.velocity[n1] = spin.cross(p1 - centre);
    nodes.angular_velocity[n0] = nodes.angular_velocity[n1] = spin;
    sim.step();
    const PairReading r = read_pair(sim);
    if (n == 0) {
      f_n0 = r.normal_force;
      f_t0 = r.tangential.norm();
      first_tangential = r.tangential;
      continue;
    }
    worst_normal = std::max(worst_normal, std::abs(r.normal_force - f_n0) / f_n0);
    worst_length = std::max(worst_length, std::abs(r.tangential.norm() - f_t0) / f_t0);
    worst_perpendicular = std::max(worst_perpendicular, std::abs(r.tangential.dot(r.normal)) / f_t0);
    if (n == steps) {
      // The force turned with the pair: compare with the rigid rotation of
      // the first reading (taken at rotation angle 0). Splitting each step's
      // rotation into the smallest tilt and a twist about the new normal errs
      // at third order in the step's angle eps = angle / steps, so over the
      // run the direction may drift by about angle * eps^2.
      const Vec3 expected = rotation * first_tangential;
      const double drift = (r.tangential - expected).norm() / f_t0;
      CAPTURE(drift, sim.contacts().rebuild_count);
      const double step_angle = total_angle / steps;
      CHECK(drift < total_angle * step_angle * step_angle);
      CHECK(sim.contacts().rebuild_count > 1);  // the history survived list rebuilds
    }
  }
  CAPTURE(f_n0, f_t0, worst_normal, worst_length, worst_perpendicular);
  CHECK(f_n0 == Approx(kn * overlap).epsilon(1e-3));
  CHECK(worst_normal < 1e-6);
  CHECK(worst_length < 1e-6);
  CHECK(worst_perpendicular < 1e-9);
}
