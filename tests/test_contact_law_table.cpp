// The descriptor table of the normal contact laws
// (solver/contact/contact_law_table.hpp) as the scenario reader and
// `gfem check` use it: every law's name reads back as that law, a wrong or
// missing `normal` is refused naming every law, and the contact duration the
// check estimates is each law's closed form, worked out here (the damped
// linear oscillator; Hertz's elastic impact, Johnson, Contact Mechanics,
// 1985, ch. 11), never copied from what the solver printed.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "support/input.hpp"
#include "solver/contact/contact_law_table.hpp"

namespace {

using namespace gfem::test::input;
constexpr double pi = std::numbers::pi;

// Two glass spheres of radius 0.01 m, apart, the second coming at 1 m/s;
// one [[interaction]] whose `normal` line is `normal_line` (empty: none).
constexpr double kRadius = 0.01, kYoung = 4.8e10, kPoisson = 0.2, kDensity = 2800.0;
constexpr double kSpeed = 1.0, kRestitution = 0.5, kStiffness = 1.0e5;

std::string two_glass_spheres(const std::string& normal_line, bool with_stiffness) {
  return fmt::format(R"([run]
dt = 1e-7
end_time = 1e-5

[[material]]
name = "glass"
young = {}
poisson = {}
density = {}

[[interaction]]
materials = ["glass", "glass"]
{}{}restitution = {}

[[sphere]]
material = "glass"
radius = {}
position = [0.0, 0.0, 0.0]

[[sphere]]
material = "glass"
radius = {}
position = [0.03, 0.0, 0.0]
velocity = [{}, 0.0, 0.0]
)",
                     kYoung, kPoisson, kDensity, normal_line.empty() ? "" : normal_line + "\n",
                     with_stiffness ? fmt::format("stiffness = {}\n", kStiffness) : "", kRestitution, kRadius,
                     kRadius, -kSpeed);
}

std::string scenario_for(const gfem::NormalLawDescriptor& law) {
  const bool reads_stiffness = law.stiffness == gfem::KeyUse::required || law.stiffness == gfem::KeyUse::optional;
  return two_glass_spheres(fmt::format("normal = \"{}\"", law.name), reads_stiffness);
}

const gfem::NormalLawDescriptor& any_law() {
  const std::size_t i = GENERATE(range(std::size_t{0}, gfem::kNormalLaws.size()));
  return gfem::kNormalLaws[i];
}

// The linear spring-dashpot damping ratio for restitution e.
double zeta_of(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(pi * pi + l * l);
}

// Hertz's elastic impact at relative speed v: the energy balance
// m* v^2 / 2 = (8/15) E* sqrt(R*) delta_max^(5/2) gives the deepest overlap,
// and t = 2 (delta_max / v) int_0^1 (1 - x^(5/2))^(-1/2) dx, the integral
// being (2/5) B(2/5, 1/2).
double hertz_contact_time(double m_eff, double r_eff, double e_eff, double v) {
  const double delta_max = std::pow(15.0 * m_eff * v * v / (16.0 * e_eff * std::sqrt(r_eff)), 0.4);
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * delta_max / v * integral;
}

}  // namespace

TEST_CASE("every law's name in the table reads back as that law", "[contact][input]") {
  const gfem::NormalLawDescriptor& law = any_law();
  CAPTURE(law.name);
  const gfem::Scenario s = accepted(scenario_for(law));
  CHECK(s.warnings.empty());
  const gfem::ContactLaw& read = s.model.interactions.get(0, 0);
  CHECK(read.normal == law.model);
  CHECK(gfem::describe(read.normal).name == law.name);
  CHECK(read.stiffness == (law.stiffness == gfem::KeyUse::required ? kStiffness : 0.0));
}

TEST_CASE("an unknown normal law is refused at its value, naming every law", "[contact][input]") {
  const std::string name = GENERATE(as<std::string>{}, "hertzian", "Hooke", "", "linear");
  CAPTURE(name);
  const std::string line = fmt::format("normal = \"{}\"", name);
  const std::string toml = two_glass_spheres(line, true);
  std::vector<std::string> words{fmt::format("[[interaction]] #1.normal: unknown law '{}'", name)};
  for (const gfem::NormalLawDescriptor& law : gfem::kNormalLaws) words.push_back(fmt::format("\"{}\"", law.name));
  require_refused(toml, spot_of(toml, line, fmt::format("\"{}\"", name)), words);
}

// docs/scenarios.md: `normal` is required and has no default, so an old
// scenario without it is refused, not read as Hertz.
TEST_CASE("an interaction without a normal law is refused at its header, naming every law", "[contact][input]") {
  const bool with_stiffness = GENERATE(true, false);
  CAPTURE(with_stiffness);
  const std::string toml = two_glass_spheres("", with_stiffness);
  std::vector<std::string> words{"[[interaction]] #1 is missing the required key 'normal'"};
  for (const gfem::NormalLawDescriptor& law : gfem::kNormalLaws) words.push_back(fmt::format("\"{}\"", law.name));
  require_refused(toml, spot_of(toml, "[[interaction]]"), words);
}

TEST_CASE("a tangential_stiffness_ratio is refused for the laws whose table entry refuses it", "[contact][input]") {
  const gfem::NormalLawDescriptor& law = any_law();
  CAPTURE(law.name);
  const std::string toml = with(scenario_for(law), "restitution", "tangential_stiffness_ratio = 0.25\nrestitution");
  if (law.tangential_stiffness_ratio == gfem::KeyUse::refused) {
    std::vector<std::string> words{"[[interaction]] #1.tangential_stiffness_ratio", "give tangential_stiffness"};
    for (const gfem::NormalLawDescriptor& other : gfem::kNormalLaws)
      if (other.tangential_stiffness_ratio != gfem::KeyUse::refused) words.emplace_back(other.name);
    require_refused(toml, spot_of(toml, "tangential_stiffness_ratio = 0.25", "0.25"), words);
  } else {
    CHECK(accepted(toml).model.interactions.get(0, 0).tangential_stiffness_ratio == 0.25);
  }
}

TEST_CASE("make_contact_law refuses a ratio the law does not take", "[contact]") {
  const gfem::NormalLawDescriptor& law = any_law();
  CAPTURE(law.name);
  const gfem::Material glass{"glass", kYoung, kPoisson, kDensity};
  gfem::ContactLaw given(law.model);
  given.stiffness = kStiffness;
  given.tangential_stiffness_ratio = 0.25;
  if (law.tangential_stiffness_ratio == gfem::KeyUse::refused)
    CHECK_THROWS_AS(gfem::make_contact_law(given, glass, glass), std::invalid_argument);
  else
    CHECK_NOTHROW(gfem::make_contact_law(given, glass, glass));
}

TEST_CASE("gfem check's contact time of each law is the law's closed form", "[contact][input]") {
  const gfem::NormalLawDescriptor& law = any_law();
  CAPTURE(law.name);
  const gfem::TimeStepEstimate est = accepted(scenario_for(law)).time_step;
  CAPTURE(est.smallest_contact_time, est.contact_time_source, est.critical_contact_step);
  // The only pair: two equal spheres.
  const double mass = 4.0 / 3.0 * pi * std::pow(kRadius, 3) * kDensity;
  const double m_eff = 0.5 * mass, r_eff = 0.5 * kRadius;
  switch (law.contact_time) {
    case gfem::ContactTimeEstimate::damped_spring: {
      // x'' + 2 zeta omega0 x' + omega0^2 x = 0 is in contact for half a damped period.
      const double zeta = zeta_of(kRestitution), omega0 = std::sqrt(kStiffness / m_eff);
      CHECK(est.smallest_contact_time == Approx(pi / (omega0 * std::sqrt(1.0 - zeta * zeta))).epsilon(1e-12));
      CHECK(est.critical_contact_step ==
            Approx(2.0 / omega0 * (std::sqrt(1.0 + zeta * zeta) - zeta)).epsilon(1e-12));
      break;
    }
    case gfem::ContactTimeEstimate::hertz_impact: {
      // 1/E* = 2 (1 - nu^2) / E; at twice the fastest initial speed.
      const double e_eff = kYoung / (2.0 * (1.0 - kPoisson * kPoisson));
      CHECK(est.smallest_contact_time == Approx(hertz_contact_time(m_eff, r_eff, e_eff, 2.0 * kSpeed)).epsilon(1e-5));
      CHECK(est.critical_contact_step == 0.0);
      break;
    }
    case gfem::ContactTimeEstimate::none:
      CHECK(est.smallest_contact_time == 0.0);
      CHECK(est.contact_time_source.empty());
      CHECK(est.critical_contact_step == 0.0);
      return;
  }
  CHECK(est.contact_time_source == fmt::format("{} contact 'glass'-'glass'", law.name));
}
