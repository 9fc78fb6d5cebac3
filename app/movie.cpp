#include "app/movie.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

namespace gfem {

namespace {

std::filesystem::path find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

// For /bin/sh: single quotes, with any single quote closed and escaped.
std::string shell_quoted(const std::string& text) {
  std::string q = "'";
  for (const char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string make_movie(const std::filesystem::path& frames_dir, const std::filesystem::path& movie, int fps) {
  const std::filesystem::path ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) return "ffmpeg is not on the PATH; no movie made (the frames are in " + frames_dir.string() + ")";
  // Even sizes, which yuv420p needs; -y replaces an older movie.
  const std::string command = fmt::format(
      "{} -hide_banner -loglevel error -y -framerate {} -i {} -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 "
      "-pix_fmt yuv420p {}",
      shell_quoted(ffmpeg.string()), fps, shell_quoted((frames_dir / "frame_%05d.png").string()),
      shell_quoted(movie.string()));
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return fmt::format("ffmpeg failed (status {}) making {}", status == -1 ? -1 : WEXITSTATUS(status), movie.string());
  return {};
}

}  // namespace gfem
