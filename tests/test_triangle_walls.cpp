// Rigid walls of a generated shape's flat faces (facets = "triangles") and
// their STL export: each face is one quad cut into two triangles, in the
// order the generators document; scenarios/hopper_rigid.toml's walls are
// the LIGGGHTS peer's triangles; STL written by gfem reads back as the
// same facets. Expected geometry comes from the shapes' closed-form
// corners, never from a file.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "support/input.hpp"
#include "support/program.hpp"
#include "scenarios/mesh_import.hpp"
#include "scenarios/triangle_walls.hpp"
#include "scenarios/wall_stl.hpp"
#include "support/scenarios.hpp"
#include "support/paths.hpp"

namespace {

using gfem::TriangleMesh;
using gfem::Vec3;
using Triangle = std::array<Vec3, 3>;
using namespace gfem::test::input;
using namespace gfem_test;

std::vector<Triangle> corners_of(const TriangleMesh& m) {
  std::vector<Triangle> out;
  for (const auto& t : m.triangles) out.push_back({m.points[t[0]], m.points[t[1]], m.points[t[2]]});
  return out;
}

// The faces (a, b, c, d) as the two triangles (a, b, c), (a, c, d) each.
std::vector<Triangle> cut(const std::vector<std::array<Vec3, 4>>& faces) {
  std::vector<Triangle> out;
  for (const auto& f : faces) {
    out.push_back({f[0], f[1], f[2]});
    out.push_back({f[0], f[2], f[3]});
  }
  return out;
}

// A square ring of corners of side `width` at height z about the z axis
// through (cx, cy), counter-clockwise from (-, -).
std::array<Vec3, 4> ring(double cx, double cy, double z, double width) {
  const double h = width / 2;
  return {Vec3(cx - h, cy - h, z), Vec3(cx + h, cy - h, z), Vec3(cx + h, cy + h, z), Vec3(cx - h, cy + h, z)};
}

std::vector<std::array<Vec3, 4>> sides(const std::array<Vec3, 4>& lower, const std::array<Vec3, 4>& upper) {
  std::vector<std::array<Vec3, 4>> faces;
  for (int i = 0; i < 4; ++i) faces.push_back({lower[i], lower[(i + 1) % 4], upper[(i + 1) % 4], upper[i]});
  return faces;
}

void require_same_triangles(const std::vector<Triangle>& got, const std::vector<Triangle>& expected, double tolerance) {
  REQUIRE(got.size() == expected.size());
  for (std::size_t t = 0; t < got.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      INFO("triangle " << t << " corner " << k << ": " << got[t][k].transpose() << " expected "
                       << expected[t][k].transpose());
      CHECK((got[t][k] - expected[t][k]).lpNorm<Eigen::Infinity>() <= tolerance);
    }
}

double area(const std::vector<Triangle>& triangles) {
  double sum = 0.0;
  for (const auto& t : triangles) sum += 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
  return sum;
}

// How many triangles use each edge (by point indices, lower first).
std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_use(const TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> use;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      ++use[{std::min(a, b), std::max(a, b)}];
    }
  return use;
}

int edges_used(const TriangleMesh& m, int times) {
  int n = 0;
  for (const auto& [edge, count] : edge_use(m)) n += count == times;
  return n;
}

}  // namespace

TEST_CASE("a triangulated hopper is its four trapezoids, each two triangles sharing the frustum's 8 corners",
          "[scenario][mesh]") {
  const double cx = 0.1, cy = -0.2, z0 = 0.55, top = 0.966, outlet = 0.1, height = 0.25;
  const TriangleMesh m = gfem::triangulated_hopper(Vec3(cx, cy, z0), top, outlet, height);
  CHECK(m.points.size() == 8);
  require_same_triangles(corners_of(m), cut(sides(ring(cx, cy, z0, outlet), ring(cx, cy, z0 + height, top))), 1e-15);
  // Four trapezoids of parallel sides top and outlet, slant height apart.
  const double slant = std::hypot(height, (top - outlet) / 2);
  CHECK(area(corners_of(m)) == Approx(4 * (top + outlet) / 2 * slant).epsilon(1e-13));
  // Conforming, open at both ends: the 4 + 4 rim edges are used once, the 4
  // corner edges and the 4 diagonals twice.
  CHECK(edges_used(m, 1) == 8);
  CHECK(edges_used(m, 2) == 8);
}

TEST_CASE("a triangulated open box is its floor and four walls, two triangles each", "[scenario][mesh]") {
  const double wx = 0.48, wy = 0.3, height = 0.5;
  const TriangleMesh m = gfem::triangulated_open_box(Vec3(0.0, 0.0, 0.1), wx, wy, height);
  CHECK(m.points.size() == 8);
  auto rect = [&](double z) {
    return std::array<Vec3, 4>{Vec3(-wx / 2, -wy / 2, z), Vec3(wx / 2, -wy / 2, z), Vec3(wx / 2, wy / 2, z),
                               Vec3(-wx / 2, wy / 2, z)};
  };
  std::vector<std::array<Vec3, 4>> faces{rect(0.1)};
  for (const auto& f : sides(rect(0.1), rect(0.1 + height))) faces.push_back(f);
  require_same_triangles(corners_of(m), cut(faces), 1e-15);
  CHECK(area(corners_of(m)) == Approx(wx * wy + 2 * (wx + wy) * height).epsilon(1e-13));
  CHECK(edges_used(m, 1) == 4);  // the open top's rim
}

TEST_CASE("a triangulated plate is its parallelogram in two triangles", "[scenario][mesh]") {
  const Vec3 corner(1.0, 2.0, 3.0), a(0.4, 0.1, 0.0), b(0.0, 0.2, 0.3);
  const TriangleMesh m = gfem::triangulated_plate(corner, a, b);
  require_same_triangles(corners_of(m), cut({{corner, corner + a, corner + a + b, corner + b}}), 1e-15);
  CHECK(area(corners_of(m)) == Approx(a.cross(b).norm()).epsilon(1e-13));
  CHECK_THROWS_AS(gfem::triangulated_plate(corner, a, 2.0 * a), std::invalid_argument);
}

TEST_CASE("scenarios/hopper_rigid.toml's walls are the LIGGGHTS peer's 18 triangles", "[scenario][mesh]") {
  // The peer's walls (bench/peers/hopper.in): a hopper of 966 mm square top,
  // 100 mm outlet at z = 0.55 m, 250 mm tall; a bin 480 x 480 x 500 mm on
  // z = 0; each face (lower i, lower i + 1, upper i + 1, upper i) cut along
  // its diagonal from lower i, the bin's floor first.
  const gfem::Scenario s = gfem::load_scenario(fs::path(gfem_test::gfem_source_dir()) / "scenarios" / "hopper_rigid.toml");
  REQUIRE(s.walls.size() == 2);
  const auto hopper = corners_of(gfem::wall_triangles(s.model, s.walls[0]));
  const auto bin = corners_of(gfem::wall_triangles(s.model, s.walls[1]));
  require_same_triangles(hopper, cut(sides(ring(0, 0, 0.55, 0.1), ring(0, 0, 0.55 + 0.25, 0.966))), 1e-15);
  std::vector<std::array<Vec3, 4>> bin_faces{ring(0, 0, 0.0, 0.48)};
  for (const auto& f : sides(ring(0, 0, 0.0, 0.48), ring(0, 0, 0.5, 0.48))) bin_faces.push_back(f);
  require_same_triangles(bin, cut(bin_faces), 1e-15);
  for (const auto& w : s.walls) {
    CHECK(w.rigid);
    CHECK(w.element_count == 0);
    for (std::uint32_t v = w.first_node; v < w.first_node + w.node_count; ++v)
      CHECK(s.model.nodes.fixed[v] == gfem::kAllDofsFixed);
  }
}

namespace {

const std::string kTriangleBin = R"([run]
dt = 1e-6
end_time = 1e-4
)" + gfem::test::kOreAndSteelToml + R"(
[[sphere]]
material = "ore"
radius = 0.01
position = [0.0, 0.0, 0.1]

[[shell_mesh]]
name = "bin"
shape = "open_box"
facets = "triangles"
rigid = true
material = "steel"
thickness = 0.004
floor_centre = [0.0, 0.0, 0.0]
width_x = 0.4
width_y = 0.4
height = 0.3
)";

}  // namespace

TEST_CASE("facets = \"triangles\" makes a rigid wall of the shape's faces, carrying the plate's mass",
          "[scenario][mesh][input]") {
  const gfem::Scenario s = accepted(kTriangleBin);
  REQUIRE(s.walls.size() == 1);
  const gfem::WallSource& w = s.walls[0];
  CHECK(w.facet_count == 10);
  CHECK(w.node_count == 8);
  CHECK(w.element_count == 0);
  double mass = 0.0;
  for (std::uint32_t f = w.first_facet; f < w.first_facet + w.facet_count; ++f) CHECK(s.model.facets.is_triangle(f));
  for (std::uint32_t v = w.first_node; v < w.first_node + w.node_count; ++v) mass += s.model.nodes.mass[v];
  CHECK(mass == Approx(7860.0 * 0.004 * (0.4 * 0.4 + 4 * 0.4 * 0.3)).epsilon(1e-12));
}

TEST_CASE("triangle facets are refused on a deformable wall, with an element size, or misnamed", "[scenario][input]") {
  struct Case {
    std::string from, to, needle, inner;
    std::vector<std::string> words;
  };
  const Case c = GENERATE(values<Case>({
      {"rigid = true", "rigid = false", "facets = \"triangles\"", "\"triangles\"", {"rigid = true"}},
      {"height = 0.3", "height = 0.3\nelement_size = 0.1", "element_size = 0.1", "0.1", {"does not apply"}},
      {"facets = \"triangles\"", "facets = \"hexagons\"", "facets = \"hexagons\"", "\"hexagons\"",
       {"unknown facets 'hexagons'", "triangles"}},
  }));
  CAPTURE(c.to);
  const std::string toml = with(kTriangleBin, c.from, c.to);
  require_refused(toml, spot_of(toml, c.needle, c.inner), c.words);
}

TEST_CASE("a load on a wall of rigid triangles is refused, not ignored", "[scenario][input][reliability]") {
  // Before: the triangle path read supports but never the loads, so a point
  // force on an STL wall was accepted and silently dropped.
  const TempDir dir("triangle_wall_load");
  write_file(dir / "floor.stl", gfem::stl_text("floor", gfem::triangulated_plate(Vec3(-0.2, -0.2, 0.0),
                                                                                 Vec3(0.4, 0.0, 0.0),
                                                                                 Vec3(0.0, 0.4, 0.0))));
  const std::string load = "[[shell_mesh.load]]\npoint = [0.0, 0.0, 0.3]\nforce = [0.0, 0.0, -1.0]\n";
  const std::string stl = R"([run]
dt = 1e-6
end_time = 1e-4
)" + gfem::test::kOreAndSteelToml + fmt::format(R"(
[[sphere]]
material = "ore"
radius = 0.01
position = [0.0, 0.0, 0.1]

[[shell_mesh]]
name = "floor"
shape = "file"
file = "{}"
rigid = true
material = "steel"
thickness = 0.004
)", (dir / "floor.stl").string()) + load;
  const std::string generated = kTriangleBin + load;
  const std::string toml = GENERATE_COPY(stl, generated);
  require_refused(toml, spot_of(toml, "[[shell_mesh.load]]"), {"takes no loads"}, Column::ignore);
}

TEST_CASE("a plate whose edges are parallel is refused at edge_b, as bad input", "[scenario][input][reliability]") {
  // Before: the generator's std::invalid_argument left the parser, and gfem
  // said "gfem: error: ..." with exit 1, naming neither file nor line.
  const std::string toml = with(with(kTriangleBin, "shape = \"open_box\"", "shape = \"plate\""),
                                "floor_centre = [0.0, 0.0, 0.0]\nwidth_x = 0.4\nwidth_y = 0.4\nheight = 0.3",
                                "corner = [0.0, 0.0, 0.0]\nedge_a = [0.4, 0.0, 0.0]\nedge_b = [0.8, 0.0, 0.0]");
  const std::string quads = with(with(toml, "facets = \"triangles\"\n", ""), "rigid = true", "element_size = 0.1");
  const std::string text = GENERATE_COPY(toml, quads);
  require_refused(text, spot_of(text, "edge_b = [0.8", "[0.8"), {"parallel"});
}

TEST_CASE("STL that gfem writes reads back as the same triangles, to single precision", "[scenario][mesh]") {
  const TempDir dir("stl_round_trip");
  const TriangleMesh m = gfem::triangulated_hopper(Vec3(0.0, 0.0, 0.55), 0.966, 0.1, 0.25);
  write_file(dir / "hopper.stl", gfem::stl_text("hopper", m));
  const TriangleMesh back = gfem::read_triangle_mesh(dir / "hopper.stl");
  CHECK(back.points.size() == m.points.size());
  // VTK's STL reader keeps floats: 0.8 m is known to about 6e-8 m.
  require_same_triangles(corners_of(back), corners_of(m), 1e-7);
}

TEST_CASE("gfem mesh writes every wall as NAME.stl and replaces none unasked", "[cli][mesh]") {
  const TempDir dir("mesh_command");
  write_file(dir / "bin.toml", kTriangleBin);
  const Result r = gfem_test::gfem(dir, "mesh bin.toml --out stl");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("10 triangles"));
  const TriangleMesh back = gfem::read_triangle_mesh(dir / "stl" / "bin.stl");
  CHECK(back.triangles.size() == 10);
  CHECK(back.points.size() == 8);

  write_file(dir / "stl" / "bin.stl", "mine\n");
  const Result again = gfem_test::gfem(dir, "mesh bin.toml --out stl");
  CHECK(again.status == 1);
  CHECK_THAT(again.err, Contains("bin.stl") && Contains("--force"));
  CHECK(read_file(dir / "stl" / "bin.stl") == "mine\n");
  CHECK(gfem_test::gfem(dir, "mesh bin.toml --out stl --force").status == 0);
  CHECK(gfem::read_triangle_mesh(dir / "stl" / "bin.stl").triangles.size() == 10);
}

TEST_CASE("gfem mesh refuses a scenario without walls with exit 2, naming the file", "[cli][mesh]") {
  const TempDir dir("mesh_no_walls");
  write_file(dir / "ball.toml", "[run]\ndt = 1e-6\nend_time = 1e-4\n" + gfem::test::kOreAndSteelToml +
                                    "[[sphere]]\nmaterial = \"ore\"\nradius = 0.01\nposition = [0.0, 0.0, 0.1]\n");
  const Result r = gfem_test::gfem(dir, "mesh ball.toml --out stl");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("ball.toml") && Contains("no [[shell_mesh]]"));
  CHECK_FALSE(fs::exists(dir / "stl"));
}
