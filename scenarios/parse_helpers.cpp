#include "scenarios/parse_helpers.hpp"

#include <fmt/format.h>

namespace gfem {

const toml::array* array_of_tables(const toml::table& parent, std::string_view key, const std::string& file) {
  const toml::node* node = parent.get(key);
  if (!node) return nullptr;
  const toml::array* array = node->as_array();
  if (!array || !array->is_array_of_tables())
    throw ScenarioError(location_of(node->source(), file),
                        fmt::format("'{}' must be an array of tables, written [[{}]]", key, key));
  return array;
}

std::uint16_t material_named(const TableReader& t, std::string_view key,
                             const std::map<std::string, std::uint16_t>& material_index) {
  const std::string name = t.string(key);
  const auto it = material_index.find(name);
  if (it == material_index.end()) {
    std::string known;
    for (const auto& [n, i] : material_index) known += (known.empty() ? "'" : ", '") + n + "'";
    t.fail(key, fmt::format("unknown material '{}'{}", name,
                            known.empty() ? " (no [[material]] is defined)" : "; defined: " + known));
  }
  return it->second;
}

}  // namespace gfem
