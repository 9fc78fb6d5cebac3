#include "scenarios/contact_law_input.hpp"

#include <fmt/format.h>

#include <optional>
#include <string_view>

#include "scenarios/scenario_error.hpp"
#include "solver/contact/contact_law_table.hpp"

namespace gfem {

namespace {

// The names of the laws that `keep` accepts, as "a, b or c" with `last` for
// "or"; each quoted if `quoted`.
template <class Keep>
std::string law_names(Keep keep, std::string_view last, bool quoted) {
  std::vector<std::string_view> names;
  for (const NormalLawDescriptor& law : kNormalLaws)
    if (keep(law)) names.push_back(law.name);
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? fmt::format(" {} ", last) : std::string(", ");
    text += quoted ? fmt::format("\"{}\"", names[i]) : std::string(names[i]);
  }
  return text;
}

const NormalLawDescriptor& normal_law_of(const TableReader& t) {
  if (!t.has("normal"))
    throw ScenarioError(t.where(), fmt::format("{} is missing the required key 'normal'; expected {}", t.name(),
                                               normal_law_names()));
  const std::string name = t.string("normal");
  const NormalLawDescriptor* law = normal_law_named(name);
  if (!law) t.fail("normal", fmt::format("unknown law '{}'; expected {}", name, normal_law_names()));
  return *law;
}

// A positive number under `key` whose use depends on the law; `why_not` says
// why an unused key is not read, or what to give instead of a refused one.
std::optional<double> law_key(const TableReader& t, std::string_view key, KeyUse use, const std::string& why_not,
                              std::vector<std::string>& warnings) {
  switch (use) {
    case KeyUse::required: return t.positive(key);
    case KeyUse::optional: return t.optional_positive(key);
    case KeyUse::unused:
      if (t.has(key)) {
        warnings.push_back(located_message(t.where(key), "warning",
                                           fmt::format("{}.{} is not used: {}", t.name(), key, why_not)));
        (void)t.number(key);  // still a number, and finite
      }
      return std::nullopt;
    case KeyUse::refused:
      if (t.has(key)) t.fail(key, why_not);
      return std::nullopt;
  }
  __builtin_unreachable();  // not an enumerator
}

// A number >= 0 under `key`, or nothing; `what` names it in the refusal.
std::optional<double> optional_non_negative(const TableReader& t, std::string_view key, std::string_view what) {
  const std::optional<double> v = t.optional_number(key);
  if (v && !(*v >= 0.0)) t.fail(key, fmt::format("expected {} >= 0, found {}", what, *v));
  return v;
}

// The normal dashpot: from the restitution e, or the seed's C_n; exactly one.
void read_normal_dashpot(const TableReader& t, const NormalLawDescriptor& d, ContactLaw& law,
                         std::vector<std::string>& warnings) {
  if (d.normal_damping == KeyUse::refused) {
    (void)law_key(t, "normal_damping", KeyUse::refused,
                  fmt::format("the {} law's dashpot follows from its restitution only; give restitution", d.name),
                  warnings);
  } else {
    law.normal_damping = optional_non_negative(t, "normal_damping", "a normal dashpot C_n in N s/m");
  }
  if (law.normal_damping && t.has("restitution"))
    t.fail("normal_damping", "give restitution or normal_damping (the dashpot it calibrates), not both");
  if (law.normal_damping) return;
  if (!t.has("restitution"))
    throw ScenarioError(t.where(), fmt::format("{} is missing the required key 'restitution' (e in [0, 1]){}",
                                               t.name(),
                                               d.normal_damping == KeyUse::refused
                                                   ? std::string()
                                                   : std::string("; or give 'normal_damping' (C_n in N s/m)")));
  law.restitution = t.number_in("restitution", 0.0, 1.0);
}

// The tangential dashpot, C_s or its ratio of critical; none by default.
void read_tangential_dashpot(const TableReader& t, ContactLaw& law) {
  const auto cs = optional_non_negative(t, "tangential_damping", "a tangential dashpot C_s in N s/m");
  const auto ratio = optional_non_negative(t, "tangential_damping_ratio", "a ratio of critical damping");
  if (cs && ratio) t.fail("tangential_damping_ratio", "give tangential_damping or its ratio, not both");
  const std::string_view key = cs ? "tangential_damping" : "tangential_damping_ratio";
  if ((cs || ratio) && law.friction == 0.0)
    t.fail(key, "has no effect without friction: the tangential force, dashpot included, is bounded by mu F_n; "
                "give friction > 0");
  law.tangential_damping = cs.value_or(0.0);
  law.tangential_damping_ratio = ratio;
}

std::string rolling_model_names() {
  std::string text;
  for (std::size_t i = 0; i < kRollingModels.size(); ++i)
    text += fmt::format("{}\"{}\"", i == 0 ? "" : i + 1 == kRollingModels.size() ? " or " : ", ",
                        kRollingModels[i].name);
  return text;
}

// Rolling resistance (solver/contact/rolling_resistance.hpp): none by default.
void read_rolling(const TableReader& t, RollingLaw& rolling) {
  const RollingModelDescriptor* d = &describe(RollingModel::none);
  if (t.has("rolling_model")) {
    const std::string name = t.string("rolling_model");
    d = rolling_model_named(name);
    if (!d) t.fail("rolling_model", fmt::format("unknown model '{}'; expected {}", name, rolling_model_names()));
  }
  rolling.model = d->model;
  if (d->needs_friction) {
    if (!t.has("rolling_friction"))
      throw ScenarioError(t.where("rolling_model"),
                          fmt::format("{}.rolling_model = \"{}\" needs rolling_friction (mu_r > 0)", t.name(), d->name));
    rolling.friction = t.positive("rolling_friction");
  } else if (t.has("rolling_friction")) {
    t.fail("rolling_friction", "is read by rolling_model = \"constant_torque\" or \"epsd\" only; name the model");
  }
  if (t.has("rolling_damping_ratio") && !d->takes_damping)
    t.fail("rolling_damping_ratio", "is read by rolling_model = \"epsd\" only (a dashpot on its rolling spring)");
  rolling.damping_ratio = optional_non_negative(t, "rolling_damping_ratio", "a ratio of critical damping").value_or(0.0);
}

// The keys of each cohesion model, as (model, key, what it is).
struct CohesionKey {
  CohesionModel model;
  std::string_view key;
  std::string_view what;
};
constexpr CohesionKey kCohesionKeys[] = {
    {CohesionModel::sjkr, "cohesion_energy_density", "k_c in J/m3, > 0"},
    {CohesionModel::jkr, "work_of_adhesion", "w in J/m2, > 0: twice the surface energy"},
};

// Cohesion (solver/contact/cohesion.hpp): none by default. jkr is Hertz's
// law with adhesion, so it needs normal = "hertz" and keeps its pull.
void read_cohesion(const TableReader& t, ContactLaw& law) {
  CohesionLaw& cohesion = law.cohesion;
  if (t.has("cohesion")) {
    const std::string name = t.string("cohesion");
    const CohesionModelDescriptor* d = cohesion_model_named(name);
    if (!d) t.fail("cohesion", fmt::format("unknown model '{}'; expected \"none\", \"sjkr\" or \"jkr\"", name));
    cohesion.model = d->model;
  }
  for (const CohesionKey& k : kCohesionKeys) {
    const std::string_view model = describe(k.model).name;
    if (cohesion.model != k.model) {
      if (t.has(k.key))
        t.fail(k.key, fmt::format("is read by cohesion = \"{}\" only{}", model,
                                  t.has("cohesion") ? "" : "; name the model"));
      continue;
    }
    if (!t.has(k.key))
      throw ScenarioError(t.where("cohesion"),
                          fmt::format("{}.cohesion = \"{}\" needs {} ({})", t.name(), model, k.key, k.what));
  }
  if (cohesion.model == CohesionModel::sjkr) cohesion.energy_density = t.positive("cohesion_energy_density");
  if (cohesion.model != CohesionModel::jkr) return;
  if (law.normal != NormalModel::hertz)
    t.fail("cohesion", fmt::format("\"jkr\" is Hertz's law with adhesion: it needs normal = \"hertz\", not \"{}\"",
                                   describe(law.normal).name));
  cohesion.work_of_adhesion = t.positive("work_of_adhesion");
}

}  // namespace

std::string normal_law_names() {
  return law_names([](const NormalLawDescriptor&) { return true; }, "or", true);
}

ContactLaw read_contact_law(const TableReader& t, std::vector<std::string>& warnings) {
  const NormalLawDescriptor& d = normal_law_of(t);
  ContactLaw law(d.model);
  const std::string from_materials =
      fmt::format("{} takes its stiffness from the materials' young and poisson", d.name);
  law.stiffness = law_key(t, "stiffness", d.stiffness, from_materials, warnings).value_or(0.0);
  read_normal_dashpot(t, d, law, warnings);
  law.friction = t.optional_number("friction").value_or(0.0);
  if (law.friction < 0.0) t.fail("friction", "expected mu >= 0");
  read_tangential_dashpot(t, law);
  read_rolling(t, law.rolling);
  read_cohesion(t, law);
  if (auto kt = t.optional_positive("tangential_stiffness")) law.tangential_stiffness = *kt;
  const std::string ratio_laws = law_names(
      [](const NormalLawDescriptor& l) { return l.tangential_stiffness_ratio != KeyUse::refused; }, "and", false);
  const auto ratio = law_key(t, "tangential_stiffness_ratio", d.tangential_stiffness_ratio,
                             fmt::format("is defined for {} only; give tangential_stiffness", ratio_laws), warnings);
  if (ratio) {
    if (law.tangential_stiffness) t.fail("tangential_stiffness_ratio", "give tangential_stiffness or its ratio, not both");
    law.tangential_stiffness_ratio = *ratio;
  }
  law.clip_attraction = t.boolean("clip_attraction", false);
  if (law.clip_attraction && law.cohesion.model == CohesionModel::jkr)
    t.fail("clip_attraction", "would take away the pull of cohesion = \"jkr\"; leave it false");
  return law;
}

}  // namespace gfem
