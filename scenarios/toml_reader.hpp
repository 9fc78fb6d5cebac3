#pragma once
// Typed, located access to one TOML table of a scenario: every value read is
// checked for type and finiteness, and keys the reader does not know are
// refused, each with the file, line and column of the offending text.
#include <toml++/toml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/scenario_error.hpp"
#include "solver/vec3.hpp"

namespace gfem {

SourceLocation location_of(const toml::source_region& region, const std::string& file);

class TableReader {
 public:
  // `name` is how the table is shown in messages, e.g. "[run]" or "[[sphere]] #3".
  TableReader(const toml::table& table, std::string name, const std::string& file,
              std::initializer_list<std::string_view> allowed_keys)
      : TableReader(table, std::move(name), file, std::span<const std::string_view>(allowed_keys.begin(), allowed_keys.size())) {}
  TableReader(const toml::table& table, std::string name, const std::string& file,
              std::span<const std::string_view> allowed_keys);

  bool has(std::string_view key) const { return table_.contains(key); }

  double number(std::string_view key) const;  // required
  std::optional<double> optional_number(std::string_view key) const;
  double positive(std::string_view key) const;  // required, > 0
  std::optional<double> optional_positive(std::string_view key) const;
  double number_in(std::string_view key, double low, double high) const;  // required, low <= x <= high
  std::optional<double> optional_number_in(std::string_view key, double low, double high) const;
  Vec3 vector(std::string_view key) const;  // required [x, y, z]
  std::optional<Vec3> optional_vector(std::string_view key) const;
  std::string string(std::string_view key) const;
  bool boolean(std::string_view key, bool fallback) const;
  std::vector<std::string> strings(std::string_view key, std::size_t count) const;
  std::vector<double> numbers(std::string_view key) const;  // required, an array of any length
  std::vector<Vec3> vectors(std::string_view key) const;    // required, an array of [x, y, z] of any length
  std::vector<std::int64_t> integers(std::string_view key, std::size_t count) const;  // required, exactly count

  // Where the key's value (or, if absent, the table) is, for later errors.
  SourceLocation where(std::string_view key) const;
  SourceLocation where() const;
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // At element `index` of the array under `key`, as "name.key[index]: message".
  [[noreturn]] void fail_at(std::string_view key, std::size_t index, const std::string& message) const;
  const std::string& name() const { return name_; }

 private:
  const toml::node& require(std::string_view key) const;
  double as_number(std::string_view key, const toml::node& node) const;
  double element_number(std::string_view key, const toml::array& array, std::size_t index) const;

  const toml::table& table_;
  std::string name_;
  const std::string& file_;
};

}  // namespace gfem
