#pragma once
// For end-to-end tests: the real `gfem` program run on files in a temporary
// folder, its exit status, what it prints and the files it writes.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "paths.hpp"

namespace gfem_test {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary one, removed at the end.
class TempDir {
 public:
  explicit TempDir(const std::string& test_name)
      : path_(fs::temp_directory_path() / fmt::format("gfem_test_{}_{}", test_name, ::getpid())) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  REQUIRE(out);
  out << text;
}

inline std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::vector<double> fields_of(const std::string& csv_row) {
  std::vector<double> out;
  std::istringstream in(csv_row);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
  return out;
}

// For the shell; the temporary paths hold no quote.
inline std::string quoted(const fs::path& p) {
  std::string q(1, '\'');
  q += p.string();
  q += '\'';
  return q;
}

// Width and height from a PNG's IHDR chunk.
inline std::pair<int, int> png_size(const fs::path& file) {
  const std::string bytes = read_file(file);
  REQUIRE(bytes.size() > 24);
  REQUIRE(bytes.substr(1, 3) == "PNG");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  return {be32(16), be32(20)};
}

struct Result {
  int status = -1;  // exit status
  std::string out, err;
};

// Runs `gfem <arguments>` in `dir`, capturing stdout and stderr.
inline Result gfem(const TempDir& dir, const std::string& arguments) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = fmt::format("cd {} && {} {} > {} 2> {}", quoted(dir.path()), quoted(gfem_test::gfem_executable()),
                                          arguments, quoted(out), quoted(err));
  INFO("command: " << command);
  const int raw = std::system(command.c_str());
  REQUIRE(raw != -1);
  REQUIRE(WIFEXITED(raw));
  Result r;
  r.status = WEXITSTATUS(raw);
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace gfem_test
