#pragma once
// Frames to an MP4 with ffmpeg, when ffmpeg is on the PATH (it is not a
// dependency of gfem: without it the frames stay as they are).
#include <filesystem>
#include <string>

namespace gfem {

// Encodes DIR/frame_%05d.png into `movie` (H.264, yuv420p, `fps` frames per
// second). Returns an empty string on success, else what went wrong (ffmpeg
// missing, or its exit status), for a warning.
std::string make_movie(const std::filesystem::path& frames_dir, const std::filesystem::path& movie, int fps);

}  // namespace gfem
