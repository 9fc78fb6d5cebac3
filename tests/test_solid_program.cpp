// The gfem program on scenarios with solids: what `gfem check` prints, what
// a run writes, and how a failed run names its tetrahedron.
#include <catch2/catch.hpp>

#include <algorithm>

#include "support/scenario_texts.hpp"
#include "support/program.hpp"

namespace {

using namespace gfem_test;
using Catch::Matchers::Contains;

// A 0.1 x 0.1 x 0.4 m column of 1 x 1 x 4 cells on its base, no spheres.
std::string column(const std::string& dt_lines) {
  return "[run]\n" + dt_lines + R"(
end_time = 0.02
gravity = [0.0, 0.0, -9.81]

)" + test_scenarios::kRubberColumn;
}

bool has_line(const std::string& text, const std::string& line) {
  const auto lines = lines_of(text);
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

}  // namespace

TEST_CASE("gfem check prints a solid's element count and stable step", "[solid][cli]") {
  const TempDir dir("solid_check");
  write_file(dir / "column.toml", column("dt = 1e-4"));
  const Result r = gfem(dir, "check column.toml");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 0);
  CHECK(has_line(r.out, "solid_elements: 24"));  // 1 x 1 x 4 cells of 6
  CHECK(has_line(r.out, "nodes: 20"));            // 2 x 2 x 5 grid points
  CHECK_THAT(r.out, Contains("solid_step_s: "));
  CHECK_THAT(r.out, Contains("walls: 1 (36 facets, 4 kg)"));  // 2 x 2 (1 + 4 + 4) triangles, rho V
  CHECK(r.out.find("shell_elements") == std::string::npos);
  CHECK(has_line(r.out, "rayleigh_step_s: none (no spheres)"));  // not "inf (sphere 0; dt is 0 of it)"
}

TEST_CASE("a run of a solid writes solids.csv and the solid columns of series.csv", "[solid][cli]") {
  const TempDir dir("solid_run");
  write_file(dir / "column.toml", column("dt = 1e-4\nprobe_every = 1e-3"));
  const Result r = gfem(dir, "run column.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("largest solid von Mises stress"));
  CHECK_THAT(r.out, Contains("(wall 'column')"));
  const auto solids = lines_of(read_file(dir / "out" / "solids.csv"));
  REQUIRE(solids.size() == 1 + 24);
  CHECK_THAT(solids[0], Contains("szz_pa"));
  const std::string header = lines_of(read_file(dir / "out" / "series.csv")).at(0);
  CHECK_THAT(header, Contains("max_solid_von_mises_pa,max_solid_von_mises_element"));
  CHECK(header.find("max_von_mises_pa") == std::string::npos);  // the shells' columns: no shells
  CHECK_FALSE(fs::exists(dir / "out" / "shells.csv"));
}

TEST_CASE("a solid that inverts stops the run naming the tetrahedron, exit 3", "[solid][cli]") {
  const TempDir dir("solid_inverted");
  // dt five times the stable step, allowed: the column's highest modes grow until an element turns inside out.
  write_file(dir / "column.toml", column("dt = 2e-3\nallow_unstable_dt = true"));
  const Result r = gfem(dir, "run column.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 3);
  CHECK_THAT(r.err, Contains("tetrahedron"));
  CHECK_THAT(r.err, Contains("is inverted or degenerate"));
  CHECK_THAT(r.err, Contains("signed volume"));
  CHECK(fs::exists(dir / "out" / "checkpoint.gfem"));
  CHECK(fs::exists(dir / "out" / "solids.csv"));
}

namespace {

// A 0.1 x 0.1 x 0.05 m rubber box (2 x 2 x 1 cells of 5 cm) dropped from
// 1 cm onto a 0.2 x 0.2 x 0.1 m one (4 x 4 x 2 cells) pinned at its base,
// off its nodes; mass damping settles it within 0.15 s.
const std::string kBoxOnBox = R"([run]
dt = 1e-4
end_time = 0.15
gravity = [0.0, 0.0, -9.81]
mass_damping = 100.0

[[material]]
name = "rubber"
young = 1e7
poisson = 0.0
density = 1000.0

[[interaction]]
materials = ["rubber", "rubber"]
normal = "hertz"
restitution = 0.5
friction = 0.5

[[solid_mesh]]
name = "base"
shape = "box"
material = "rubber"
corner = [0.0, 0.0, 0.0]
size = [0.2, 0.2, 0.1]
element_size = 0.05

[[solid_mesh.support]]
node_set = "z0"
fix = "pinned"

[[solid_mesh]]
name = "top"
shape = "box"
material = "rubber"
corner = [0.037, 0.061, 0.11]
size = [0.1, 0.1, 0.05]
element_size = 0.05
)";

// Nodes on the surface of a box of nx x ny x nz cells.
std::size_t boundary_nodes(std::size_t nx, std::size_t ny, std::size_t nz) {
  return (nx + 1) * (ny + 1) * (nz + 1) - (nx - 1) * (ny - 1) * (nz - 1);
}

}  // namespace

TEST_CASE("gfem check prints the solids' contact nodes and their penalty's step", "[solid][contact][cli]") {
  const TempDir dir("box_on_box_check");
  write_file(dir / "boxes.toml", kBoxOnBox);
  const Result r = gfem(dir, "check boxes.toml");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(has_line(r.out, fmt::format("contact_nodes: {}", boundary_nodes(4, 4, 2) + boundary_nodes(2, 2, 1))));
  CHECK_THAT(r.out, Contains("contact_penalty_step_s: "));
}

TEST_CASE("a box dropped on another through gfem run comes to rest on it", "[solid][contact][cli]") {
  const TempDir dir("box_on_box_run");
  write_file(dir / "boxes.toml", kBoxOnBox);
  const Result r = gfem(dir, "run boxes.toml --out out --threads 2");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const auto rows = lines_of(read_file(dir / "out" / "solids.csv"));
  constexpr std::size_t kBase = 4 * 4 * 2 * 6, kTop = 2 * 2 * 1 * 6;
  REQUIRE(rows.size() == 1 + kBase + kTop);
  // Falling freely for 0.15 s it would have dropped g t^2 / 2 = 11 cm, far
  // through the base; resting on the base's top (z = 0.1 m) its one layer of
  // elements has its centroids between 0.1 m and 0.1 m + its height 0.05 m.
  for (std::size_t e = kBase; e < kBase + kTop; ++e) {
    const auto fields = fields_of(rows[1 + e]);
    CAPTURE(e, fields[3]);
    CHECK(fields[3] > 0.1);
    CHECK(fields[3] < 0.15);
  }
}
