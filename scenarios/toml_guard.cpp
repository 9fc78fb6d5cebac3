#include "scenarios/toml_guard.hpp"

namespace gfem {

std::optional<SourceLocation> stray_non_ascii(std::string_view text, const std::string& file) {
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
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80u) return SourceLocation{file, line, column + 1};
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') advance();
    } else if (starts("\"\"\"") || starts("'''")) {
      const std::string_view close = text.substr(i, 3);
      const bool escapes = close[0] == '"';
      for (int k = 0; k < 3; ++k) advance();
      while (i < text.size() && !starts(close)) {
        if (escapes && text[i] == '\\' && i + 1 < text.size()) advance();
        advance();
      }
      for (int k = 0; k < 3 && i < text.size(); ++k) advance();
    } else if (c == '"' || c == '\'') {
      const char close = static_cast<char>(c);
      advance();
      while (i < text.size() && text[i] != close && text[i] != '\n') {
        if (close == '"' && text[i] == '\\' && i + 1 < text.size()) advance();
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
