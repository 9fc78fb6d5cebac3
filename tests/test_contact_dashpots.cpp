// Seed 001's contact dashpots (Komodromos & Williams, eqs. 6-10): a normal
// dashpot C_n v_n beside Hooke's spring and a tangential one C_s v_s beside
// the tangential spring (solver/contact/contact_dashpots.hpp). The expected
// values are the damped linear oscillator's, derived here:
//   x'' + (C / m) x' + (k / m) x = 0, zeta = C / (2 sqrt(m k)), omega0 = sqrt(k / m);
//   half a damped period in contact, pi / (omega0 sqrt(1 - zeta^2)), and the
//   speed leaving it e = exp(-pi zeta / sqrt(1 - zeta^2)) times the speed arriving;
//   per damped period the amplitude falls by exp(-2 pi zeta / sqrt(1 - zeta^2)).
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "support/input.hpp"
#include "solver/contact/contact_response.hpp"
#include "support/scenarios.hpp"

namespace {

constexpr double pi = std::numbers::pi;
constexpr double kStiffness = 1e5, kRadius = 0.01, kDensity = 7800.0;  // N/m, m, kg/m3

double sphere_mass() { return kDensity * 4.0 / 3.0 * pi * std::pow(kRadius, 3); }

// One steel sphere and a plane z = 0 under the Hooke law with `law_lines`
// added to its [[interaction]]; the sphere at height z0 with velocity v0.
std::string sphere_on_plane(const std::string& law_lines, double z0, const gfem::Vec3& v0, const std::string& run_lines) {
  return fmt::format(R"([run]
dt = 1e-6
end_time = 0.02
{}
[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = {}

[[interaction]]
materials = ["steel", "steel"]
normal = "hooke"
stiffness = {}
{}

[[sphere]]
material = "steel"
radius = {}
position = [0.0, 0.0, {:.17g}]
velocity = [{:.17g}, {:.17g}, {:.17g}]

[[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)",
                     run_lines, kDensity, kStiffness, law_lines, kRadius, z0, v0.x(), v0.y(), v0.z());
}

}  // namespace

TEST_CASE("a Hooke impact with normal_damping C_n has e = exp(-pi zeta / sqrt(1 - zeta^2)) and the damped contact time",
          "[contact][dashpot][validation]") {
  const double zeta = GENERATE(0.05, 0.2, 0.5);
  const double m = sphere_mass(), omega0 = std::sqrt(kStiffness / m);  // a plane: m* = m
  const double cn = 2.0 * zeta * std::sqrt(m * kStiffness);
  const double speed = 0.1;  // m/s, arriving
  const std::string toml = sphere_on_plane(fmt::format("normal_damping = {:.17g}", cn), kRadius + 1e-5,
                                           {0.0, 0.0, -speed}, "gravity = [0.0, 0.0, 0.0]");
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  const auto track = gfem::test::track_sphere(sim, 0, 0.006);
  // The contact lasts while the force is not zero; times are those of the states.
  double first = -1.0, last = -1.0;
  for (std::size_t n = 0; n < track.t.size(); ++n)
    if (track.f[n].z() != 0.0) {
      if (first < 0.0) first = track.t[n];
      last = track.t[n];
    }
  REQUIRE(first > 0.0);
  REQUIRE(track.f.back().z() == 0.0);  // it has left
  const double damped = std::sqrt(1.0 - zeta * zeta);
  const double restitution = track.v.back().z() / speed;
  CAPTURE(zeta, cn, restitution, last - first);
  CHECK(restitution == Approx(std::exp(-pi * zeta / damped)).epsilon(2e-3));
  CHECK(last - first + sim.dt() == Approx(pi / (omega0 * damped)).epsilon(2e-3));
}

// The stuck sphere's tangential mode moves the contact point by s = x - L theta
// (L the lever, centre to contact point): with F the tangential force,
// m x'' = F and I theta'' = -L F, so s'' = F / m_t with m_t = (1/m + L^2/I)^-1
// (2/7 m for a solid sphere), and F = -k_t s - C_s s' makes it a damped
// oscillator of mass m_t. Its slip speed peaks fall by the decrement above.
TEST_CASE("a stuck sphere's tangential oscillation decays with the logarithmic decrement of tangential_damping C_s",
          "[contact][dashpot][validation]") {
  const double zeta = GENERATE(0.02, 0.1);
  const double kt = 3e4, g = 9.81, m = sphere_mass(), inertia = 0.4 * m * kRadius * kRadius;
  const double overlap = m * g / kStiffness;  // at rest under its weight
  const double lever = kRadius - 0.5 * overlap;
  const double m_t = 1.0 / (1.0 / m + lever * lever / inertia);
  const double cs = 2.0 * zeta * std::sqrt(m_t * kt);
  // The normal dashpot keeps the normal contact still; the friction the sphere stuck.
  const std::string law = fmt::format(
      "normal_damping = {:.17g}\nfriction = 10.0\ntangential_stiffness = {}\ntangential_damping = {:.17g}",
      std::sqrt(m * kStiffness), kt, cs);
  const std::string toml = sphere_on_plane(law, kRadius - overlap, {1e-3, 0.0, 0.0},
                                           "gravity = [0.0, 0.0, -9.81]\ninitial_overlap_tolerance = 0.01");
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  const double period = 2.0 * pi / (std::sqrt(kt / m_t) * std::sqrt(1.0 - zeta * zeta));
  const auto track = gfem::test::track_sphere(sim, 0, 5.5 * period);
  std::vector<double> peaks;  // the slip speed's maxima, one a period
  for (std::size_t n = 1; n + 1 < track.t.size(); ++n) {
    auto slip = [&](std::size_t k) { return track.v[k].x() - track.w[k].y() * lever; };
    if (slip(n) > slip(n - 1) && slip(n) >= slip(n + 1) && slip(n) > 0.0) peaks.push_back(slip(n));
  }
  REQUIRE(peaks.size() >= 4);
  const double decrement = std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1);
  const double expected = 2.0 * pi * zeta / std::sqrt(1.0 - zeta * zeta);
  CAPTURE(zeta, cs, peaks.size(), decrement, expected);
  CHECK(decrement == Approx(expected).epsilon(1e-2));
}

TEST_CASE("gfem check's critical step of a Hooke contact with C_n is (2 / omega0)(sqrt(1 + zeta^2) - zeta)",
          "[contact][dashpot][input]") {
  // The check takes two of the lightest spheres (m* = m / 2) and the sphere
  // on the wall (m* = m); the pair of spheres has the shorter step and contact.
  const double zeta = GENERATE(0.0, 0.3, 1.5);
  const double m_eff = 0.5 * sphere_mass(), omega0 = std::sqrt(kStiffness / m_eff);
  const double cn = 2.0 * zeta * std::sqrt(m_eff * kStiffness);
  const std::string toml = sphere_on_plane(fmt::format("normal_damping = {:.17g}", cn), 0.1, {0.0, 0.0, 0.0}, "");
  const gfem::TimeStepEstimate est = gfem::test::input::accepted(toml).time_step;
  CAPTURE(zeta, est.critical_contact_step, est.smallest_contact_time);
  CHECK(est.critical_contact_step == Approx(2.0 / omega0 * (std::sqrt(1.0 + zeta * zeta) - zeta)).epsilon(1e-12));
  if (zeta < 1.0) CHECK(est.smallest_contact_time == Approx(pi / (omega0 * std::sqrt(1.0 - zeta * zeta))).epsilon(1e-12));
}

TEST_CASE("tangential_damping_ratio is C_s = 2 xi_t sqrt(m* k_t)", "[contact][dashpot]") {
  // One contact step with a sticking slip velocity: the force is the spring's
  // -k_t v dt plus the dashpot's -C_s v, and the history keeps the spring's part.
  const double xi = 0.3, kt = 2e4, m_eff = 0.05, dt = 1e-6;
  gfem::ContactLaw law(gfem::NormalModel::hooke);
  law.stiffness = 1e5;
  law.restitution = 1.0;
  law.friction = 1.0;
  law.tangential_stiffness = kt;
  law.tangential_damping_ratio = xi;
  const gfem::Material steel{"steel", 2e11, 0.3, 7800.0};
  law = gfem::make_contact_law(law, steel, steel);
  gfem::ContactKinematics k{};
  k.normal = gfem::Vec3::UnitZ();
  k.overlap = 1e-4;
  k.relative_velocity = {0.01, 0.0, 0.0};  // tangential only
  k.r_eff = kRadius;
  k.m_eff = m_eff;
  k.r1 = kRadius;
  gfem::TangentialHistory history;
  gfem::ForceRecord record;
  (void)gfem::respond(law, k, dt, history, record);
  const double cs = 2.0 * xi * std::sqrt(m_eff * kt);
  CAPTURE(record.force.x(), history.force.x());
  CHECK(record.force.x() == Approx(-(kt * dt + cs) * 0.01).epsilon(1e-12));
  CHECK(history.force.x() == Approx(-kt * dt * 0.01).epsilon(1e-12));
}

TEST_CASE("a sliding contact with a tangential dashpot carries mu F_n, and its spring keeps the rest", "[contact][dashpot]") {
  gfem::ContactLaw law(gfem::NormalModel::hooke);
  law.stiffness = 1e5;
  law.friction = 0.2;
  law.tangential_stiffness = 2e4;
  law.tangential_damping = 5.0;  // N s/m: at 1 m/s the dashpot alone exceeds the bound
  const gfem::Material steel{"steel", 2e11, 0.3, 7800.0};
  law = gfem::make_contact_law(law, steel, steel);
  gfem::ContactKinematics k{};
  k.normal = gfem::Vec3::UnitZ();
  k.overlap = 1e-4;
  k.relative_velocity = {1.0, 0.0, 0.0};
  k.r_eff = kRadius;
  k.m_eff = 0.05;
  k.r1 = kRadius;
  gfem::TangentialHistory history;
  gfem::ForceRecord record;
  const double normal = gfem::respond(law, k, 1e-6, history, record);
  const double bound = 0.2 * normal;
  CAPTURE(normal, record.force.x(), history.force.x());
  CHECK(record.force.x() == Approx(-bound).epsilon(1e-12));
  // bounded force = spring + dashpot, the dashpot being -C_s v
  CHECK(history.force.x() == Approx(-bound + 5.0 * 1.0).epsilon(1e-12));
}

namespace {
using namespace gfem::test::input;

// A valid scenario whose interaction is `law_lines` (support/input.hpp).
std::string scenario_with(const std::string& law_lines, const std::string& normal = "hooke") {
  return one_sphere_with_law(law_lines, normal);
}
}  // namespace

TEST_CASE("normal_damping is refused beside restitution, negative, or for the winkler law, at its key",
          "[contact][dashpot][input]") {
  SECTION("both restitution and normal_damping") {
    const std::string toml = scenario_with("restitution = 0.5\nnormal_damping = 3.0");
    require_refused(toml, spot_of(toml, "normal_damping = 3.0", "3.0"),
                    {"[[interaction]] #1.normal_damping", "give restitution or normal_damping", "not both"});
  }
  SECTION("neither") {
    const std::string toml = scenario_with("friction = 0.1");
    require_refused(toml, spot_of(toml, "[[interaction]]"),
                    {"[[interaction]] #1 is missing the required key 'restitution'", "or give 'normal_damping'"});
  }
  SECTION("negative") {
    const std::string toml = scenario_with("normal_damping = -1.0");
    require_refused(toml, spot_of(toml, "normal_damping = -1.0", "-1.0"), {"normal_damping", "expected", ">= 0"});
  }
  SECTION("winkler") {
    const std::string toml = scenario_with("normal_damping = 3.0", "winkler");
    require_refused(toml, spot_of(toml, "normal_damping = 3.0", "3.0"),
                    {"[[interaction]] #1.normal_damping", "winkler", "give restitution"});
  }
  SECTION("accepted alone") {
    CHECK(*accepted(scenario_with("normal_damping = 3.0")).model.interactions.get(0, 0).normal_damping == 3.0);
  }
}

TEST_CASE("tangential_damping and its ratio are refused together, negative, or without friction, at their key",
          "[contact][dashpot][input]") {
  SECTION("both") {
    const std::string toml =
        scenario_with("restitution = 0.5\nfriction = 0.3\ntangential_damping = 1.0\ntangential_damping_ratio = 0.1");
    require_refused(toml, spot_of(toml, "tangential_damping_ratio = 0.1", "0.1"),
                    {"[[interaction]] #1.tangential_damping_ratio", "not both"});
  }
  SECTION("negative") {
    const std::string toml = scenario_with("restitution = 0.5\nfriction = 0.3\ntangential_damping_ratio = -0.1");
    require_refused(toml, spot_of(toml, "tangential_damping_ratio = -0.1", "-0.1"),
                    {"tangential_damping_ratio", ">= 0"});
  }
  SECTION("without friction") {
    const std::string toml = scenario_with("restitution = 0.5\ntangential_damping = 1.0");
    require_refused(toml, spot_of(toml, "tangential_damping = 1.0", "1.0"),
                    {"[[interaction]] #1.tangential_damping", "without friction", "friction > 0"});
  }
  SECTION("no tangential dashpot by default") {
    const gfem::Scenario s = accepted(scenario_with("restitution = 0.5\nfriction = 0.3"));
    const gfem::ContactLaw& law = s.model.interactions.get(0, 0);
    CHECK(law.tangential_damping == 0.0);
    CHECK_FALSE(law.tangential_damping_ratio.has_value());
  }
}
