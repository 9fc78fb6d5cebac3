// `gfem render` and frames under bad options and damaged files (issue 17):
// camera options that would draw empty frames are refused, a damaged
// instant costs its own frame only, and the memory a frame takes is in the
// run's estimate.
#include <catch2/catch.hpp>

#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "../support/program.hpp"
#include "../support/scenarios.hpp"
#include "scenarios/scenario.hpp"
#include "../support/paths.hpp"

using namespace gfem_test;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// Two ore spheres falling; VTK files at t = 0, 1e-4, 2e-4 s, and `output`.
std::string falling_spheres(const std::string& output) {
  return R"([run]
dt = 1e-6
end_time = 2e-4
gravity = [0.0, 0.0, -9.81]
)" + gfem::test::kOreAndSteelToml + R"(
[[sphere]]
material = "ore"
radius = 0.01
position = [0.0, 0.0, 0.1]

[[sphere]]
material = "ore"
radius = 0.01
position = [0.05, 0.0, 0.1]
velocity = [0.0, 0.0, -1.0]

[output]
)" + output;
}

const std::string kVtkOnly = "vtk_every = 1e-4\n";

}  // namespace

TEST_CASE("gfem render refuses a camera that would draw empty frames, with exit 2 naming the option",
          "[reliability][render][cli]") {
  TempDir dir("reliability_render_camera");
  write_file(dir / "fall.toml", falling_spheres(kVtkOnly));
  REQUIRE(gfem_test::gfem(dir, "run fall.toml --out out").status == 0);
  REQUIRE(fs::exists(dir / "out" / "particles.pvd"));
  struct Case {
    std::string options, named;
  };
  const Case c = GENERATE(values<Case>({
      {"--camera-direction 0 0 0", "--camera-direction"},
      {"--camera-direction 0 0 1e-320 --camera-up 1 0 0", "--camera-direction"},  // its length squared underflows
      {"--camera-direction 1e200 0 0", "--camera-direction"},                    // its length squared overflows
      {"--camera-direction 1 0 0 --camera-up 2 0 0", "--camera-up"},
      {"--camera-direction 1 0 0 --camera-up -1 1e-9 0", "--camera-up"},
      {"--camera-up 0 0 0", "--camera-up"},
      {"--zoom 1e300", "--zoom"},
      {"--zoom 1e-9", "--zoom"},
  }));
  CAPTURE(c.options);
  const Result r = gfem_test::gfem(dir, "render out --width 64 --height 48 " + c.options);
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains(c.named));
  CHECK_FALSE(fs::exists(dir / "out" / "redrawn"));
}

TEST_CASE("gfem render draws every readable instant, names each damaged file, and exits 1",
          "[reliability][render]") {
  TempDir dir("reliability_render_damaged");
  write_file(dir / "fall.toml", falling_spheres(kVtkOnly));
  REQUIRE(gfem_test::gfem(dir, "run fall.toml --out out").status == 0);
  const fs::path damaged = dir / "out" / "vtk" / "particles_00001.vtp";
  REQUIRE(fs::exists(damaged));
  const std::string whole = read_file(damaged);
  const std::string how = GENERATE("truncated", "emptied");
  CAPTURE(how);
  write_file(damaged, how == "truncated" ? whole.substr(0, whole.size() / 2) : "");
  const Result r = gfem_test::gfem(dir, "render out --width 64 --height 48");
  INFO(r.err);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Contains("particles_00001.vtp"));
  CHECK(fs::exists(dir / "out" / "redrawn" / "frame_00000.png"));
  CHECK_FALSE(fs::exists(dir / "out" / "redrawn" / "frame_00001.png"));
  CHECK(fs::exists(dir / "out" / "redrawn" / "frame_00002.png"));
}

TEST_CASE("the memory estimate of a run with large frames is within a factor 2 of its peak", "[reliability][render][memory]") {
  TempDir dir("reliability_frame_memory");
  const int side = GENERATE(1024, 2048);
  CAPTURE(side);
  const std::string toml = falling_spheres(fmt::format("frame_times = [0.0]\nframe_size = [{}, {}]\n", side, side));
  write_file(dir / "frame.toml", toml);
  const double estimate = static_cast<double>(gfem::estimated_memory_bytes(gfem::parse_scenario(toml, "frame.toml")));
  const std::string command = fmt::format("cd {} && exec {} run frame.toml --out out > stdout.txt 2> stderr.txt",
                                          quoted(dir.path()), quoted(gfem_test::gfem_executable()));
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int raw = 0;
  struct rusage usage {};  // this child's, as getrusage(RUSAGE_CHILDREN) reports it
  REQUIRE(::wait4(child, &raw, 0, &usage) == child);
  INFO(read_file(dir / "stderr.txt"));
  REQUIRE(WIFEXITED(raw));
  REQUIRE(WEXITSTATUS(raw) == 0);
  const double peak = static_cast<double>(usage.ru_maxrss) * 1024.0;
  CAPTURE(estimate / 1048576.0, peak / 1048576.0);
  CHECK(estimate >= 0.5 * peak);
  CHECK(estimate <= 2.0 * peak);
}
