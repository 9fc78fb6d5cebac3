#include "scenarios/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace gfem {

SourceLocation location_of(const toml::source_region& region, const std::string& file) {
  return {file, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

namespace {
const char* type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date or time";
    default: return "nothing";
  }
}
}  // namespace

TableReader::TableReader(const toml::table& table, std::string name, const std::string& file,
                         std::span<const std::string_view> allowed_keys)
    : table_(table), name_(std::move(name)), file_(file) {
  // Of several unknown keys, name the first in the file.
  const toml::key* first_unknown = nullptr;
  for (auto&& [key, value] : table_) {
    if (std::find(allowed_keys.begin(), allowed_keys.end(), key.str()) != allowed_keys.end()) continue;
    const auto& here = key.source().begin;
    if (!first_unknown || here.line < first_unknown->source().begin.line ||
        (here.line == first_unknown->source().begin.line && here.column < first_unknown->source().begin.column))
      first_unknown = &key;
  }
  if (first_unknown) {
    std::string expected;
    for (auto k : allowed_keys) expected += (expected.empty() ? "" : ", ") + std::string(k);
    throw ScenarioError(location_of(first_unknown->source(), file_),
                        fmt::format("unknown key '{}' in {}; expected one of: {}", first_unknown->str(), name_,
                                    expected));
  }
}

SourceLocation TableReader::where() const { return location_of(table_.source(), file_); }

SourceLocation TableReader::where(std::string_view key) const {
  if (const toml::node* node = table_.get(key)) return location_of(node->source(), file_);
  return where();
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  throw ScenarioError(where(key), fmt::format("{}.{}: {}", name_, key, message));
}

void TableReader::fail_at(std::string_view key, std::size_t index, const std::string& message) const {
  const toml::array* array = table_.get(key) ? table_.get(key)->as_array() : nullptr;
  if (!array || index >= array->size()) fail(key, message);
  throw ScenarioError(location_of(array->get(index)->source(), file_),
                      fmt::format("{}.{}[{}]: {}", name_, key, index, message));
}

double TableReader::element_number(std::string_view key, const toml::array& array, std::size_t index) const {
  const toml::node& item = *array.get(index);
  if (!item.is_number()) fail_at(key, index, fmt::format("expected a number, found {}", type_name(item)));
  const double value = *item.value<double>();
  if (!std::isfinite(value)) fail_at(key, index, "expected a finite number");
  return value;
}

const toml::node& TableReader::require(std::string_view key) const {
  const toml::node* node = table_.get(key);
  if (!node) throw ScenarioError(where(), fmt::format("{} is missing the required key '{}'", name_, key));
  return *node;
}

double TableReader::as_number(std::string_view key, const toml::node& node) const {
  if (!node.is_number()) fail(key, fmt::format("expected a number, found {}", type_name(node)));
  const double value = *node.value<double>();
  if (!std::isfinite(value)) fail(key, "expected a finite number");
  return value;
}

double TableReader::number(std::string_view key) const { return as_number(key, require(key)); }

std::optional<double> TableReader::optional_number(std::string_view key) const {
  if (const toml::node* node = table_.get(key)) return as_number(key, *node);
  return std::nullopt;
}

double TableReader::positive(std::string_view key) const {
  const double v = number(key);
  if (!(v > 0.0)) fail(key, fmt::format("expected a positive number, found {}", v));
  return v;
}

std::optional<double> TableReader::optional_positive(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return positive(key);
}

double TableReader::number_in(std::string_view key, double low, double high) const {
  const double v = number(key);
  if (v < low || v > high) fail(key, fmt::format("expected a number in [{}, {}], found {}", low, high, v));
  return v;
}

std::optional<double> TableReader::optional_number_in(std::string_view key, double low, double high) const {
  if (!has(key)) return std::nullopt;
  return number_in(key, low, high);
}

Vec3 TableReader::vector(std::string_view key) const {
  const toml::node& node = require(key);
  const toml::array* array = node.as_array();
  if (!array || array->size() != 3)
    fail(key, "expected an array of three numbers [x, y, z]");
  Vec3 v;
  for (std::size_t k = 0; k < 3; ++k) v[static_cast<Eigen::Index>(k)] = element_number(key, *array, k);
  return v;
}

std::optional<Vec3> TableReader::optional_vector(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return vector(key);
}

std::string TableReader::string(std::string_view key) const {
  const toml::node& node = require(key);
  if (!node.is_string()) fail(key, fmt::format("expected a string, found {}", type_name(node)));
  return *node.value<std::string>();
}

bool TableReader::boolean(std::string_view key, bool fallback) const {
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  if (!node->is_boolean()) fail(key, fmt::format("expected true or false, found {}", type_name(*node)));
  return *node->value<bool>();
}

std::vector<std::string> TableReader::strings(std::string_view key, std::size_t count) const {
  const toml::array* array = require(key).as_array();
  if (!array || array->size() != count || !array->is_homogeneous(toml::node_type::string))
    fail(key, fmt::format("expected an array of {} strings", count));
  std::vector<std::string> out;
  for (const auto& item : *array) out.push_back(*item.value<std::string>());
  return out;
}

std::vector<double> TableReader::numbers(std::string_view key) const {
  const toml::array* array = require(key).as_array();
  if (!array) fail(key, fmt::format("expected an array of numbers, found {}", type_name(*table_.get(key))));
  std::vector<double> out;
  for (std::size_t k = 0; k < array->size(); ++k) out.push_back(element_number(key, *array, k));
  return out;
}

std::vector<Vec3> TableReader::vectors(std::string_view key) const {
  const toml::array* array = require(key).as_array();
  if (!array) fail(key, fmt::format("expected an array of vectors [x, y, z], found {}", type_name(*table_.get(key))));
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < array->size(); ++k) {
    const toml::array* v = array->get(k)->as_array();
    if (!v || v->size() != 3) fail_at(key, k, "expected a vector [x, y, z]");
    Vec3 x;
    for (std::size_t d = 0; d < 3; ++d) {
      const toml::node& item = *v->get(d);
      if (!item.is_number() || !std::isfinite(*item.value<double>())) fail_at(key, k, "expected finite numbers");
      x[static_cast<Eigen::Index>(d)] = *item.value<double>();
    }
    out.push_back(x);
  }
  return out;
}

std::vector<std::int64_t> TableReader::integers(std::string_view key, std::size_t count) const {
  const toml::array* array = require(key).as_array();
  if (!array || array->size() != count) fail(key, fmt::format("expected an array of {} integers", count));
  std::vector<std::int64_t> out;
  for (std::size_t k = 0; k < count; ++k) {
    const toml::node& item = *array->get(k);
    if (!item.is_integer()) fail_at(key, k, fmt::format("expected an integer, found {}", type_name(item)));
    out.push_back(*item.value<std::int64_t>());
  }
  return out;
}

}  // namespace gfem
