// Issue 17, data that is lost or mixed: a fresh run removes only gfem's own
// files, one writer per output folder, a restart only into its own run's
// folder and only on unchanged input files, rows that are whole after
// kill -9, a checkpoint on SIGHUP, and checkpoint paths that are files.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "support/program.hpp"
#include "scenarios/scenario.hpp"
#include "tasks/checkpoint.hpp"
#include "tasks/output_lock.hpp"
#include "tasks/output_manifest.hpp"
#include "tasks/row_file.hpp"
#include "tasks/run_driver.hpp"
#include "support/paths.hpp"

using gfem_test::fields_of;
using gfem_test::lines_of;
using gfem_test::quoted;
using gfem_test::read_file;
using gfem_test::Result;
using gfem_test::TempDir;
using gfem_test::write_file;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// Two glass spheres dropped onto a floor, sphere 0 probed, a row every
// step: a small model that writes many rows quickly. `floor` is the wall's TOML.
std::string dropped_pair(const std::string& end_time, const std::string& floor, const std::string& extra = "",
                         bool probe = true) {
  return "[run]\ndt = 1e-5\nend_time = " + end_time + R"(
probe_every = 1e-5
gravity = [0.0, 0.0, -9.81]

[[material]]
name = "glass"
young = 4.8e10
poisson = 0.2
density = 2800.0

[[interaction]]
materials = ["glass", "glass"]
normal = "hertz"
restitution = 0.5
friction = 0.3

[[sphere]]
material = "glass"
radius = 0.01
position = [0.0, 0.0, 0.012]
probe = )" + std::string(probe ? "true" : "false") + R"(

[[sphere]]
material = "glass"
radius = 0.01
position = [0.05, 0.0, 0.03]
)" + floor + extra;
}

const std::string kPlaneFloor = R"(
[[plane]]
material = "glass"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)";

// A rigid floor of two triangles from an ASCII STL file beside the scenario.
const std::string kStlFloor = R"(
[[shell_mesh]]
name = "floor"
shape = "file"
file = "floor.stl"
rigid = true
material = "glass"
thickness = 0.002
)";

std::string floor_stl(const std::string& solid_name) {
  std::string text = "solid " + solid_name + "\n";
  const char* corners[2][3] = {{"-0.2 -0.2 0", "0.2 -0.2 0", "0.2 0.2 0"}, {"-0.2 -0.2 0", "0.2 0.2 0", "-0.2 0.2 0"}};
  for (const auto& triangle : corners) {
    text += "facet normal 0 0 1\nouter loop\n";
    for (const char* corner : triangle) text += fmt::format("vertex {}\n", corner);
    text += "endloop\nendfacet\n";
  }
  return text + "endsolid " + solid_name + "\n";
}

// Whether a CSV file ends with '\n' and every row has the header's column count.
bool whole_rows(const fs::path& file) {
  const std::string text = read_file(file);
  if (text.empty() || text.back() != '\n') return false;
  const std::vector<std::string> lines = lines_of(text);
  const auto columns = std::count(lines.front().begin(), lines.front().end(), ',');
  return std::all_of(lines.begin() + 1, lines.end(),
                     [&](const std::string& row) { return std::count(row.begin(), row.end(), ',') == columns; });
}

Result run_gfem(const TempDir& dir, const std::string& arguments) { return gfem_test::gfem(dir, arguments); }

// Runs `gfem run ...` in the background until its series.csv in `out` holds
// more than `bytes` (so that the run is well under way however slow the
// machine or the build: a sanitizer's is), then `seconds` more, sends
// `signal` and waits; returns the shell's status for it (128 + N when killed
// by N). Gives up waiting after 120 s.
int run_and_signal(const TempDir& dir, const std::string& arguments, const std::string& out, std::uintmax_t bytes,
                   const char* signal, double seconds) {
  const std::string command = fmt::format(
      "cd {} && {{ {} run {} --out {} > part.out 2> part.err & pid=$!; i=0; "
      "while [ \"$(stat -c %s {}/series.csv 2>/dev/null || echo 0)\" -le {} ] && [ $i -lt 6000 ]; do "
      "sleep 0.02; i=$((i+1)); done; sleep {}; kill -{} $pid; wait $pid 2>/dev/null; }}",
      quoted(dir.path()), quoted(gfem_test::gfem_executable()), arguments, out, out, bytes, seconds, signal);
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace

TEST_CASE("gfem's output names are recognised and nothing else is", "[reliability][output]") {
  const auto [name, ours] = GENERATE(table<std::string, bool>({
      {"series.csv", true},          {"probe_12.csv", true},          {"particles.csv", true},
      {"shells.csv", true},          {"particles.pvd", true},         {"frames/frame_00042.png", true},
      {"vtk/walls_00003.vtu", true}, {"vtk/contacts_00003.vtp", true}, {"series.csv.tmp", true},
      {"notes.txt", false},          {"vtk/mesh.vtu", false},         {"frames/frame_7.png", false},
      {"probe_.csv", false},         {"frames", false},               {"sub/series.csv", false},
      {"checkpoint.gfem", false},     {"shellsxcsv", false},  // the element tables' dots are literal
      {"nodes.csv", true},           {"static.png", true},
      {"static_walls.vtu", true},    {"static_solids.vtu", true},     {"probe_set_column_z1.csv", true},
      {"probe_node_column_3.csv", true}, {"probe_set_.csv", false},   {"static_shells.vtu", false},
  }));
  CAPTURE(name);
  CHECK(gfem::is_gfem_output_name(name) == ours);
}

TEST_CASE("a fresh run removes the files an earlier run wrote and keeps the user's files",
          "[reliability][output][cli]") {
  const TempDir dir("fresh_removes_own");
  write_file(dir / "probed.toml", dropped_pair("0.002", kPlaneFloor));
  // The second scenario probes no sphere and writes VTK files.
  write_file(dir / "plain.toml", dropped_pair("0.002", kPlaneFloor, "\n[output]\nvtk_every = 1e-3\n", false));
  REQUIRE(run_gfem(dir, "run probed.toml --out o").status == 0);
  REQUIRE(fs::exists(dir / "o" / "probe_0.csv"));
  fs::create_directories(dir / "o" / "frames");
  fs::create_directories(dir / "o" / "vtk");
  write_file(dir / "o" / "notes.txt", "mine");
  write_file(dir / "o" / "frames" / "notes.txt", "mine");
  write_file(dir / "o" / "vtk" / "mesh.vtu", "mine");

  const Result r = run_gfem(dir, "run plain.toml --out o");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_FALSE(fs::exists(dir / "o" / "probe_0.csv"));  // the earlier run's, and this run writes none
  CHECK_THAT(r.err, Contains("removed") && Contains("probe_0.csv"));
  for (const char* file : {"notes.txt", "frames/notes.txt", "vtk/mesh.vtu"}) {
    CAPTURE(file);
    CHECK(read_file(dir / "o" / file) == "mine");
  }
  CHECK(fs::exists(dir / "o" / "vtk" / "particles_00000.vtp"));
}

TEST_CASE("a fresh run keeps files named like gfem output that no manifest lists, and says so",
          "[reliability][output][cli]") {
  const TempDir dir("fresh_keeps_unlisted");
  write_file(dir / "plain.toml", dropped_pair("0.002", kPlaneFloor, "\n[output]\nvtk_every = 1e-3\n"));
  fs::create_directories(dir / "o" / "vtk");
  fs::create_directories(dir / "o" / "frames");
  // Named as gfem names its output, but gfem did not write them here.
  write_file(dir / "o" / "vtk" / "particles_00099.vtp", "mine");
  write_file(dir / "o" / "frames" / "frame_00042.png", "mine");
  const Result r = run_gfem(dir, "run plain.toml --out o");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(read_file(dir / "o" / "vtk" / "particles_00099.vtp") == "mine");
  CHECK(read_file(dir / "o" / "frames" / "frame_00042.png") == "mine");
  CHECK_THAT(r.err, Contains("kept 2 files") && Contains(gfem::kOutputManifestName));
}

TEST_CASE("a second writer into an output folder is refused with exit 1 naming the holder's PID",
          "[reliability][output][cli]") {
  const TempDir dir("locked");
  write_file(dir / "s.toml", dropped_pair("0.002", kPlaneFloor));
  {
    const gfem::OutputLock held(dir / "o");  // this test process is the first writer
    const Result r = run_gfem(dir, "run s.toml --out o");
    INFO(r.err);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Contains(fmt::format("PID {}", ::getpid())));
    CHECK_FALSE(fs::exists(dir / "o" / "series.csv"));  // refused before touching the folder
    CHECK_FALSE(fs::exists(dir / "o" / gfem::kOutputManifestName));
  }
  CHECK(run_gfem(dir, "run s.toml --out o").status == 0);  // the lock went with its holder
}

// Rows reach write(2) whole (the next test proves it between any two steps).
// Linux may still stop a write at a page boundary on SIGKILL, so the one row
// the kernel is copying across a page can be cut: rare, but not never. The
// test asks for whole rows in at least two of three kills; before rows were
// written whole, stdio's flushes cut a row in nearly every one.
TEST_CASE("rows are whole after kill -9, and the killed run's folder takes the next run",
          "[reliability][output][cli]") {
  const TempDir dir("kill9");
  write_file(dir / "s.toml", dropped_pair("1000.0", kPlaneFloor));
  int whole = 0;
  for (const double seconds : {0.0, 0.1, 0.2}) {
    CAPTURE(seconds);
    fs::remove_all(dir / "o");  // the wait below must see this run's rows, not the last one's
    REQUIRE(run_and_signal(dir, "s.toml", "o", 8192, "KILL", seconds) == 128 + SIGKILL);
    INFO("series.csv: " << fs::file_size(dir / "o" / "series.csv") << " bytes");
    REQUIRE(fs::file_size(dir / "o" / "series.csv") > 8192);  // more than one buffer was written
    const bool both = whole_rows(dir / "o" / "series.csv") && whole_rows(dir / "o" / "probe_0.csv");
    UNSCOPED_INFO("kill after " << seconds << " s: " << (both ? "whole rows" : "a cut row"));
    whole += both;
  }
  CHECK(whole >= 2);
  write_file(dir / "short.toml", dropped_pair("0.001", kPlaneFloor));
  CHECK(run_gfem(dir, "run short.toml --out o").status == 0);  // the lock went with the killed process
}

TEST_CASE("between any two steps the CSV files on disk end on a whole row", "[reliability][output]") {
  const TempDir dir("whole_rows");
  const gfem::Scenario scenario = gfem::parse_scenario(dropped_pair("0.03", kPlaneFloor), "s.toml");
  gfem::Simulation sim(gfem::Scenario(scenario).model, scenario.run.dt, scenario.run.skin);
  gfem::RunPlan plan;
  plan.end_time = scenario.run.end_time;
  plan.probed_spheres = scenario.probed_spheres;
  plan.output_dir = dir.path();
  std::size_t looks = 0, partial = 0;
  // What a reader (or a kill -9) would find after each step.
  plan.stop_requested = [&] {
    for (const char* name : {"series.csv", "probe_0.csv"}) {
      const std::string text = read_file(dir / name);
      ++looks;
      partial += !text.empty() && text.back() != '\n';
    }
    return false;
  };
  const gfem::RunSummary r = gfem::run_to_end(sim, plan);
  REQUIRE_FALSE(r.failed);
  CHECK(looks == 2 * r.steps);
  CHECK(fs::file_size(dir / "series.csv") > 4 * gfem::RowFile::kFlushBytes);  // the buffer filled many times
  CHECK(partial == 0);
}

TEST_CASE("SIGHUP writes a checkpoint and stops as SIGTERM does", "[reliability][checkpoint][cli]") {
  const TempDir dir("sighup");
  write_file(dir / "s.toml", dropped_pair("1000.0", kPlaneFloor));
  const int status = run_and_signal(dir, "s.toml", "o", 0, "HUP", 0.1);
  INFO(read_file(dir / "part.err"));
  CHECK(status == 128 + SIGHUP);
  CHECK_THAT(read_file(dir / "part.err"), Contains(fmt::format("stopped by signal {}", SIGHUP)));
  CHECK(fs::exists(dir / "o" / "checkpoint.gfem"));
  CHECK(whole_rows(dir / "o" / "series.csv"));  // a checkpoint flushes to a whole row
}

TEST_CASE("a restart into a folder whose CSV files may be another run's is refused with exit 2 naming the file",
          "[reliability][checkpoint][cli]") {
  const TempDir dir("foreign_restart");
  write_file(dir / "s.toml", dropped_pair("0.002", kPlaneFloor));
  REQUIRE(run_gfem(dir, "run s.toml --out a --checkpoint-every 0.001").status == 0);
  REQUIRE(run_gfem(dir, "run s.toml --out b").status == 0);  // the same scenario, another run
  const bool with_manifest = GENERATE(true, false);  // b's own manifest, or CSV files no manifest vouches for
  CAPTURE(with_manifest);
  if (!with_manifest) fs::remove(dir / "b" / gfem::kOutputManifestName);
  const std::string before = read_file(dir / "b" / "series.csv");
  const Result r = run_gfem(dir, "run s.toml --out b --restart a/checkpoint.gfem");
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains(with_manifest ? gfem::kOutputManifestName : "series.csv") && Contains("another run"));
  CHECK(read_file(dir / "b" / "series.csv") == before);  // neither cut nor appended to
}

TEST_CASE("a restart into a folder without the outputs warns and starts a new series at the checkpoint's time",
          "[reliability][checkpoint][cli]") {
  const TempDir dir("restart_elsewhere");
  write_file(dir / "s.toml", dropped_pair("0.002", kPlaneFloor));
  REQUIRE(run_gfem(dir, "run s.toml --out a --checkpoint-every 0.001 --until 0.001").status == 0);
  const Result r = run_gfem(dir, "run s.toml --out c --restart a/checkpoint.gfem");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("series.csv") && Contains("missing") && Contains("new series"));
  const std::vector<std::string> rows = lines_of(read_file(dir / "c" / "series.csv"));
  REQUIRE(rows.size() > 1);
  CHECK(rows[0] == lines_of(read_file(dir / "a" / "series.csv"))[0]);
  // The checkpoint is of step 0.001 s / 1e-5 s = 100; the first row after it describes that instant.
  CHECK(fields_of(rows[1])[0] == Approx(0.001));
}

TEST_CASE("a restart after an imported mesh file changed is refused with exit 2 naming the mesh",
          "[reliability][checkpoint][cli]") {
  const TempDir dir("mesh_changed");
  write_file(dir / "s.toml", dropped_pair("0.003", kStlFloor));
  write_file(dir / "floor.stl", floor_stl("floor"));
  REQUIRE(run_gfem(dir, "run s.toml --out o --checkpoint-every 0.001 --until 0.001").status == 0);
  fs::copy_file(dir / "o" / "checkpoint.gfem", dir / "saved.gfem");
  REQUIRE(run_gfem(dir, "run s.toml --out o --restart saved.gfem --until 0.002").status == 0);  // unchanged: resumes
  write_file(dir / "floor.stl", floor_stl("same_triangles_other_bytes"));
  const Result r = run_gfem(dir, "run s.toml --out o --restart o/checkpoint.gfem");
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("floor.stl") && Contains("changed"));
}

TEST_CASE("a checkpoint path that is not a regular file is refused with exit 2 naming it",
          "[reliability][checkpoint][cli]") {
  const TempDir dir("not_a_file");
  write_file(dir / "s.toml", dropped_pair("0.002", kPlaneFloor));
  fs::create_directories(dir / "folder.gfem");
  REQUIRE(::mkfifo((dir / "pipe.gfem").c_str(), 0600) == 0);  // a reader would wait for a writer forever
  const std::string path = GENERATE(std::string("folder.gfem"), std::string("pipe.gfem"), std::string("/dev/zero"));
  CAPTURE(path);
  const Result r = run_gfem(dir, "run s.toml --out o --restart " + path);
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains(path) && Contains("not a regular file"));
}

TEST_CASE("a checkpoint larger than any of its model can be is refused before it is read",
          "[reliability][checkpoint]") {
  const TempDir dir("too_large");
  const gfem::Scenario s = gfem::parse_scenario(dropped_pair("0.002", kPlaneFloor), "s.toml");
  const std::uint64_t limit = gfem::checkpoint_size_limit(s.model);
  CAPTURE(limit);
  const fs::path file = dir / "big.gfem";
  write_file(file, "GFEMCKPT");
  fs::resize_file(file, limit + 1);  // sparse: no disk taken
  gfem::CheckpointIdentity identity;
  identity.scenario_crc = s.source_crc;
  CHECK_THROWS_WITH(gfem::read_checkpoint(file, identity, s.model), Contains("big.gfem") && Contains("more than"));
}

// /dev/full takes every write with ENOSPC: an output file linked to it is a
// full disk for that file alone, without mounting anything.
TEST_CASE("a full disk names the output file that could not be written, and the cause",
          "[reliability][output][cli]") {
  const TempDir dir("full_file");
  write_file(dir / "s.toml", dropped_pair("0.05", kPlaneFloor));
  const std::string name = GENERATE("series.csv", "probe_0.csv", "particles.csv.tmp");
  CAPTURE(name);
  fs::create_directories(dir / "o");
  fs::create_symlink("/dev/full", dir / "o" / name);
  const Result r = run_gfem(dir, "run s.toml --out o");
  INFO(r.err);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Contains((dir / "o" / name).string()) || Contains("o/" + name));
  CHECK_THAT(r.err, Contains("No space left on device"));
}
