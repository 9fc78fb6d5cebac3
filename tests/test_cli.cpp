// End-to-end: the real `gfem` program on scenario files written to a
// temporary folder, its exit status, what it prints and the files it writes.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/program.hpp"
#include "support/scenario_texts.hpp"
#include "support/paths.hpp"

namespace fs = std::filesystem;
using namespace gfem_test;
using Catch::Matchers::Contains;

namespace {

// The 1-based line of the only occurrence of `needle`.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(needle, at + 1) == std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// Ten spheres: two [[sphere]] (the second probed, id 1) and a 2 x 2 x 2 block,
// on a floor; 100 steps, a row every 10.
const std::string kTiny = R"([run]
dt = 1e-6
end_time = 1e-4
probe_every = 1e-5
gravity = [0.0, 0.0, -9.81]

[[material]]
name = "glass"
young = 4.8e10
poisson = 0.2
density = 2800.0

[[material]]
name = "steel"
young = 2.0e11
poisson = 0.3
density = 7800.0

[[interaction]]
materials = ["glass", "glass"]
normal = "hertz"
restitution = 0.9
friction = 0.3

[[interaction]]
materials = ["glass", "steel"]
normal = "hertz"
restitution = 0.5
friction = 0.3

[[sphere]]
material = "glass"
radius = 0.01
position = [0.0, 0.0, 0.0101]
velocity = [0.0, 0.0, -1.0]

[[sphere]]
material = "glass"
radius = 0.01
position = [0.05, 0.0, 0.03]
probe = true

[[sphere_block]]
material = "glass"
radius = 0.005
lattice = "cubic"
min = [0.1, 0.1, 0.0]
max = [0.12, 0.12, 0.02]

[[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)";

// About a hundred soft spheres thrown down and sideways into an open box.
const std::string kBox = R"([run]
dt = 2e-5
end_time = 1.2e-2
probe_every = 2e-4
gravity = [0.0, 0.0, -9.81]

[[material]]
name = "rubber"
young = 1e7
poisson = 0.3
density = 1000.0

[[material]]
name = "wall"
young = 2e11
poisson = 0.3
density = 7800.0

[[interaction]]
materials = ["rubber", "rubber"]
normal = "hertz"
restitution = 0.5
friction = 0.4

[[interaction]]
materials = ["rubber", "wall"]
normal = "hertz"
restitution = 0.5
friction = 0.4

[[sphere_block]]
material = "rubber"
radius = 0.005
lattice = "hcp"
gap = 0.001
min = [0.001, 0.001, 0.001]
max = [0.059, 0.059, 0.04]
velocity = [0.2, -0.1, -0.5]
spin = [0.0, 0.0, 3.0]

[[sphere]]
material = "rubber"
radius = 0.004
position = [0.03, 0.03, 0.05]
velocity = [0.0, 0.0, -2.0]
probe = true

[[plane]]
material = "wall"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[plane]]
material = "wall"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]

[[plane]]
material = "wall"
point = [0.06, 0.0, 0.0]
normal = [-1.0, 0.0, 0.0]

[[plane]]
material = "wall"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]

[[plane]]
material = "wall"
point = [0.0, 0.06, 0.0]
normal = [0.0, -1.0, 0.0]
)";


// The value of `key=` in a `done steps=... state_hash=...` line.
std::string field(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(" " + key + "=");
  if (at == std::string::npos) return {};
  const std::size_t begin = at + key.size() + 2;
  return line.substr(begin, line.find(' ', begin) - begin);
}

std::string summary_line(const std::string& out) {
  for (const std::string& line : lines_of(out))
    if (line.find("state_hash=") != std::string::npos) return line;
  return {};
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("gfem run refuses a bad scenario with status 2, file:line, and writes nothing", "[cli]") {
  struct Case {
    std::string name;
    std::string toml;
    std::string offending;  // text on the line the error must name
  };
  const Case c = GENERATE(values<Case>({
      {"unknown_key", with(kTiny, "probe = true", "probe = true\nprobed = true"), "probed = true"},
      {"syntax", with(kTiny, "restitution = 0.5", "restitution = = 0.5"), "restitution = = 0.5"},
      {"unknown_material", with(kTiny, "material = \"steel\"", "material = \"iron\""), "material = \"iron\""},
      {"big_dt", with(kTiny, "dt = 1e-6", "dt = 1e-5"), "dt = 1e-5"},  // 1.5 of the Rayleigh step
      {"overlap", with(kTiny, "position = [0.05, 0.0, 0.03]", "position = [0.0, 0.0, 0.025]"),
       "[[sphere]]\nmaterial = \"glass\"\nradius = 0.01\nposition = [0.0, 0.0, 0.025]"},
  }));
  CAPTURE(c.name);
  const TempDir dir("run_bad_" + c.name);
  write_file(dir / "bad.toml", c.toml);
  const Result r = gfem(dir, "run bad.toml --out " + quoted(dir / "out"));
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains(fmt::format("bad.toml:{}:", line_of(c.toml, c.offending))));
  CHECK_THAT(r.err, Contains("error:"));
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("gfem check refuses a bad scenario with status 2", "[cli]") {
  const TempDir dir("check_bad");
  const std::string toml = with(kTiny, "young = 2.0e11", "young = -2.0e11");
  write_file(dir / "bad.toml", toml);
  const Result r = gfem(dir, "check bad.toml");
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains(fmt::format("bad.toml:{}:", line_of(toml, "young = -2.0e11"))));
}

TEST_CASE("gfem refuses a missing file and a bad command line with status 2", "[cli]") {
  const TempDir dir("usage");
  SECTION("no such file") {
    const Result r = gfem(dir, "check missing.toml");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Contains("missing.toml"));
  }
  SECTION("no subcommand") { CHECK(gfem(dir, "").status == 2); }
  SECTION("unknown subcommand") { CHECK(gfem(dir, "frobnicate x.toml").status == 2); }
  SECTION("run without a file") { CHECK(gfem(dir, "run").status == 2); }
  SECTION("a bad thread count") {
    write_file(dir / "good.toml", kTiny);
    CHECK(gfem(dir, "run good.toml --threads 0 --out out").status == 2);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
}

TEST_CASE("gfem check accepts a good scenario and prints its counts", "[cli]") {
  const TempDir dir("check_good");
  write_file(dir / "good.toml", kTiny);
  const Result r = gfem(dir, "check good.toml");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 0);
  const auto lines = lines_of(r.out);
  CHECK(std::find(lines.begin(), lines.end(), "spheres: 10") != lines.end());
  CHECK(std::find(lines.begin(), lines.end(), "planes: 1") != lines.end());
  CHECK(std::find(lines.begin(), lines.end(), "materials: 2") != lines.end());
  CHECK(std::find(lines.begin(), lines.end(), "steps: 100") != lines.end());
  CHECK_THAT(r.out, Contains("rayleigh_step_s: "));
  CHECK(r.err.find("warning") == std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));  // check writes nothing
}

TEST_CASE("gfem check prints a time-step warning on stderr and still passes", "[cli]") {
  const TempDir dir("check_warning");
  // 5e-6 s is about 0.77 of the Rayleigh step of the block's spheres (radius 0.005 m).
  const std::string toml = with(kTiny, "dt = 1e-6", "dt = 5e-6");
  write_file(dir / "warn.toml", toml);
  const Result r = gfem(dir, "check warn.toml");
  INFO("stderr: " << r.err);
  CHECK(r.status == 0);
  // Located at the dt value, as compilers locate theirs.
  const std::size_t dt_line = static_cast<std::size_t>(std::count(toml.begin(), toml.begin() + toml.find("dt = 5e-6"), '\n')) + 1;
  CHECK_THAT(r.err, Contains(fmt::format("warn.toml:{}:6: warning:", dt_line)) && Contains("Rayleigh"));
}

TEST_CASE("gfem run --profile prints time per stage and for output, a plain run the short line", "[cli]") {
  const TempDir dir("run_profile");
  write_file(dir / "good.toml", kTiny);
  const Result plain = gfem(dir, "run good.toml --out " + quoted(dir / "plain"));
  REQUIRE(plain.status == 0);
  CHECK_THAT(plain.err, Contains("stage wall seconds: bin cells "));
  CHECK_THAT(plain.err, !Contains("ns/p-step"));
  const Result r = gfem(dir, "run good.toml --profile --out " + quoted(dir / "out"));
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK_FALSE(summary_line(r.out).empty());  // the summary line stays as it is
  CHECK_THAT(r.err, Contains("profile: 100 steps, 10 particles"));
  CHECK_THAT(r.err, !Contains("stage wall seconds"));
  for (const char* row : {"bin cells", "detect pairs", "contact forces", "element internal forces", "gather",
                          "update nodes", "step graph (sum)", "output", "other", "total"}) {
    CAPTURE(row);
    CHECK_THAT(r.err, Contains(fmt::format("\n  {} ", row)));
  }
  // The total row: the run's wall time at 100 %.
  const std::size_t total = r.err.find("\n  total ");
  REQUIRE(total != std::string::npos);
  std::istringstream row(r.err.substr(total + 1, r.err.find('\n', total + 1) - total - 1));
  std::string name, seconds, percent;
  row >> name >> seconds >> percent;
  CHECK(name == "total");
  CHECK(percent == "100.0");
}

TEST_CASE("gfem run writes series.csv and the probes, and prints a summary", "[cli]") {
  const TempDir dir("run_good");
  write_file(dir / "good.toml", kTiny);
  const Result r = gfem(dir, "run good.toml --out " + quoted(dir / "out"));
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const std::string summary = summary_line(r.out);
  CAPTURE(summary);
  for (const char* key : {"steps", "particles", "wall_s", "particle_steps_per_s", "state_hash"})
    CHECK_FALSE(field(summary, key).empty());
  CHECK(field(summary, "steps") == "100");
  CHECK(field(summary, "particles") == "10");
  CHECK(field(summary, "state_hash").size() == 16);

  REQUIRE(fs::exists(dir / "out" / "series.csv"));
  const auto series = lines_of(read_file(dir / "out" / "series.csv"));
  REQUIRE_FALSE(series.empty());
  CHECK(series[0] == "t,kinetic_translational,kinetic_rotational,potential,contact_elastic,contacts");
  // A row every 10 of 100 steps: steps 0, 10, ..., 90; the first at t = 0.
  CHECK(series.size() == 1 + 10);
  if (series.size() > 1) CHECK(series[1].rfind("0,", 0) == 0);

  CHECK_FALSE(fs::exists(dir / "out" / "probe_0.csv"));
  REQUIRE(fs::exists(dir / "out" / "probe_1.csv"));
  const auto probe = lines_of(read_file(dir / "out" / "probe_1.csv"));
  REQUIRE_FALSE(probe.empty());
  CHECK(probe[0] == "t,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz");
  CHECK(probe.size() == series.size());
  if (probe.size() > 1) {
    // The probed sphere starts at rest at (0.05, 0, 0.03).
    const auto row = fields_of(probe[1]);
    REQUIRE(row.size() == 13);
    CHECK(row[0] == 0.0);
    CHECK(row[1] == Approx(0.05));
    CHECK(row[2] == Approx(0.0).margin(1e-12));
    CHECK(row[3] == Approx(0.03));
    CHECK(row[6] == Approx(0.0).margin(1e-9));  // vz at t = 0
  }
}

TEST_CASE("gfem run gives the same state hash on 1 and 2 threads", "[cli]") {
  const TempDir dir("threads");
  write_file(dir / "box.toml", kBox);
  const Result one = gfem(dir, "run box.toml --threads 1 --out out1");
  const Result two = gfem(dir, "run box.toml --threads 2 --out out2");
  INFO("1 thread: " << one.out << one.err << "\n2 threads: " << two.out << two.err);
  REQUIRE(one.status == 0);
  REQUIRE(two.status == 0);
  const std::string hash1 = field(summary_line(one.out), "state_hash");
  const std::string hash2 = field(summary_line(two.out), "state_hash");
  CHECK(field(summary_line(one.out), "steps") == "600");
  CHECK(field(summary_line(one.out), "threads") == "1");
  CHECK(field(summary_line(two.out), "threads") == "2");
  const int particles = std::stoi(field(summary_line(one.out), "particles"));
  CHECK(particles >= 80);
  CHECK(particles <= 150);
  REQUIRE_FALSE(hash1.empty());
  CHECK(hash1 == hash2);
  // The run must have been worth comparing: spheres touched each other and the walls.
  const auto series = lines_of(read_file(dir / "out1" / "series.csv"));
  int most_contacts = 0;
  for (std::size_t k = 1; k < series.size(); ++k)
    most_contacts = std::max(most_contacts, std::stoi(series[k].substr(series[k].rfind(',') + 1)));
  CHECK(most_contacts >= 20);
  // Energies are summed in a fixed order: the series are the same bits.
  CHECK(read_file(dir / "out1" / "series.csv") == read_file(dir / "out2" / "series.csv"));
  CHECK(read_file(dir / "out1" / "probe_0.csv") == read_file(dir / "out2" / "probe_0.csv"));
}

TEST_CASE("a run that goes numerically wrong exits 3, names the step and spheres, and keeps its output", "[cli]") {
  const TempDir dir("run_fails");
  write_file(dir / "through.toml", test_scenarios::kPassingSpheres);
  const Result r = gfem(dir, "run through.toml --out " + quoted(dir / "out"));
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 3);
  CHECK_THAT(r.err, Contains("through.toml: error:"));
  CHECK_THAT(r.err, Contains("step "));
  CHECK_THAT(r.err, Contains("spheres 0 and 1"));
  CHECK_THAT(r.out, Contains("failed steps="));
  REQUIRE(fs::exists(dir / "out" / "series.csv"));
  const auto series = lines_of(read_file(dir / "out" / "series.csv"));
  CHECK(series.size() > 1);  // the rows up to the last good step
  CHECK(fs::exists(dir / "out" / "probe_0.csv"));
  // The run stopped early: fewer steps than the 1000 asked for.
  const std::string steps = field(summary_line(r.out), "steps");
  REQUIRE_FALSE(steps.empty());
  CHECK(std::stoi(steps) < 1000);
}

TEST_CASE("gfem check accepts every scenario shipped in the repository", "[cli]") {
  const TempDir dir("check_shipped");
  std::vector<fs::path> files;
  const fs::path scenarios = fs::path(gfem_test::gfem_source_dir()) / "scenarios";
  for (const fs::path& folder : {scenarios, scenarios / "validation"})
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path().extension() == ".toml") files.push_back(entry.path());
  REQUIRE_FALSE(files.empty());
  // Every scenario stands alone: its walls are generated, or its mesh files
  // are in the repository next to it.
  for (const fs::path& file : files) {
    const Result r = gfem(dir, "check " + quoted(file));
    INFO(file.string() << "\nstderr: " << r.err);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Contains("spheres: "));
  }
}
