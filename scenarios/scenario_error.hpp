#pragma once
// Bad input: an error that names the file, line and column (DESIGN.md rule 8).
#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace gfem {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0: unknown
  int column = 0;  // 1-based; 0: unknown
};

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(SourceLocation where, const std::string& message)
      : std::runtime_error(format(where, message)), where_(std::move(where)), message_(message) {}
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  static std::string format(const SourceLocation& w, const std::string& m) {
    if (w.line <= 0) return fmt::format("{}: error: {}", w.file, m);
    if (w.column <= 0) return fmt::format("{}:{}: error: {}", w.file, w.line, m);
    return fmt::format("{}:{}:{}: error: {}", w.file, w.line, w.column, m);
  }
  SourceLocation where_;
  std::string message_;
};

}  // namespace gfem
