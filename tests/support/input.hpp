#pragma once
// Helpers of the bad-input tests: break one thing in a valid scenario, find
// where the broken text is, and require the refusal to point there.
#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/scenario.hpp"

namespace gfem::test::input {

using gfem::ScenarioError;
using Catch::Matchers::Contains;

// The same text with the only occurrence of `from` replaced by `to`.
inline std::string with(const std::string& text, std::string_view from, std::string_view to) {
  INFO("replacing: " << from);
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

// Inserts `line` (no newline) after the only line that contains `anchor`.
inline std::string with_line_after(const std::string& text, std::string_view anchor, std::string_view line) {
  INFO("anchor: " << anchor);
  const std::size_t at = text.find(anchor);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(anchor, at + 1) == std::string::npos);
  const std::size_t eol = text.find('\n', at);
  REQUIRE(eol != std::string::npos);
  std::string out = text;
  out.insert(eol + 1, std::string(line) + "\n");
  return out;
}

struct Spot {
  int line = 0;    // 1-based
  int column = 0;  // 1-based
};

inline Spot spot_at(const std::string& text, std::size_t at) {
  Spot s;
  s.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  const std::size_t line_start = at == 0 ? 0 : text.rfind('\n', at - 1);
  s.column = static_cast<int>(line_start == std::string::npos || at == 0 ? at + 1 : at - line_start);
  return s;
}

// Where the `occurrence`-th `needle` is (0: the only one); with `inner`, where
// the last `inner` inside that needle starts (to point at a value: needle
// "radius = 0", inner "0").
inline Spot spot_of(const std::string& text, std::string_view needle, std::string_view inner = {}, int occurrence = 0) {
  INFO("looking for: " << needle);
  std::size_t at = text.find(needle);
  REQUIRE(at != std::string::npos);
  if (occurrence == 0) {
    REQUIRE(text.find(needle, at + 1) == std::string::npos);  // unique
  } else {
    for (int k = 1; k < occurrence; ++k) {
      at = text.find(needle, at + 1);
      REQUIRE(at != std::string::npos);
    }
  }
  if (!inner.empty()) {
    const std::size_t offset = needle.rfind(inner);
    REQUIRE(offset != std::string_view::npos);
    at += offset;
  }
  return spot_at(text, at);
}

inline std::optional<ScenarioError> error_of(const std::string& toml) {
  try {
    gfem::parse_scenario(toml, "bad.toml");
  } catch (const ScenarioError& e) {
    return e;
  }
  return std::nullopt;
}

enum class Column { check, ignore };

// The scenario is refused at `where`, with every one of `words` in the message.
inline void require_refused(const std::string& toml, Spot where, const std::vector<std::string>& words,
                     Column column = Column::check) {
  INFO("scenario:\n" << toml);
  const auto error = error_of(toml);
  REQUIRE(error.has_value());
  INFO("error: " << error->what());
  CHECK(error->where().file == "bad.toml");
  CHECK(error->where().line == where.line);
  if (column == Column::check) CHECK(error->where().column == where.column);
  else CHECK(error->where().column >= 1);
  for (const std::string& w : words) CHECK_THAT(error->message(), Contains(w));
  const std::string prefix = column == Column::check ? fmt::format("bad.toml:{}:{}: error: ", where.line, where.column)
                                                     : fmt::format("bad.toml:{}:", where.line);
  CHECK(std::string(error->what()).rfind(prefix, 0) == 0);
}

inline gfem::Scenario accepted(const std::string& toml) {
  INFO("scenario:\n" << toml);
  std::optional<gfem::Scenario> s;
  try {
    s = gfem::parse_scenario(toml, "good.toml");
  } catch (const ScenarioError& e) {
    FAIL("refused: " << e.what());
  }
  REQUIRE(s.has_value());
  return std::move(*s);
}

// One steel sphere (r = 10 mm) alone, under a steel-steel [[interaction]] of
// `normal` (with stiffness 1e5, read by hooke and winkler) and the lines
// `law_lines`: a valid scenario where the law's keys are what a test varies.
inline std::string one_sphere_with_law(const std::string& law_lines, const std::string& normal = "hooke") {
  return fmt::format(R"([run]
dt = 1e-6
end_time = 1e-5

[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = 7800.0

[[interaction]]
materials = ["steel", "steel"]
normal = "{}"
stiffness = 1e5
{}

[[sphere]]
material = "steel"
radius = 0.01
position = [0.0, 0.0, 0.1]
)",
                     normal, law_lines);
}

}  // namespace gfem::test::input
