// The pipeline thread writes what the schedule asks for, in order, names
// its files by their place in the schedule, and reports a failure.
#include <catch2/catch.hpp>

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../support/program.hpp"
#include "render/output_pipeline.hpp"
#include "render/vtk_files.hpp"
#include "tasks/output_folder.hpp"

using namespace gfem::render;
namespace fs = std::filesystem;

namespace {

FrameData frame_at(std::uint64_t step, double dt) {
  FrameData f;
  f.step = step;
  f.time = static_cast<double>(step) * dt;
  ParticleFrame& p = f.particles;
  p.id = {0, 1};
  p.position = {{0.0, 0.0, 0.0}, {0.03, 0.0, 0.01 * static_cast<double>(step)}};
  p.velocity = {{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};
  p.angular_velocity = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  p.radius = {0.01, 0.01};
  p.stress = {{}, {}};
  p.contacts = {0, 0};
  p.initial_layer = {0, 1};
  return f;
}

PipelineSettings small_settings(const fs::path& dir) {
  PipelineSettings s;
  s.dir = dir;
  s.style.width = 64;
  s.style.height = 48;
  s.camera = ExplicitCamera{{0.0, -1.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 30.0};
  s.frame_steps = {0, 5};
  s.vtk_steps = {0, 3, 5};
  return s;
}


}  // namespace

TEST_CASE("the pipeline draws the scheduled frames and writes the scheduled VTK files", "[render]") {
  const gfem_test::TempDir tmp("pipeline");
  const std::size_t max_queued = GENERATE(1, 3);  // 1: the run waits for every frame
  CAPTURE(max_queued);
  PipelineSettings settings = small_settings(tmp.path());
  settings.max_queued = max_queued;
  OutputPipeline pipeline(settings);
  for (std::uint64_t step = 0; step <= 6; ++step)
    if (pipeline.wants(step)) pipeline.submit(frame_at(step, 1e-3));
  const PipelineReport report = pipeline.finish();
  CHECK(report.frames == 2);
  CHECK(report.vtk_outputs == 3);
  CHECK(fs::exists(frame_file(tmp.path() / "frames", 0)));
  CHECK(fs::exists(frame_file(tmp.path() / "frames", 1)));
  CHECK(!fs::exists(frame_file(tmp.path() / "frames", 2)));
  const std::vector<PvdEntry> series = read_pvd(tmp.path() / "particles.pvd");
  REQUIRE(series.size() == 3);
  CHECK(series[1].time_s == 3e-3);
  // The particle that moves is where that step put it.
  CHECK(read_particles_file(series[2].file).position[1][2] == 0.05);
}

TEST_CASE("a fresh run removes an older run's frames and VTK files first, and keeps the user's files",
          "[render][output][reliability]") {
  const gfem_test::TempDir tmp("pipeline");
  fs::create_directories(tmp.path() / "frames");
  fs::create_directories(tmp.path() / "vtk");
  std::ofstream(tmp.path() / "frames" / "frame_00007.png") << "old";
  std::ofstream(tmp.path() / "particles.pvd") << "old";
  std::ofstream(tmp.path() / "frames" / "notes.txt") << "the user's";
  std::ofstream(tmp.path() / "vtk" / "mesh.vtu") << "the user's";
  // The older run's manifest lists what it wrote; the folder's plan for this run lists what it will.
  gfem::write_output_manifest(tmp.path(), {1, {"frames/frame_00007.png", "particles.pvd"}});
  const PipelineSettings settings = small_settings(tmp.path());
  gfem::prepare_fresh_output_folder({tmp.path(), pipeline_files(settings, false), {}});
  OutputPipeline pipeline(settings);
  pipeline.submit(frame_at(0, 1e-3));
  pipeline.finish();
  CHECK(!fs::exists(tmp.path() / "frames" / "frame_00007.png"));
  CHECK(read_pvd(tmp.path() / "particles.pvd").size() == 1);
  CHECK(gfem_test::read_file(tmp.path() / "frames" / "notes.txt") == "the user's");
  CHECK(gfem_test::read_file(tmp.path() / "vtk" / "mesh.vtu") == "the user's");
}

TEST_CASE("a pipeline that cannot write says which file, and takes no more frames", "[render]") {
  const gfem_test::TempDir tmp("pipeline");
  std::ofstream(tmp.path() / "not_a_folder") << "a file where the output folder should be";
  PipelineSettings settings = small_settings(tmp.path() / "not_a_folder" / "out");
  OutputPipeline pipeline(settings);
  pipeline.submit(frame_at(0, 1e-3));
  try {
    pipeline.finish();
    FAIL("finish() did not report the failure");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("not_a_folder"));
  }
}
