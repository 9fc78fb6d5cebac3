#include "app/render_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "app/movie.hpp"
#ifdef GFEM_WITH_RENDER
#include "render/frame_renderer.hpp"
#include "render/output_pipeline.hpp"
#include "render/pvd_collection.hpp"
#include "render/series_plot.hpp"
#include "render/vtk_files.hpp"
#endif

namespace gfem {

#ifdef GFEM_WITH_RENDER

int render_run(const RenderOptions& o) {
  namespace fs = std::filesystem;
  const fs::path run_dir(o.run_dir);
  const fs::path particles_pvd = run_dir / "particles.pvd";
  if (!fs::exists(particles_pvd)) {
    fmt::print(stderr, "gfem render: error: {} does not exist (the run wrote no VTK files: set [output] vtk_every "
                       "or frame times)\n", particles_pvd.string());
    return 2;
  }
  const std::vector<render::PvdEntry> particles = render::read_pvd(particles_pvd);
  std::vector<render::PvdEntry> walls;
  if (fs::exists(run_dir / "walls.pvd")) walls = render::read_pvd(run_dir / "walls.pvd");
  if (particles.empty()) {
    fmt::print(stderr, "gfem render: error: {} lists no files\n", particles_pvd.string());
    return 2;
  }
  auto instant = [&](std::size_t k) {
    render::FrameData frame;
    frame.time = particles[k].time_s;
    frame.particles = render::read_particles_file(particles[k].file);
    // The walls of the same instant: same time in walls.pvd.
    const auto w = std::find_if(walls.begin(), walls.end(),
                                [&](const render::PvdEntry& e) { return e.time_s == particles[k].time_s; });
    if (w != walls.end()) frame.walls = render::read_walls_file(w->file);
    return frame;
  };

  render::FrameStyle style;
  style.width = o.width;
  style.height = o.height;
  style.particle_colour = o.colour_by == "layer"     ? ParticleColouring::layer
                          : o.colour_by == "uniform" ? ParticleColouring::uniform
                                                     : ParticleColouring::speed;
  style.wall_colour = o.wall_colour_by == "von_mises" ? WallColouring::von_mises : WallColouring::plain;
  style.wall_opacity = o.wall_opacity;
  const render::FrameData first = instant(0);
  for (const std::uint32_t l : first.particles.initial_layer) style.layer_count = std::max(style.layer_count, l + 1);
  style.speed_range = o.speed_max;
  if (style.speed_range <= 0.0) {  // one scale for the whole series: its largest speed
    for (std::size_t k = 0; k < particles.size(); ++k)
      for (const auto& v : render::read_particles_file(particles[k].file).velocity)
        style.speed_range = std::max(style.speed_range, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    if (style.speed_range <= 0.0) style.speed_range = 1.0;
  }
  CameraSettings camera;
  if (o.camera_direction.size() == 3) camera.direction = {o.camera_direction[0], o.camera_direction[1], o.camera_direction[2]};
  if (o.camera_up.size() == 3) camera.up = std::array<double, 3>{o.camera_up[0], o.camera_up[1], o.camera_up[2]};
  camera.zoom = o.zoom;
  const auto [lo, hi] = render::scene_bounds(first);
  const render::ExplicitCamera fitted =
      render::fit_camera(camera, {0.0, 0.0, 1.0}, lo, hi, static_cast<double>(o.width) / o.height);

  const fs::path out = o.frames_dir.empty() ? run_dir / "redrawn" : fs::path(o.frames_dir);
  fs::create_directories(out);
  render::FrameRenderer renderer(style, fitted);
  std::vector<double> seconds;  // to draw and write each frame, reading the files not included
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const render::FrameData frame = k == 0 ? first : instant(k);
    const auto start = std::chrono::steady_clock::now();
    renderer.draw_png(frame, render::frame_file(out, k));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::vector<double> sorted = seconds;
  std::sort(sorted.begin(), sorted.end());
  fmt::print("redrew {} frames into {}: {}x{} pixels, median {:.3f} s per frame (first {:.3f} s)\n", particles.size(),
             out.string(), o.width, o.height, sorted[sorted.size() / 2], seconds.front());
  if (fs::exists(run_dir / "series.csv")) {
    render::plot_series(run_dir / "series.csv", out / "series.png");
    fmt::print("plot: {}\n", (out / "series.png").string());
  }
  if (o.movie) {
    const std::string problem = make_movie(out, out / "movie.mp4", o.movie_fps);
    if (problem.empty()) fmt::print("movie: {}\n", (out / "movie.mp4").string());
    else fmt::print(stderr, "gfem render: warning: {}\n", problem);
  }
  return 0;
}

#else

int render_run(const RenderOptions&) {
  fmt::print(stderr, "gfem render: error: this gfem was built without rendering (-DGFEM_RENDER=OFF)\n");
  return 2;
}

#endif

}  // namespace gfem
