#pragma once
// Reading a scenario file's text: only a regular file (after following
// links), and only up to a size no scenario comes near, so that a device
// (/dev/zero, /dev/urandom), a FIFO or a folder named by mistake is refused
// at once instead of being read until memory runs out.
#include <cstddef>
#include <filesystem>
#include <string>

namespace gfem {

// A scenario is a few kilobytes of TOML; the largest in the repository is
// under 10 kB. 64 MiB leaves room for generated ones with long arrays.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{64} << 20;

// The whole text of `file`. Throws ScenarioError naming the file when it is
// missing, not a regular file, larger than `max_bytes` or cannot be read.
std::string read_scenario_text(const std::filesystem::path& file, std::size_t max_bytes = kMaxScenarioBytes);

}  // namespace gfem
