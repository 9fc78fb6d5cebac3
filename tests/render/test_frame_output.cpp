// Frames and VTK files of a real run (`gfem run` with an [output] table),
// and `gfem render` redrawing them: the schedule is kept, the files read
// back, and drawing changes nothing in the physics.
#include <catch2/catch.hpp>

#include <regex>

#include "../support/program.hpp"
#include "render/pvd_collection.hpp"
#include "render/vtk_files.hpp"

using namespace gfem_test;
namespace fs = std::filesystem;

namespace {

// 27 grains falling onto a pinned plate of 4 x 4 shells: 1000 steps of 2e-5 s.
std::string grains_on_plate(const std::string& output_table) {
  return R"([run]
dt = 2e-5
end_time = 0.02
gravity = [0.0, 0.0, -9.81]

[[material]]
name = "grain"
young = 1e8
poisson = 0.3
density = 2500.0

[[material]]
name = "steel"
young = 2.1e11
poisson = 0.3
density = 7.86e5  # a hundred times steel, as the hopper's: stable at this dt

[[interaction]]
materials = ["grain", "grain"]
normal = "hertz"
restitution = 0.6
friction = 0.4

[[interaction]]
materials = ["grain", "steel"]
normal = "hertz"
restitution = 0.6
friction = 0.4

[[sphere_block]]
material = "grain"
radius = 0.005
lattice = "cubic"
min = [0.0, 0.0, 0.002]
max = [0.031, 0.031, 0.033]
gap = 1e-4
velocity = [0.0, 0.0, -1.0]

[[shell_mesh]]
name = "plate"
shape = "plate"
material = "steel"
thickness = 0.002
element_size = 0.0175
corner = [-0.02, -0.02, 0.0]
edge_a = [0.07, 0.0, 0.0]
edge_b = [0.0, 0.07, 0.0]

[[shell_mesh.support]]
node_set = "boundary"
fix = "pinned"
)" + output_table;
}

const std::string kOutput = R"(
[output]
frame_times = [0.0, 0.01, 0.02]
frame_size = [320, 240]
vtk_every = 0.005
vtk_contacts = true
)";

std::string state_hash_of(const std::string& out) {
  std::smatch m;
  REQUIRE(std::regex_search(out, m, std::regex("state_hash=([0-9a-f]{16})")));
  return m[1];
}

// The files of `dir` with this extension, but for the run plot series.png.
std::vector<fs::path> files_in(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == extension && e.path().filename().string() != "series.png")
      files.push_back(e.path().filename());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("a run draws a frame at each scheduled time and writes VTK files at each frame and period", "[render]") {
  TempDir dir("frames_schedule");
  write_file(dir / "plate.toml", grains_on_plate(kOutput));
  const Result r = gfem_test::gfem(dir, "run plate.toml --out out --threads 2");
  INFO(r.err);
  REQUIRE(r.status == 0);

  // Frames at 0, 0.01 s and the end (drawn at the last step, 999).
  const std::vector<fs::path> frames = files_in(dir / "out" / "frames", ".png");
  const std::vector<fs::path> expected_frames{"frame_00000.png", "frame_00001.png", "frame_00002.png"};
  CHECK(frames == expected_frames);
  for (const auto& f : frames) CHECK(png_size(dir / "out" / "frames" / f) == std::pair<int, int>(320, 240));

  // VTK at every 250 steps and at the frames: steps 0, 250, 500, 750, 999.
  const std::vector<gfem::render::PvdEntry> series = gfem::render::read_pvd(dir / "out" / "particles.pvd");
  const std::vector<std::uint64_t> steps{0, 250, 500, 750, 999};
  REQUIRE(series.size() == steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    CAPTURE(k);
    CHECK(series[k].time_s == static_cast<double>(steps[k]) * 2e-5);
    const gfem::render::ParticleFrame p = gfem::render::read_particles_file(series[k].file);
    CHECK(p.size() == 27);
  }
  CHECK(gfem::render::read_pvd(dir / "out" / "walls.pvd").size() == steps.size());
  CHECK(gfem::render::read_pvd(dir / "out" / "contacts.pvd").size() == steps.size());
  CHECK(png_size(dir / "out" / "series.png") == std::pair<int, int>(1600, 1200));
  CHECK(files_in(dir / "out" / "vtk", ".tmp").empty());
  CHECK(files_in(dir / "out" / "frames", ".tmp").empty());
}

TEST_CASE("drawing frames and writing VTK files leaves the state hash unchanged", "[render][determinism]") {
  TempDir dir("frames_hash");
  write_file(dir / "with.toml", grains_on_plate(kOutput));
  write_file(dir / "without.toml", grains_on_plate(""));
  const Result with = gfem_test::gfem(dir, "run with.toml --out with --threads 2");
  const Result without = gfem_test::gfem(dir, "run without.toml --out without --threads 2");
  INFO(with.err << without.err);
  REQUIRE(with.status == 0);
  REQUIRE(without.status == 0);
  CHECK(state_hash_of(with.out) == state_hash_of(without.out));
  CHECK(!fs::exists(dir / "without" / "frames"));
}

TEST_CASE("gfem render redraws every saved instant with another colouring", "[render]") {
  TempDir dir("frames_redraw");
  write_file(dir / "plate.toml", grains_on_plate(kOutput));
  REQUIRE(gfem_test::gfem(dir, "run plate.toml --out out --threads 1").status == 0);
  const Result r = gfem_test::gfem(dir, "render out --colour-by layer --wall-colour-by von_mises --width 200 --height 100");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::vector<fs::path> frames = files_in(dir / "out" / "redrawn", ".png");
  CHECK(frames.size() == 5);  // one per VTK instant
  for (const auto& f : frames) CHECK(png_size(dir / "out" / "redrawn" / f) == std::pair<int, int>(200, 100));
  CHECK(fs::exists(dir / "out" / "redrawn" / "series.png"));
}

TEST_CASE("gfem render on a folder without VTK files says what is missing", "[render]") {
  TempDir dir("frames_missing");
  fs::create_directories(dir / "empty");
  const Result r = gfem_test::gfem(dir, "render empty");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains("particles.pvd"));
}

TEST_CASE("a run resumed from a checkpoint continues its frames and VTK series", "[render][checkpoint]") {
  TempDir dir("frames_restart");
  write_file(dir / "plate.toml", grains_on_plate(kOutput));
  REQUIRE(gfem_test::gfem(dir, "run plate.toml --out out --until 0.01 --checkpoint-every 0.01").status == 0);
  const Result resumed = gfem_test::gfem(dir, "run plate.toml --out out --restart out/checkpoint.gfem");
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  const std::vector<fs::path> expected_frames{"frame_00000.png", "frame_00001.png", "frame_00002.png"};
  CHECK(files_in(dir / "out" / "frames", ".png") == expected_frames);
  // The series holds the first run's instants, then the resumed run's, in time order, to the end.
  const auto series = gfem::render::read_pvd(dir / "out" / "particles.pvd");
  REQUIRE(series.size() >= 5);
  for (std::size_t k = 1; k < series.size(); ++k) CHECK(series[k].time_s > series[k - 1].time_s);
  CHECK(series.front().time_s == 0.0);
  CHECK(series.back().time_s == 999 * 2e-5);
  for (const auto& e : series) CHECK(fs::exists(e.file));
}

TEST_CASE("a movie is encoded from the frames when ffmpeg is on the PATH, and warns when it is not", "[render]") {
  TempDir dir("frames_movie");
  write_file(dir / "plate.toml", grains_on_plate(kOutput));
  const Result r = gfem_test::gfem(dir, "run plate.toml --out out --movie");
  INFO(r.err);
  REQUIRE(r.status == 0);  // a movie is an extra: the run itself succeeded either way
  const bool have_ffmpeg = std::system("command -v ffmpeg > /dev/null 2>&1") == 0;
  CAPTURE(have_ffmpeg);
  if (have_ffmpeg) {
    const std::string mp4 = read_file(dir / "out" / "movie.mp4");
    REQUIRE(mp4.size() > 12);
    CHECK(mp4.substr(4, 4) == "ftyp");  // an ISO media file
  } else {
    CHECK(!fs::exists(dir / "out" / "movie.mp4"));
    CHECK_THAT(r.err, Catch::Matchers::Contains("ffmpeg is not on the PATH"));
  }
}
