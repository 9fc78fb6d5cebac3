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

// Returns the exit code; prints what it wrote, or an error naming the file.
int render_run(const RenderOptions& options);

}  // namespace gfem
