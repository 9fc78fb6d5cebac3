#pragma once
// A guard in front of toml++ 3.3 (Debian 12's): its is_non_ascii_horizontal_
// whitespace reaches TOML_UNREACHABLE, undefined behaviour, for many non-ASCII
// characters met where a value may end (found by fuzzing; e.g. "x = 1 é").
// TOML allows non-ASCII text only inside strings and comments, so anything
// else non-ASCII is refused here, before toml++ sees it.
#include <optional>
#include <string_view>

#include "scenarios/scenario_error.hpp"

namespace gfem {

// Where the first non-ASCII byte outside a string or comment is, if any
// (line and column counted in characters, from 1).
std::optional<SourceLocation> stray_non_ascii(std::string_view text, const std::string& file);

}  // namespace gfem
