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
  law.restitution = t.number_in("restitution", 0.0, 1.0);
  law.friction = t.optional_number("friction").value_or(0.0);
  if (law.friction < 0.0) t.fail("friction", "expected mu >= 0");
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
  return law;
}

}  // namespace gfem
