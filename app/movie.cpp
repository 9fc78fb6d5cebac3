#include "app/movie.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

#include "tasks/atomic_file.hpp"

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
  // Even sizes, which yuv420p needs. Written as NAME.tmp (-f mp4: the name no
  // longer says the format) and renamed, so that a killed run leaves no half a
  // movie under its name, as for every other file.
  const std::filesystem::path temporary = movie.string() + ".tmp";
  const std::string command = fmt::format(
      "{} -hide_banner -loglevel error -y -framerate {} -i {} -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 "
      "-pix_fmt yuv420p -f mp4 {}",
      shell_quoted(ffmpeg.string()), fps, shell_quoted((frames_dir / "frame_%05d.png").string()),
      shell_quoted(temporary.string()));
  const int status = std::system(command.c_str());
  std::error_code ignored;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(temporary, ignored);
    return fmt::format("ffmpeg failed (status {}) making {}", status == -1 ? -1 : WEXITSTATUS(status), movie.string());
  }
  try {
    publish_file(temporary, movie);
  } catch (const std::exception& e) {
    std::filesystem::remove(temporary, ignored);
    return e.what();
  }
  return {};
}

}  // namespace gfem
