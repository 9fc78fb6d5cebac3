#include "scenarios/toml_guard.hpp"

#include <vector>

#include <fmt/format.h>

namespace gfem {

std::string_view without_byte_order_mark(std::string_view text) {
  constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
  return text.substr(0, kUtf8Bom.size()) == kUtf8Bom ? text.substr(kUtf8Bom.size()) : text;
}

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
  auto non_ascii_here = [&] {
    return StrayCharacter{{file, line, column + 1}, "a non-ASCII character outside a string or comment"};
  };
  // The scan follows TOML's grammar as far as toml++ reads it before it can
  // stop at an error: keys, `=`, then a value; arrays ([) hold values and
  // inline tables ({) keys, to any depth, across lines.
  std::vector<char> open_values;  // '[' or '{' opened in value position
  bool expect_value = false;      // the next token is a value (after `=`, or in an array)
  // In key position a quote opens a (quoted) key only where a key may start;
  // elsewhere toml++ stops at it as an invalid character, so it must not
  // hide what follows from this scan either.
  constexpr std::string_view key_may_start = "\n[,{.";
  char last_significant = '\n';
  auto after_value = [&] {
    expect_value = false;
    last_significant = 'v';
  };
  // At a backslash in a basic string: toml++ tests the escaped character for
  // whitespace, which is where its bug lies. No escape is non-ASCII anyway.
  auto escaped_non_ascii = [&]() -> std::optional<StrayCharacter> {
    if (static_cast<unsigned char>(text[i + 1]) < 0x80u) return std::nullopt;
    return StrayCharacter{{file, line, column + 2}, "a backslash escape of a non-ASCII character"};
  };
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80u) return non_ascii_here();
    if (c == ' ' || c == '\t' || c == '\r') {
      advance();
      continue;
    }
    if (c == '\n') {
      if (open_values.empty()) expect_value = false;
      last_significant = '\n';
      advance();
      continue;
    }
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') advance();
      continue;
    }
    const bool quote = c == '"' || c == '\'';
    if (quote && (expect_value || key_may_start.find(last_significant) != std::string_view::npos)) {
      if (starts("\"\"\"") || starts("\'\'\'")) {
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
      } else {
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
      }
      if (expect_value) after_value();
      else last_significant = '"';
      continue;
    }
    if (expect_value && c == '[') {
      open_values.push_back('[');
      advance();
      continue;  // an array's first token is a value
    }
    if (expect_value && c == '{') {
      open_values.push_back('{');
      expect_value = false;
      last_significant = '{';
      advance();
      continue;  // an inline table starts with a key
    }
    if (expect_value && c != ']' && c != ',') {
      // A bare value (number, boolean, date): toml++ looks ahead over it up
      // to a value terminator, testing each character for whitespace on the
      // way, so quotes, braces and `=` inside it are no shelter.
      while (i < text.size()) {
        const unsigned char b = static_cast<unsigned char>(text[i]);
        if (b >= 0x80u) return non_ascii_here();
        if (b == ' ' || b == '\t' || b == '\r' || b == '\n' || b == ',' || b == ']' || b == '}' || b == '#') break;
        advance();
      }
      after_value();
      continue;
    }
    if ((c == ']' || c == '}') && !open_values.empty() && open_values.back() == (c == ']' ? '[' : '{')) {
      open_values.pop_back();
      after_value();
      advance();
      continue;
    }
    if (c == ',' && !open_values.empty()) {
      expect_value = open_values.back() == '[';
      last_significant = ',';
      advance();
      continue;
    }
    if (c == '=') expect_value = true;
    last_significant = static_cast<char>(c);
    advance();
  }
  return std::nullopt;
}

}  // namespace gfem
