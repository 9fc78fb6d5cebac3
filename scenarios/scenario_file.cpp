#include "scenarios/scenario_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "scenarios/scenario_error.hpp"

namespace gfem {

namespace {

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& message) {
  throw ScenarioError({file.string(), 0, 0}, message);
}

const char* kind_of(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory: return "a folder";
    case std::filesystem::file_type::character: return "a character device";
    case std::filesystem::file_type::block: return "a block device";
    case std::filesystem::file_type::fifo: return "a named pipe";
    case std::filesystem::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

}  // namespace

std::string read_scenario_text(const std::filesystem::path& file, std::size_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);  // follows symbolic links
  if (status.type() == std::filesystem::file_type::not_found) refuse(file, "no such scenario file");
  if (ec) refuse(file, fmt::format("cannot open the scenario file: {}", ec.message()));
  if (!std::filesystem::is_regular_file(status))
    refuse(file, fmt::format("is {}, not a scenario file (expected a regular file of TOML text)", kind_of(status.type())));
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (!ec && size > max_bytes)
    refuse(file, fmt::format("the scenario file has {} bytes, more than the {} a scenario may have", size, max_bytes));

  std::ifstream in(file, std::ios::binary);
  if (!in) refuse(file, fmt::format("cannot open the scenario file: {}", std::strerror(errno)));
  // Read at most one byte past the limit: a file that grows while it is read
  // is still refused rather than followed.
  std::string text;
  if (!ec) text.reserve(static_cast<std::size_t>(size));
  char buffer[1 << 16];
  while (in && text.size() <= max_bytes) {
    in.read(buffer, static_cast<std::streamsize>(sizeof buffer));
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) refuse(file, "cannot read the scenario file (an I/O error)");
  if (text.size() > max_bytes)
    refuse(file, fmt::format("the scenario file has more than the {} bytes a scenario may have", max_bytes));
  return text;
}

}  // namespace gfem
