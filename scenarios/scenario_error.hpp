#pragma once
// Bad input: an error that names the file, line and column
// (docs/architecture.md rule 8).
#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace gfem {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0: unknown
  int column = 0;  // 1-based; 0: unknown
};

// "file:line:col: <kind>: message", as compilers print it.
inline std::string located_message(const SourceLocation& w, const char* kind, const std::string& m) {
  if (w.line <= 0) return fmt::format("{}: {}: {}", w.file, kind, m);
  if (w.column <= 0) return fmt::format("{}:{}: {}: {}", w.file, w.line, kind, m);
  return fmt::format("{}:{}:{}: {}: {}", w.file, w.line, w.column, kind, m);
}

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(SourceLocation where, const std::string& message)
      : std::runtime_error(located_message(where, "error", message)), where_(std::move(where)), message_(message) {}
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace gfem
