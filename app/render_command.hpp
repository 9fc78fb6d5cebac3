#pragma once
// `gfem render OUTDIR`: redraws a run's frames from its VTK files
// (particles.pvd, and walls.pvd when there are walls), with another camera
// or colouring, without running the simulation again.
#include <optional>
#include <string>
#include <vector>

#include "scenarios/output_settings.hpp"

namespace gfem {

struct RenderOptions {
  std::string run_dir;
  std::string frames_dir;  // default: RUN_DIR/redrawn
  int width = 1920, height = 1080;
  std::string colour_by = "speed";     // speed, layer, uniform
  std::string wall_colour_by = "plain";  // plain, von_mises
  double wall_opacity = 0.3;
  std::vector<double> camera_direction;  // 3 numbers, or empty: the default
  std::vector<double> camera_up;         // 3 numbers, or empty: +z
  double zoom = 1.0;
  double speed_max = 0.0;  // m/s, top of the speed scale; 0: the largest speed in the series
  bool movie = false;
  int movie_fps = 25;
};

// Below this an up vector no longer fixes the camera's roll (as [output]'s camera_up).
inline constexpr double kMinCameraUpDegrees = 1.0;
// A zoom beyond these puts the camera inside the scene or so far that it
// draws nothing but background.
inline constexpr double kMinZoom = 1e-3, kMaxZoom = 1e3;

// What is wrong with the options, or empty: a camera direction or up that
// is zero or not finite, an up along the direction, a zoom out of range.
std::string render_option_problem(const RenderOptions& options);

// Returns the exit code: 0, 2 for bad options or a folder without VTK
// files, 1 when some frames could not be drawn (each damaged file is named;
// the others are drawn). Prints what it wrote.
int render_run(const RenderOptions& options);

}  // namespace gfem
