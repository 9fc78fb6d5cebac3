#include "scenarios/analysis_input.hpp"

#include <fmt/format.h>

#include "scenarios/toml_reader.hpp"

namespace gfem {

const char* analysis_name(AnalysisType type) {
  switch (type) {
    case AnalysisType::dynamic: return "dynamic";
    case AnalysisType::static_analysis: return "static";
    case AnalysisType::modal: return "modal";
  }
  return "";
}

namespace {

constexpr int kMaxModes = 1000;

void read_modal(const TableReader& t, AnalysisSettings& a) {
  if (t.has("modes")) {
    const double modes = t.number("modes");
    if (modes != static_cast<double>(static_cast<long long>(modes)) || modes < 1 || modes > kMaxModes)
      t.fail("modes", fmt::format("expected a whole number of modes in [1, {}], found {}", kMaxModes, modes));
    a.modes = static_cast<int>(modes);
  }
  if (auto shift = t.optional_number("shift_hz")) {
    if (*shift < 0.0) t.fail("shift_hz", fmt::format("expected a frequency >= 0 Hz, found {}", *shift));
    a.shift_hz = *shift;
  }
}

}  // namespace

void read_analysis(const toml::table& root, const std::string& file, Scenario& out) {
  AnalysisSettings& a = out.analysis;
  a.where = {file, 1, 1};
  const toml::node* node = root.get("analysis");
  if (!node) return;
  if (!node->is_table())
    throw ScenarioError(location_of(node->source(), file), "'analysis' must be a table, written [analysis]");
  TableReader t(*node->as_table(), "[analysis]", file, {"type", "geometry", "modes", "shift_hz"});
  a.where = t.where();
  const std::string type = t.has("type") ? t.string("type") : "dynamic";
  if (type == "dynamic") a.type = AnalysisType::dynamic;
  else if (type == "static") a.type = AnalysisType::static_analysis;
  else if (type == "modal") a.type = AnalysisType::modal;
  else t.fail("type", fmt::format("unknown analysis '{}'; expected \"dynamic\", \"static\" or \"modal\"", type));
  // Keys of another analysis are a slip, not something to ignore silently.
  const auto only_for = [&](std::string_view key, AnalysisType owner) {
    if (t.has(key) && a.type != owner)
      t.fail(key, fmt::format("belongs to type = \"{}\"; this is a {} analysis", analysis_name(owner), analysis_name(a.type)));
  };
  only_for("geometry", AnalysisType::static_analysis);
  only_for("modes", AnalysisType::modal);
  only_for("shift_hz", AnalysisType::modal);
  if (t.has("geometry")) {
    const std::string geometry = t.string("geometry");
    if (geometry == "nonlinear")
      t.fail("geometry", "\"nonlinear\" (load steps with Newton iterations) is not available yet; use \"linear\", "
                         "or a dynamic run with [run] mass_damping for a relaxed large-deformation answer");
    if (geometry != "linear") t.fail("geometry", fmt::format("unknown geometry '{}'; expected \"linear\"", geometry));
  }
  if (a.type == AnalysisType::modal) read_modal(t, a);
}

void refuse_structural_spheres(const Scenario& s) {
  if (!s.analysis.structural() || s.sphere_sources.empty()) return;
  std::string entries;
  for (const SphereSource& src : s.sphere_sources)
    entries += fmt::format("\n  {} at {}:{}:{} ({} spheres)", src.entry, src.where.file, src.where.line,
                           src.where.column, src.count);
  throw ScenarioError(s.sphere_sources.front().where,
                      fmt::format("a {} analysis takes no spheres: contact is not part of its stiffness. Load the "
                                  "structure instead with a pressure, point loads or gravity (the weight of a fill as "
                                  "a pressure on the walls), or run it with [analysis] type = \"dynamic\". The "
                                  "spheres:{}",
                                  analysis_name(s.analysis.type), entries));
}

}  // namespace gfem
