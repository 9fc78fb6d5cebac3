#include "app/render_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <utility>

#include "app/movie.hpp"
#ifdef GFEM_WITH_RENDER
#include "render/frame_renderer.hpp"
#include "render/output_pipeline.hpp"
#include "render/pvd_collection.hpp"
#include "render/series_plot.hpp"
#include "render/vtk_files.hpp"
#endif

namespace gfem {

namespace {

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// The angle in degrees between the lines of two finite, non-zero vectors.
double degrees_between_lines(const std::vector<double>& a, const std::vector<double>& b) {
  const double scale_a = std::max({std::abs(a[0]), std::abs(a[1]), std::abs(a[2])});
  const double scale_b = std::max({std::abs(b[0]), std::abs(b[1]), std::abs(b[2])});
  double ua[3], ub[3];
  for (int k = 0; k < 3; ++k) {
    ua[k] = a[static_cast<std::size_t>(k)] / scale_a;  // scaled first: no overflow in the products
    ub[k] = b[static_cast<std::size_t>(k)] / scale_b;
  }
  const double cross[3] = {ua[1] * ub[2] - ua[2] * ub[1], ua[2] * ub[0] - ua[0] * ub[2], ua[0] * ub[1] - ua[1] * ub[0]};
  const double dot = ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2];
  return std::atan2(std::hypot(cross[0], cross[1], cross[2]), std::abs(dot)) * 180.0 / 3.141592653589793;
}

std::string vector_problem(const char* option, const std::vector<double>& v) {
  if (v.empty()) return {};
  if (v.size() != 3) return fmt::format("{} takes 3 numbers X Y Z", option);
  if (!all_finite(v)) return fmt::format("{} {} {} {}: expected finite numbers", option, v[0], v[1], v[2]);
  if (v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0) return fmt::format("{} 0 0 0: expected a non-zero vector", option);
  // The camera normalises by the plain length: its square must be a normal double.
  const double squared = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (!(std::isfinite(squared) && squared >= std::numeric_limits<double>::min()))
    return fmt::format("{} {} {} {}: too {} to give a direction; scale it towards length 1", option, v[0], v[1], v[2],
                       std::isfinite(squared) ? "short" : "long");
  return {};
}

}  // namespace

std::string render_option_problem(const RenderOptions& o) {
  for (const auto& [option, v] : {std::pair{"--camera-direction", &o.camera_direction}, std::pair{"--camera-up", &o.camera_up}})
    if (std::string problem = vector_problem(option, *v); !problem.empty()) return problem;
  const CameraSettings defaults;  // one object: begin() and end() of the same array
  const std::vector<double> direction =
      o.camera_direction.empty() ? std::vector<double>(defaults.direction.begin(), defaults.direction.end())
                                 : o.camera_direction;
  if (!o.camera_up.empty() && degrees_between_lines(o.camera_up, direction) < kMinCameraUpDegrees)
    return fmt::format("--camera-up {} {} {} lies along the camera direction {} {} {}; it must be at least {} degree "
                       "off it to fix which way is up",
                       o.camera_up[0], o.camera_up[1], o.camera_up[2], direction[0], direction[1], direction[2],
                       kMinCameraUpDegrees);
  if (!(o.zoom >= kMinZoom && o.zoom <= kMaxZoom))
    return fmt::format("--zoom {}: expected {} to {} (1 fits the whole scene)", o.zoom, kMinZoom, kMaxZoom);
  return {};
}

#ifdef GFEM_WITH_RENDER

int render_run(const RenderOptions& o) {
  namespace fs = std::filesystem;
  if (const std::string problem = render_option_problem(o); !problem.empty()) {
    fmt::print(stderr, "gfem render: error: {}\n", problem);
    return 2;
  }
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
  std::vector<render::PvdEntry> solids;
  if (fs::exists(run_dir / "solids.pvd")) solids = render::read_pvd(run_dir / "solids.pvd");
  if (particles.empty()) {
    fmt::print(stderr, "gfem render: error: {} lists no files\n", particles_pvd.string());
    return 2;
  }
  std::vector<std::string> bad_files;  // one message per instant that could not be read
  auto instant = [&](std::size_t k) {
    render::FrameData frame;
    frame.time = particles[k].time_s;
    frame.particles = render::read_particles_file(particles[k].file, &frame.planes);
    // The walls and solids of the same instant: same time in walls.pvd and solids.pvd.
    auto same_time = [&](const render::PvdEntry& e) { return e.time_s == particles[k].time_s; };
    const auto w = std::find_if(walls.begin(), walls.end(), same_time);
    if (w != walls.end()) frame.walls = render::read_walls_file(w->file);
    const auto solid = std::find_if(solids.begin(), solids.end(), same_time);
    if (solid != solids.end()) frame.solids = render::read_solids_file(solid->file);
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
  // Every instant is read once up front, to find the damaged ones (each
  // costs its own frame only and is named at the end) and the speed scale,
  // and again when it is drawn, so that one frame at a time is in memory.
  std::vector<bool> readable(particles.size(), false);
  std::optional<render::FrameData> first;
  double fastest = 0.0;  // m/s, over the series
  for (std::size_t k = 0; k < particles.size(); ++k) {
    try {
      render::FrameData frame = instant(k);
      readable[k] = true;
      for (const auto& v : frame.particles.velocity) fastest = std::max(fastest, std::hypot(v[0], v[1], v[2]));
      if (!first) first = std::move(frame);
    } catch (const std::runtime_error& e) {
      bad_files.push_back(e.what());
      fmt::print(stderr, "gfem render: error: frame {} (t = {} s) is not drawn: {}\n", k, particles[k].time_s, e.what());
    }
  }
  if (!first) {
    fmt::print(stderr, "gfem render: error: none of the {} instants of {} could be read\n", particles.size(),
               particles_pvd.string());
    return 1;
  }
  for (const std::uint32_t l : first->particles.initial_layer) style.layer_count = std::max(style.layer_count, l + 1);
  style.speed_range = o.speed_max > 0.0 ? o.speed_max : fastest > 0.0 ? fastest : 1.0;
  CameraSettings camera;
  if (o.camera_direction.size() == 3) camera.direction = {o.camera_direction[0], o.camera_direction[1], o.camera_direction[2]};
  if (o.camera_up.size() == 3) camera.up = std::array<double, 3>{o.camera_up[0], o.camera_up[1], o.camera_up[2]};
  camera.zoom = o.zoom;
  const auto [lo, hi] = render::scene_bounds(*first);
  const render::ExplicitCamera fitted =
      render::fit_camera(camera, {0.0, 0.0, 1.0}, lo, hi, static_cast<double>(o.width) / o.height);

  const fs::path out = o.frames_dir.empty() ? run_dir / "redrawn" : fs::path(o.frames_dir);
  fs::create_directories(out);
  render::FrameRenderer renderer(style, fitted);
  std::vector<double> seconds;  // to draw and write each frame, reading the files not included
  for (std::size_t k = 0; k < particles.size(); ++k) {
    if (!readable[k]) continue;
    const render::FrameData frame = seconds.empty() ? std::move(*first) : instant(k);
    const auto start = std::chrono::steady_clock::now();
    renderer.draw_png(frame, render::frame_file(out, k));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::vector<double> sorted = seconds;
  std::sort(sorted.begin(), sorted.end());
  fmt::print("redrew {} frames into {}: {}x{} pixels, median {:.3f} s per frame (first {:.3f} s)\n", seconds.size(),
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
  if (!bad_files.empty()) {
    fmt::print(stderr, "gfem render: error: {} of {} frames were not drawn, their files being damaged:\n",
               bad_files.size(), particles.size());
    for (const std::string& b : bad_files) fmt::print(stderr, "  {}\n", b);
    return 1;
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
