#pragma once
// A guard in front of toml++ 3.3 (Debian 12's): its is_non_ascii_horizontal_
// whitespace reaches TOML_UNREACHABLE, undefined behaviour, for many non-ASCII
// characters met where a value may end (found by fuzzing; e.g. "x = 1 é").
// TOML allows non-ASCII text only inside strings and comments, so anything
// else non-ASCII is refused here, before toml++ sees it, and so is non-ASCII
// text in a multi-line basic string, where toml++ trips on it too; so are control
// characters, which TOML forbids and which a fuzzer used to get toml++ and
// this scan to disagree about where a string ends.
#include <optional>
#include <string>
#include <string_view>

#include "scenarios/scenario_error.hpp"

namespace gfem {

// The text after a leading UTF-8 byte order mark (EF BB BF), which TOML
// allows and some Windows editors write; the text itself without one.
// Line 1's columns are then counted after it, as an editor shows them.
std::string_view without_byte_order_mark(std::string_view text);

struct StrayCharacter {
  SourceLocation where;  // line and column counted in characters, from 1
  std::string what;
};

// The first control character (other than tab and line endings) anywhere,
// or else the first non-ASCII character outside a string or comment.
std::optional<StrayCharacter> stray_character(std::string_view text, const std::string& file);

}  // namespace gfem
