#include "scenarios/toml_guard.hpp"

#include <fmt/format.h>

namespace gfem {

std::optional<StrayCharacter> stray_character(std::string_view text, const std::string& file) {
  // TOML allows no control character but tab and line endings, anywhere;
  // refusing them first also keeps this scan and toml++ reading alike.
  {
    int line = 1, column = 0;
    for (const char ch : text) {
      const auto c = static_cast<unsigned char>(ch);
      if ((c < 0x20u && c != '\t' && c != '\n' && c != '\r') || c == 0x7fu)
        return StrayCharacter{{file, line, column + 1}, fmt::format("a control character (0x{:02x}) is not allowed", c)};
      if (c == '\n') {
        ++line;
        column = 0;
      } else if ((c & 0xC0u) != 0x80u) {
        ++column;
      }
    }
  }
  int line = 1, column = 0;
  std::size_t i = 0;
  auto advance = [&] {
    const unsigned char c = static_cast<unsigned char>(text[i++]);
    if (c == '\n') {
      ++line;
      column = 0;
    } else if ((c & 0xC0u) != 0x80u) {
      ++column;  // a UTF-8 continuation byte is part of the previous character
    }
  };
  auto starts = [&](std::string_view s) { return text.substr(i, s.size()) == s; };
  constexpr std::string_view opens_string = "\n=[,{.";
  char last_significant = '\n';  // outside strings and comments; '\n' at a line start
  // At a backslash in a basic string: toml++ tests the escaped character for
  // whitespace, which is where its bug lies. No escape is non-ASCII anyway.
  auto escaped_non_ascii = [&]() -> std::optional<StrayCharacter> {
    if (static_cast<unsigned char>(text[i + 1]) < 0x80u) return std::nullopt;
    return StrayCharacter{{file, line, column + 2}, "a backslash escape of a non-ASCII character"};
  };
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80u) return StrayCharacter{{file, line, column + 1}, "a non-ASCII character outside a string or comment"};
    // A quote opens a string only where TOML expects a key or a value; a
    // quote elsewhere (say after "0") is an ordinary character to toml++,
    // which then scans past it, so it must be to this scan too.
    const bool string_may_start = opens_string.find(last_significant) != std::string_view::npos;
    if (c == ' ' || c == '\t' || c == '\r') {
      advance();
      continue;
    }
    if (c == '\n') {
      last_significant = '\n';
      advance();
      continue;
    }
    if ((c == '"' || c == '\'') && !string_may_start) {
      last_significant = static_cast<char>(c);
      advance();
      continue;
    }
    last_significant = static_cast<char>(c);
    if (c == '#') {
      last_significant = '\n';
      while (i < text.size() && text[i] != '\n') advance();
    } else if (starts("\"\"\"") || starts("'''")) {
      const std::string_view close = text.substr(i, 3);
      const bool escapes = close[0] == '"';
      for (int k = 0; k < 3; ++k) advance();
      while (i < text.size() && !starts(close)) {
        // toml++ 3.3 tests the text after a line-ending backslash for
        // whitespace too: non-ASCII text stays out of multi-line basic strings.
        if (escapes && static_cast<unsigned char>(text[i]) >= 0x80u)
          return StrayCharacter{{file, line, column + 1},
                                "non-ASCII text in a multi-line basic string (\"\"\"); use a single-line or a "
                                "literal (\'\'\') string"};
        if (escapes && text[i] == '\\' && i + 1 < text.size()) advance();
        advance();
      }
      for (int k = 0; k < 3 && i < text.size(); ++k) advance();
    } else if (c == '"' || c == '\'') {
      const char close = static_cast<char>(c);
      advance();
      while (i < text.size() && text[i] != close && text[i] != '\n') {
        if (close == '"' && text[i] == '\\' && i + 1 < text.size()) {
          if (const auto bad = escaped_non_ascii()) return bad;
          advance();
        }
        advance();
      }
      if (i < text.size() && text[i] == close) advance();
    } else {
      advance();
    }
  }
  return std::nullopt;
}

}  // namespace gfem
