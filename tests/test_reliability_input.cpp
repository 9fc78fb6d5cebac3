// Bad input that used to get through (issue 17): finite values whose derived
// quantities are not, files that are not regular files, mesh files whose
// declarations do not match their contents, and messages that misled.
#include <catch2/catch.hpp>

#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include "support/input.hpp"
#include "support/program.hpp"
#include "scenarios/mesh_import.hpp"
#include "scenarios/model_checks.hpp"
#include "scenarios/scenario_file.hpp"
#include "solver/elements/sphere_elements.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "solver/integration/stable_time_step.hpp"
#include "support/scenarios.hpp"
#include "support/paths.hpp"

namespace {

using namespace gfem::test::input;
namespace fs = std::filesystem;
using gfem_test::TempDir;

// One Hertz ore sphere at rest; RADIUS and DT are replaced by each test.
const std::string kOneSphere = R"([run]
dt = DT
end_time = 1e-4
)" + gfem::test::kOreAndSteelToml + R"(
[[sphere]]
material = "ore"
radius = RADIUS
position = [0.0, 0.0, 0.5]
)";

std::string one_sphere(const std::string& radius, const std::string& dt = "1e-6") {
  return with(with(kOneSphere, "RADIUS", radius), "DT", dt);
}

// The ore of kOreAndSteelMaterialsToml, as the parser builds it.
gfem::Material ore() {
  gfem::Material m;
  m.young = 6.25e10;
  m.poisson = 0.2;
  m.density = 2367.0;
  return m;
}

// A legacy ASCII .vtk polydata of the unit square as one quad, corners in
// the order given.
std::string legacy_quad(const std::string& corners = "0 1 2 3", const std::string& third_point = "1 1 0") {
  return "# vtk DataFile Version 3.0\nsquare\nASCII\nDATASET POLYDATA\nPOINTS 4 double\n0 0 0\n1 0 0\n" + third_point +
         "\n0 1 0\nPOLYGONS 1 5\n4 " + corners + "\n";
}

// Binary STL: 80-byte header, little-endian count, 50 bytes per triangle.
std::string binary_stl(std::uint32_t declared, int triangles) {
  std::string bytes(80, ' ');
  for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<char>((declared >> (8 * k)) & 0xffu));
  for (int t = 0; t < triangles; ++t) {
    const float v[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, static_cast<float>(t), 1, 0};
    bytes.append(reinterpret_cast<const char*>(v), sizeof v);
    bytes.append(2, '\0');
  }
  return bytes;
}

void write(const fs::path& file, const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; }

// An ore sphere over a deformable steel plate imported from `mesh`.
std::string sphere_over_mesh(const fs::path& mesh, const std::string& scale_line) {
  return R"([run]
dt = 1e-7
end_time = 1e-4
)" + gfem::test::kOreAndSteelToml + R"(
[[sphere]]
material = "ore"
radius = 0.01
position = [0.5, 0.5, 0.5]

[[shell_mesh]]
name = "plate"
shape = "file"
material = "steel"
thickness = 0.004
file = ")" + mesh.string() + "\"\n" + scale_line + "\n";
}

}  // namespace

// ---- finite input, non-finite or zero derived quantities -----------------

TEST_CASE("a sphere radius whose mass leaves the range of doubles is refused at its radius key",
          "[reliability][input]") {
  const std::string radius = GENERATE("1e150", "1e-300", "1e-120");
  CAPTURE(radius);
  const double mass = gfem::sphere_mass(std::stod(radius), ore().density);
  REQUIRE_FALSE(gfem::finite_positive(mass));  // the case is what it claims to be
  const std::string toml = one_sphere(radius);
  require_refused(toml, spot_of(toml, "radius = " + radius, radius), {"[[sphere]] #1.radius", "mass", radius == "1e150" ? "infinite" : "zero"});
}

TEST_CASE("a mesh scale that makes areas or masses overflow or underflow is refused at the scale key",
          "[reliability][input][import]") {
  const TempDir dir("reliability_scale");
  write(dir / "plate.vtk", legacy_quad());
  const std::string scale = GENERATE("1e300", "1e-200");
  CAPTURE(scale);
  const double area = std::stod(scale) * std::stod(scale);  // of the unit square, scaled
  REQUIRE_FALSE(gfem::finite_positive(area));
  const std::string toml = sphere_over_mesh(dir / "plate.vtk", "scale = " + scale);
  require_refused(toml, spot_of(toml, "scale = " + scale, scale), {"[[shell_mesh]] #1.scale", "plate"});
}

TEST_CASE("materials whose effective modulus E* overflows are refused at the interaction", "[reliability][input]") {
  // Each modulus is finite and positive, but (1 - nu^2) / E of two of them
  // overflows, so E* = 1 / sum comes out 0.
  const std::string young = "5e-309";
  const double e_star = 1.0 / (2.0 * (1.0 - 0.04) / std::strtod(young.c_str(), nullptr));  // stod refuses subnormals
  REQUIRE(e_star == 0.0);
  const std::string toml = with(one_sphere("0.01"), "young = 6.25e10", "young = " + young);
  require_refused(toml, spot_of(toml, "materials = [\"ore\", \"ore\"]", "[\"ore\", \"ore\"]"),
                  {"[[interaction]] #1.materials", "E*"});
}

TEST_CASE("a node that no entry claims is checked too, so that a new element kind is covered",
          "[reliability][input]") {
  gfem::Scenario s = gfem::parse_scenario(one_sphere("0.01"), "good.toml");
  const double bad = GENERATE(std::numeric_limits<double>::infinity(), std::nan(""), 0.0);
  CAPTURE(bad);
  s.model.nodes.add(gfem::Vec3::Zero(), bad, 1.0);
  CHECK_THROWS_WITH(gfem::check_model_quantities(s), Contains("good.toml") && Contains("node 1 has a mass"));
}

TEST_CASE("a dt one ulp above the stable step says so with the digits that show it", "[reliability][input]") {
  const gfem::Material m = ore();
  const double radius = 0.01;
  const double step = gfem::rayleigh_time_step(radius, m.density, m.young / (2.0 * (1.0 + m.poisson)), m.poisson);
  const double dt = std::nextafter(step, 1.0);
  const double ratio = dt / step;
  REQUIRE(ratio > 1.0);
  const std::string toml = one_sphere("0.01", fmt::format("{}", dt));
  const auto error = error_of(toml);
  REQUIRE(error.has_value());
  INFO(error->what());
  CHECK_THAT(error->message(), Contains(fmt::format("is {} times", ratio)));
  CHECK_THAT(error->message(), !Contains("is 1 times"));
}

// ---- scenario files that are not regular files -------------------------

TEST_CASE("a scenario that is a folder, a device or a link to one is refused naming it, without reading it",
          "[reliability][input]") {
  const TempDir dir("reliability_not_a_file");
  fs::create_directory(dir / "folder.toml");
  fs::create_symlink("/dev/zero", dir / "zero.toml");
  fs::create_symlink("/dev/urandom", dir / "random.toml");
  const fs::path file = GENERATE(as<fs::path>{}, "folder.toml", "zero.toml", "random.toml", "/dev/null");
  const fs::path path = file.is_absolute() ? file : dir / file;
  CAPTURE(path);
  try {
    gfem::load_scenario(path);
    FAIL("accepted");
  } catch (const gfem::ScenarioError& e) {
    INFO(e.what());
    CHECK(e.where().file == path.string());
    CHECK_THAT(e.message(), Contains("not a scenario file"));
  }
}

TEST_CASE("gfem check of a folder or /dev/zero exits 2 naming it", "[reliability][input][cli]") {
  const TempDir dir("reliability_check_device");
  fs::create_directory(dir / "folder.toml");
  const std::string target = GENERATE("folder.toml", "/dev/zero");
  const gfem_test::Result r = gfem_test::gfem(dir, "check " + target);
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains(target + ": error:") && Contains("not a scenario file"));
}

TEST_CASE("a scenario file over the size limit is refused with both sizes", "[reliability][input]") {
  const TempDir dir("reliability_big");
  const std::string text = one_sphere("0.01");
  write(dir / "big.toml", text);
  const std::size_t limit = text.size() - 1;
  CHECK_THROWS_WITH(gfem::read_scenario_text(dir / "big.toml", limit),
                    Contains("big.toml") && Contains(std::to_string(text.size())) && Contains(std::to_string(limit)));
  CHECK(gfem::read_scenario_text(dir / "big.toml", text.size()) == text);
}

// ---- messages --------------------------------------------------------------

TEST_CASE("a scenario that starts with a UTF-8 byte order mark is read as without it", "[reliability][input]") {
  const std::string text = one_sphere("0.01");
  const gfem::Scenario plain = gfem::parse_scenario(text, "plain.toml");
  const gfem::Scenario marked = gfem::parse_scenario("\xEF\xBB\xBF" + text, "marked.toml");
  CHECK(marked.model.spheres.size() == plain.model.spheres.size());
  CHECK(marked.run.dt == plain.run.dt);
  // A mark anywhere else is still a stray character.
  CHECK(error_of(with(text, "[[sphere]]", "\xEF\xBB\xBF[[sphere]]")).has_value());
}

TEST_CASE("a legacy .vtk file that is truncated or has a NaN point says so, naming the file", "[reliability][import]") {
  const TempDir dir("reliability_legacy");
  const std::string whole = legacy_quad();
  struct Case {
    std::string name, text, expected;
  };
  const Case c = GENERATE_COPY(values<Case>({
      {"in_points", whole.substr(0, whole.find("0 1 0\nPOLYGONS")), "truncated"},
      {"in_cells", whole.substr(0, whole.size() - 4), "truncated"},
      {"nan", legacy_quad("0 1 2 3", "nan 1 0"), "point 2 is not finite"},
      {"inf", legacy_quad("0 1 2 3", "1 inf 0"), "point 2 is not finite"},
  }));
  CAPTURE(c.name);
  write(dir / (c.name + ".vtk"), c.text);
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / (c.name + ".vtk")),
                    Contains(c.name + ".vtk") && Contains(c.expected) && !Contains("no quads"));
}

// Found by the mesh-reader fuzzer: VTK 9.1's legacy reader crashes (a null
// dereference in vtkDataReader::ReadString) on a NUL byte after a keyword.
TEST_CASE("an ASCII legacy .vtk file holding a control character is refused, naming its line", "[reliability][import]") {
  const TempDir dir("reliability_legacy_nul");
  std::string text = legacy_quad();
  const std::size_t at = text.find("POLYGONS");
  REQUIRE(at != std::string::npos);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  text.insert(at, std::string(4, '\0'));
  write(dir / "nul.vtk", text);
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / "nul.vtk"),
                    Contains("nul.vtk") && Contains(fmt::format("line {}", line)) && Contains("control character"));
}

// Found by the mesh-reader fuzzer: the same reader crashes on a word in a
// cell section that is not an integer.
TEST_CASE("a legacy .vtk cell section with a value or count that is not an integer is refused, naming it", "[reliability][import]") {
  const TempDir dir("reliability_legacy_word");
  write(dir / "word.vtk", legacy_quad("type1 1 2 3"));  // the cell's values: 4, then its corners
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / "word.vtk"),
                    Contains("word.vtk") && Contains("value 1 of the POLYGONS section") && !Contains("type1"));
  // and on a count of the section's own line (a later finding)
  std::string text = legacy_quad();
  text.replace(text.find("POLYGONS 1 5"), 12, "POLYGONS 1 5x");
  write(dir / "count.vtk", text);
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / "count.vtk"),
                    Contains("count.vtk") && Contains("POLYGONS line's counts are not non-negative integers"));
  // and on more cells than the section's values hold (VTK reads past them)
  text = legacy_quad();
  text.replace(text.find("POLYGONS 1 5"), 12, "POLYGONS 341 5");
  write(dir / "cells.vtk", text);
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / "cells.vtk"),
                    Contains("cells.vtk") && Contains("declares 341 cells in 5 values") && Contains("cell 1"));
  // VTK takes a keyword by its start, in any case: so do the checks
  text = legacy_quad();
  text.replace(text.find("POLYGONS 1 5"), 12, "polygons\xe0\xcc 341 5");
  write(dir / "prefix.vtk", text);
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / "prefix.vtk"),
                    Contains("prefix.vtk") && Contains("POLYGONS line declares 341 cells in 5 values"));
  // a point id beyond an int, or beyond the points declared
  write(dir / "big.vtk", legacy_quad("0 1 16666666666666666 3"));
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / "big.vtk"), Contains("big.vtk") && Contains("value 3 of the POLYGONS section is too large"));
  // a point count whose coordinates would overflow a count (a fuzzer finding of gfem's own: UBSan)
  std::string huge = legacy_quad();
  huge.replace(huge.find("POINTS 4"), 8, "POINTS 6555555555555555555");
  write(dir / "huge.vtk", huge);
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / "huge.vtk"), Contains("huge.vtk") && Contains("more than a VTK file can hold"));
  write(dir / "beyond.vtk", legacy_quad("0 1 2 4"));
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / "beyond.vtk"),
                    Contains("beyond.vtk") && Contains("cell 0 of the POLYGONS section names point 4") && Contains("declares 4 points"));
}

// Found by the mesh-reader fuzzer: VTK takes the file type from the first
// word after two header lines, lower-cased, so "aSCII" is ASCII to it; the
// checks skipped such a file as binary, and VTK 9.1 crashed (in ReadString)
// on a byte 0xff as the last value of its POLYGONS section.
TEST_CASE("a legacy .vtk file that VTK reads as ASCII is checked as ASCII, whatever the case of its type word",
          "[reliability][import]") {
  const TempDir dir("reliability_legacy_type");
  struct Case {
    std::string name, type_line;
  };
  const Case c = GENERATE_COPY(values<Case>({
      {"mixed_case", "aSCII"},
      {"lower_case", "ascii"},
      {"after_blank_line", "\n  ASCII"},
      {"longer_word", "ASCIIfied"},
  }));
  CAPTURE(c.name);
  std::string text = legacy_quad("0 1 2 3");
  text.replace(text.find("\nASCII\n"), 7, "\n" + c.type_line + "\n");
  write(dir / "good.vtk", text);
  CHECK(gfem::read_quad_mesh(dir / "good.vtk").quads.size() == 1);
  text.replace(text.rfind("3\n"), 2, "\xff\n");
  write(dir / "bad.vtk", text);
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / "bad.vtk"),
                    Contains("bad.vtk") && Contains("value 4 of the POLYGONS section is not a non-negative integer"));
}

TEST_CASE("a bow-tie quad is refused as self-intersecting, naming its cell", "[reliability][import]") {
  const TempDir dir("reliability_bowtie");
  write(dir / "bowtie.vtk", legacy_quad("0 2 1 3"));  // (0,0) (1,1) (1,0) (0,1): edges 0-1 and 2-3 cross
  CHECK_THROWS_WITH(gfem::read_quad_mesh(dir / "bowtie.vtk"),
                    Contains("bowtie.vtk: cell 0") && Contains("bow-tie") && !Contains("no area"));
}

TEST_CASE("a mesh file's unreadable text is not echoed in the message", "[reliability][import]") {
  const TempDir dir("reliability_echo");
  const std::string secret = "a line that must not appear in gfem's messages";
  const std::string name = GENERATE("junk.vtk", "junk.vtu", "junk.stl");
  CAPTURE(name);
  write(dir / name, secret + "\n" + secret + "\n");
  try {
    name == "junk.stl" ? (void)gfem::read_triangle_mesh(dir / name) : (void)gfem::read_quad_mesh(dir / name);
    FAIL("accepted");
  } catch (const gfem::MeshImportError& e) {
    INFO(e.what());
    CHECK_THAT(e.what(), Contains(name) && !Contains("must not appear"));
  }
}

TEST_CASE("a binary STL whose triangle count is beyond its size is refused before reading, with both numbers",
          "[reliability][import]") {
  const TempDir dir("reliability_stl_count");
  const std::uint32_t declared = GENERATE(std::uint32_t{3}, std::uint32_t{40'000'000}, std::uint32_t{0xffffffffu});
  CAPTURE(declared);
  const std::string bytes = binary_stl(declared, 2);
  write(dir / "count.stl", bytes);
  CHECK_THROWS_WITH(gfem::read_triangle_mesh(dir / "count.stl"),
                    Contains("count.stl") && Contains(std::to_string(declared)) &&
                        Contains(std::to_string(bytes.size())));
}

// Found by the mesh-reader fuzzer (bench/RESULTS.md): VTK chooses ASCII or
// binary by the share of non-text bytes in the first 256, not by "solid", so
// a text STL with stray bytes early on had its bytes 80-83 read as a count.
TEST_CASE("an STL that starts with solid but that VTK reads as binary is checked as binary", "[reliability][import]") {
  const TempDir dir("reliability_stl_sniff");
  const std::string facet = " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
                            "  endloop\n endfacet\n";
  const std::string stray(20, '\xec');  // 20 of the first 256 bytes: over VTK's 5 %
  write(dir / "stray.stl", "solid t\n" + facet + stray + facet + "endsolid t\n");
  CHECK_THROWS_WITH(gfem::read_triangle_mesh(dir / "stray.stl"),
                    Contains("stray.stl") && Contains("read as binary") && Contains("triangles"));
  // A few such bytes (in its name), under 5 %, leave it text to VTK and to the checks.
  write(dir / "few.stl", "solid t" + std::string(5, '\xec') + "\n" + facet + facet + "endsolid t\n");
  CHECK(gfem::read_triangle_mesh(dir / "few.stl").triangles.size() == 2);
}

TEST_CASE("a binary STL cut mid-triangle is refused as truncated", "[reliability][import]") {
  const TempDir dir("reliability_stl_cut");
  const std::string whole = binary_stl(2, 2);
  const std::size_t cut = GENERATE(1, 20, 49);
  CAPTURE(cut);
  write(dir / "cut.stl", whole.substr(0, whole.size() - cut));
  CHECK_THROWS_WITH(gfem::read_triangle_mesh(dir / "cut.stl"), Contains("cut.stl") && Contains("truncated"));
  write(dir / "whole.stl", whole);
  CHECK(gfem::read_triangle_mesh(dir / "whole.stl").triangles.size() == 2);
}

TEST_CASE("an ASCII STL that ends mid-facet is refused as truncated", "[reliability][import]") {
  const TempDir dir("reliability_stl_ascii");
  const std::string whole =
      "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n "
      "endfacet\nendsolid t\n";
  write(dir / "whole.stl", whole);
  REQUIRE(gfem::read_triangle_mesh(dir / "whole.stl").triangles.size() == 1);
  const std::string end = GENERATE("   vertex 0 1 0", "endsolid t");
  CAPTURE(end);
  write(dir / "cut.stl", whole.substr(0, whole.find(end)));
  CHECK_THROWS_WITH(gfem::read_triangle_mesh(dir / "cut.stl"), Contains("cut.stl") && Contains("truncated"));
}

// ---- memory -------------------------------------------------------------------

namespace {

struct Measured {
  int status = -1;
  std::string err;
  double peak_rss_bytes = 0.0;
};

// Runs `shell_prefix gfem arguments` in `dir` as a child of its own and
// measures that child's peak resident set size (wait4's rusage: the same
// ru_maxrss that getrusage(RUSAGE_CHILDREN) reports, for this child alone,
// whatever other children the test process has had).
Measured measured_gfem(const TempDir& dir, const std::string& shell_prefix, const std::string& arguments) {
  const std::string command = fmt::format("cd {} && {} exec {} {} > stdout.txt 2> stderr.txt", gfem_test::quoted(dir.path()),
                                          shell_prefix, gfem_test::quoted(gfem_test::gfem_executable()), arguments);
  INFO("command: " << command);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int raw = 0;
  struct rusage usage {};
  REQUIRE(::wait4(child, &raw, 0, &usage) == child);
  REQUIRE(WIFEXITED(raw));
  Measured m;
  m.status = WEXITSTATUS(raw);
  m.err = gfem_test::read_file(dir / "stderr.txt");
  m.peak_rss_bytes = static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux: kilobytes
  return m;
}

// An hcp block of ore spheres at rest, `skin` in radii, a few steps.
std::string resting_block(int per_side, double skin_radii) {
  const double r = 0.005;
  return fmt::format(R"([run]
dt = 1e-6
end_time = 5e-6
skin = {}
)", skin_radii * r) + gfem::test::kOreAndSteelToml + fmt::format(R"(
[[sphere_block]]
material = "ore"
radius = {}
lattice = "hcp"
min = [0.0, 0.0, 0.0]
max = [{}, {}, {}]
)", r, per_side * 2 * r, per_side * 2 * r, per_side * 2 * r);
}

// Runs `toml` as block.toml in `dir` and holds gfem's estimate of its memory
// within a factor 2 of the run's peak resident set size, which must be over
// 200 MB: the model must be the bulk of it, or the test would measure the
// process.
void check_memory_estimate(const TempDir& dir, const std::string& toml) {
  gfem_test::write_file(dir / "block.toml", toml);
  const gfem::Scenario s = gfem::parse_scenario(toml, "block.toml");
  const double estimate = static_cast<double>(gfem::estimated_memory_bytes(s));
  const Measured m = measured_gfem(dir, "", "run block.toml --force --threads 2 --out out");
  INFO(m.err);
  REQUIRE(m.status == 0);
  CAPTURE(s.model.spheres.size(), s.model.elements.of<gfem::TetKind>().size(), s.model.contact_nodes.size(),
          estimate / 1048576.0, m.peak_rss_bytes / 1048576.0);
  REQUIRE(m.peak_rss_bytes > 200.0 * 1048576.0);
  CHECK(estimate >= 0.5 * m.peak_rss_bytes);
  CHECK(estimate <= 2.0 * m.peak_rss_bytes);
}

}  // namespace

TEST_CASE("the memory estimate of spheres with a large Verlet skin is within a factor 2 of the run's peak",
          "[reliability][input][memory]") {
  const TempDir dir("reliability_memory");
  const double skin_radii = GENERATE(3.0, 5.0);
  CAPTURE(skin_radii);
  check_memory_estimate(dir, resting_block(26, skin_radii));
}

// A rubber block of cells^3 cubes (six tetrahedra each) resting on a plane
// under a face pressure, a few steps: its elements, nodes, facets and
// contact nodes are the run's memory.
TEST_CASE("the memory estimate of a large solid on a plane is within a factor 2 of the run's peak",
          "[reliability][input][memory][solid]") {
  const TempDir dir("reliability_memory_solid");
  const int cells = 40;
  const std::string toml = fmt::format(R"([run]
dt = 1e-6
end_time = 3e-6

[[material]]
name = "rubber"
young = 1e7
poisson = 0.3
density = 1000.0

[[interaction]]
materials = ["rubber", "rubber"]
normal = "hooke"
stiffness = 1e5
restitution = 0.5
friction = 0.5

[[plane]]
material = "rubber"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[solid_mesh]]
name = "block"
shape = "box"
material = "rubber"
corner = [0.0, 0.0, 0.0]
size = [{0}, {0}, {0}]
element_size = 0.01

[[solid_mesh.load]]
node_set = "z1"
pressure = 1000.0
)", 0.01 * cells);
  check_memory_estimate(dir, toml);
}

TEST_CASE("running out of memory while loading a scenario is exit 1, naming the stage, not a numerical failure",
          "[reliability][input][cli][memory]") {
  const TempDir dir("reliability_oom_load");
  // About 2.4 million spheres (an hcp block of 1.2 m, radius 5 mm): their
  // node store alone is about 400 MB, more than the 600 MB of address space
  // leave beside the libraries' 300 MB.
  gfem_test::write_file(dir / "huge.toml", resting_block(120, 0.2));
  const Measured m = measured_gfem(dir, "ulimit -v 600000 &&", "check huge.toml");
  INFO(m.err);
  CHECK(m.status == 1);
  CHECK_THAT(m.err, Contains("out of memory in stage 'loading the scenario'"));
}

TEST_CASE("running out of memory in a step stage is exit 1, naming the stage, not exit 3", "[reliability][input][cli][memory]") {
  const TempDir dir("reliability_oom_step");
  // About 11 000 spheres: they load in a few MB; their first pair list (a
  // skin of 8 radii: about 370 pairs per sphere, 4 million pairs) needs
  // over 600 MB more than the 700 MB of address space leave beside the
  // libraries' 300 MB.
  gfem_test::write_file(dir / "skin.toml", resting_block(20, 8.0));
  const Measured m = measured_gfem(dir, "ulimit -v 700000 &&", "run skin.toml --force --threads 1 --out out");
  INFO(m.err);
  CHECK(m.status == 1);
  CHECK_THAT(m.err, Contains("out of memory in stage"));
  CHECK_THAT(m.err, !Contains("went wrong"));
}

// ---- command line -------------------------------------------------------------

TEST_CASE("gfem run refuses a --checkpoint-every below dt with exit 2 naming the option and dt", "[reliability][cli]") {
  const TempDir dir("reliability_checkpoint_every");
  const std::string dt = "1e-6";
  gfem_test::write_file(dir / "one.toml", one_sphere("0.01", dt));
  const double below = std::stod(dt) / GENERATE(2.0, 1000.0);
  CAPTURE(below);
  const gfem_test::Result r = gfem_test::gfem(dir, fmt::format("run one.toml --out out --checkpoint-every {}", below));
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("--checkpoint-every") && Contains(fmt::format("dt = {} s", std::stod(dt))));
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("gfem run takes a --max-memory far beyond 2^64 bytes as no limit, not as an overflow into a refusal", "[reliability][cli]") {
  const TempDir dir("reliability_max_memory");
  gfem_test::write_file(dir / "one.toml", one_sphere("0.01"));
  const double mb = GENERATE(1e13, 1.8e13, 1e14, 1e300);
  CAPTURE(mb);
  REQUIRE(mb * 1048576.0 > 1e19);  // at or beyond what a 64-bit byte count holds
  const gfem_test::Result r = gfem_test::gfem(dir, fmt::format("run one.toml --out out --max-memory {}", mb));
  INFO(r.err);
  CHECK(r.status == 0);
}
