// The gfem program on scenarios with solids: what `gfem check` prints, what
// a run writes, and how a failed run names its tetrahedron.
#include <catch2/catch.hpp>

#include <algorithm>

#include "scenario_texts.hpp"
#include "program_support.hpp"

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
