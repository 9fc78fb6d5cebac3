// Walls read from mesh files: quads from VTK files, triangles from STL, and
// [[shell_mesh]] shape = "file" that turns them into nodes and facets. The
// files are written by each test into a folder of its own.
#include <catch2/catch.hpp>

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "support/input.hpp"
#include "scenarios/mesh_import.hpp"
#include "support/scenarios.hpp"

namespace {

using namespace gfem::test::input;
namespace fs = std::filesystem;

// A fresh folder under the system's temporary one, removed at the end of the
// test. The name carries the process id, so that parallel ctest runs of the
// suite do not share one.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(fs::temp_directory_path() / fmt::format("gfem_import_{}_{}", name, ::getpid())) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

struct Cell {
  int vtk_type;  // 9: VTK_QUAD, 5: VTK_TRIANGLE, 3: VTK_LINE
  std::vector<int> points;
};

// A VTK XML unstructured grid in ASCII, written by hand as the format
// describes it (points, then connectivity, offsets and types).
std::string vtu(const std::vector<gfem::Vec3>& points, const std::vector<Cell>& cells) {
  std::string xyz, connectivity, offsets, types;
  for (const gfem::Vec3& p : points) xyz += fmt::format("{} {} {}\n", p.x(), p.y(), p.z());
  int end = 0;
  for (const Cell& c : cells) {
    for (const int p : c.points) connectivity += fmt::format("{} ", p);
    end += static_cast<int>(c.points.size());
    offsets += fmt::format("{} ", end);
    types += fmt::format("{} ", c.vtk_type);
  }
  return fmt::format(R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
  <UnstructuredGrid>
    <Piece NumberOfPoints="{}" NumberOfCells="{}">
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">
{}        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">{}</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">{}</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">{}</DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)",
                     points.size(), cells.size(), xyz, connectivity, offsets, types);
}

// The unit square [0, 1]^2 at z = 0 in 2 x 2 quads, counter-clockwise seen
// from +z; point i + 3 j is at (i / 2, j / 2).
std::vector<gfem::Vec3> square_points() {
  std::vector<gfem::Vec3> p;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) p.emplace_back(0.5 * i, 0.5 * j, 0.0);
  return p;
}
std::vector<Cell> square_quads() {
  std::vector<Cell> cells;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int a = i + 3 * j;
      cells.push_back({9, {a, a + 1, a + 4, a + 3}});
    }
  return cells;
}

using Triangle = std::array<gfem::Vec3, 3>;

std::string ascii_stl(const std::vector<Triangle>& triangles) {
  std::string text = "solid test\n";
  for (const Triangle& t : triangles) {
    const gfem::Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    text += fmt::format("  facet normal {} {} {}\n    outer loop\n", n.x(), n.y(), n.z());
    for (const gfem::Vec3& v : t) text += fmt::format("      vertex {} {} {}\n", v.x(), v.y(), v.z());
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid test\n";
}

// Binary STL: an 80-byte header, a little-endian triangle count, then per
// triangle 12 floats (normal, three corners) and a 2-byte attribute.
std::string binary_stl(const std::vector<Triangle>& triangles) {
  std::string bytes(80, ' ');
  auto put = [&](const void* data, std::size_t size) { bytes.append(static_cast<const char*>(data), size); };
  const auto count = static_cast<std::uint32_t>(triangles.size());
  put(&count, 4);
  for (const Triangle& t : triangles) {
    const gfem::Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    for (const gfem::Vec3& v : {n, t[0], t[1], t[2]})
      for (int k = 0; k < 3; ++k) {
        const auto f = static_cast<float>(v[k]);
        put(&f, 4);
      }
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return bytes;
}

// The square [x0, x0 + w] x [y0, y0 + w] at height z as two triangles, both
// counter-clockwise seen from +z, sharing the diagonal.
std::vector<Triangle> square_triangles(double x0, double y0, double w, double z) {
  const gfem::Vec3 a(x0, y0, z), b(x0 + w, y0, z), c(x0 + w, y0 + w, z), d(x0, y0 + w, z);
  return {{a, b, c}, {a, c, d}};
}

// The unit cube's surface: two triangles per face, outward normals.
std::vector<Triangle> cube_triangles() {
  std::vector<Triangle> out;
  auto face = [&](const gfem::Vec3& origin, const gfem::Vec3& u, const gfem::Vec3& v) {
    out.push_back({origin, origin + u, origin + u + v});
    out.push_back({origin, origin + u + v, origin + v});
  };
  const gfem::Vec3 x = gfem::Vec3::UnitX(), y = gfem::Vec3::UnitY(), z = gfem::Vec3::UnitZ(), o = gfem::Vec3::Zero();
  face(o, y, x);      // z = 0, normal -z
  face(z, x, y);      // z = 1, normal +z
  face(o, x, z);      // y = 0, normal -y
  face(y, z, x);      // y = 1, normal +y
  face(o, z, y);      // x = 0, normal -x
  face(x, y, z);      // x = 1, normal +x
  return out;
}

double total_area(const gfem::ShellMesh& mesh) {
  double area = 0.0;
  for (const auto& q : mesh.quads)
    area += 0.5 * (mesh.points[q[2]] - mesh.points[q[0]]).cross(mesh.points[q[3]] - mesh.points[q[1]]).norm();
  return area;
}

// Ore spheres, a steel wall; `walls` is appended (the [[shell_mesh]] or
// [[plane]] under test). A sphere (r 10 mm) thrown at the floor z = 0 with
// a sideways speed and spin, so that it slides and rolls across the
// diagonal that two floor triangles share.
std::string sphere_and(const std::string& walls) {
  return R"([run]
dt = 2e-6
end_time = 0.03
gravity = [0.0, 0.0, -9.81]
)" + gfem::test::kOreAndSteelToml + R"(
[[sphere]]
material = "ore"
radius = 0.01
position = [-0.0374, -0.0251, 0.0102]
velocity = [2.0, 1.0, -1.0]
spin = [0.0, 0.0, 30.0]
)" + walls;
}

std::string file_wall(const fs::path& file, const std::string& extra) {
  return fmt::format(R"(
[[shell_mesh]]
name = "imported"
shape = "file"
material = "steel"
thickness = 0.004
file = "{}"
{})",
                     file.string(), extra);
}

}  // namespace

TEST_CASE("a .vtu unit square of 2 x 2 quads imports with its points, quads and area", "[import]") {
  const TempFolder folder("vtu_square");
  const fs::path file = folder.write("square.vtu", vtu(square_points(), square_quads()));
  const gfem::ShellMesh mesh = gfem::read_quad_mesh(file);
  REQUIRE(mesh.points.size() == 9);
  for (std::size_t i = 0; i < 9; ++i) CHECK(mesh.points[i] == square_points()[i]);  // kept, in the file's order
  REQUIRE(mesh.quads.size() == 4);
  CHECK(mesh.quads[0] == std::array<std::uint32_t, 4>{0, 1, 4, 3});
  CHECK(mesh.quads[3] == std::array<std::uint32_t, 4>{4, 5, 8, 7});
  CHECK(total_area(mesh) == Approx(1.0).epsilon(1e-15));
  CHECK(mesh.node_sets.empty());
}

TEST_CASE("a legacy .vtk polydata of quads imports as the .vtu does", "[import]") {
  const TempFolder folder("vtk_square");
  std::string text = "# vtk DataFile Version 3.0\nunit square\nASCII\nDATASET POLYDATA\nPOINTS 9 double\n";
  for (const gfem::Vec3& p : square_points()) text += fmt::format("{} {} {}\n", p.x(), p.y(), p.z());
  text += "POLYGONS 4 20\n";
  for (const Cell& c : square_quads())
    text += fmt::format("4 {} {} {} {}\n", c.points[0], c.points[1], c.points[2], c.points[3]);
  const gfem::ShellMesh mesh = gfem::read_quad_mesh(folder.write("square.vtk", text));
  REQUIRE(mesh.points.size() == 9);
  REQUIRE(mesh.quads.size() == 4);
  CHECK(mesh.quads[1] == std::array<std::uint32_t, 4>{1, 2, 5, 4});
  CHECK(total_area(mesh) == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("lines and vertices in a quad file are skipped", "[import]") {
  const TempFolder folder("vtu_lines");
  std::vector<Cell> cells = square_quads();
  cells.push_back({3, {0, 1}});  // VTK_LINE, a boundary edge as meshers write it
  cells.push_back({1, {8}});     // VTK_VERTEX, a corner
  const gfem::ShellMesh mesh = gfem::read_quad_mesh(folder.write("square.vtu", vtu(square_points(), cells)));
  CHECK(mesh.quads.size() == 4);
}

TEST_CASE("a quad file with a triangle, an unused point, a flat or non-convex quad or a NaN is refused, naming it", "[import]") {
  const TempFolder folder("vtu_bad");
  std::vector<Cell> with_triangle = square_quads();
  with_triangle[2] = {5, {3, 4, 7}};
  CHECK_THROWS_WITH(gfem::read_quad_mesh(folder.write("tri.vtu", vtu(square_points(), with_triangle))),
                    Contains("tri.vtu") && Contains("cell 2 is a vtkTriangle") && Contains("quads"));
  std::vector<gfem::Vec3> extra = square_points();
  extra.emplace_back(2.0, 2.0, 0.0);
  CHECK_THROWS_WITH(gfem::read_quad_mesh(folder.write("extra.vtu", vtu(extra, square_quads()))),
                    Contains("point 9 belongs to no quad"));
  std::vector<gfem::Vec3> flat = square_points();
  flat[1] = flat[3] = flat[4] = flat[0];  // quad 0's four corners at one place
  CHECK_THROWS_WITH(gfem::read_quad_mesh(folder.write("flat.vtu", vtu(flat, square_quads()))),
                    Contains("cell 0 (a quad) is degenerate"));
  const std::vector<gfem::Vec3> arrowhead{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.3, 0.3, 0.0}, {0.0, 1.0, 0.0}};
  CHECK_THROWS_WITH(gfem::read_quad_mesh(folder.write("arrow.vtu", vtu(arrowhead, {{9, {0, 1, 2, 3}}}))),
                    Contains("cell 0 (a quad) is not convex"));
  std::vector<gfem::Vec3> nan = square_points();
  nan[5].z() = std::nan("");
  CHECK_THROWS_WITH(gfem::read_quad_mesh(folder.write("nan.vtu", vtu(nan, square_quads()))),
                    Contains("point 5 is not finite"));
}

TEST_CASE("missing, empty and unreadable mesh files are refused with the file named", "[import]") {
  const TempFolder folder("bad_files");
  CHECK_THROWS_WITH(gfem::read_triangle_mesh(folder.path() / "none.stl"), Contains("none.stl: no such file"));
  CHECK_THROWS_WITH(gfem::read_quad_mesh(folder.write("empty.vtu", "")), Contains("empty.vtu: the file is empty"));
  CHECK_THROWS_WITH(gfem::read_quad_mesh(folder.write("junk.vtu", "this is not XML\n")),
                    Contains("junk.vtu: cannot be read"));
  CHECK_THROWS_WITH(gfem::read_quad_mesh(folder.write("junk.vtk", "this is not VTK\n")),
                    Contains("junk.vtk: cannot be read"));
  CHECK_THROWS_WITH(gfem::read_triangle_mesh(folder.write("nothing.stl", "solid empty\nendsolid empty\n")),
                    Contains("nothing.stl: the file holds no triangles"));
}

TEST_CASE("an STL cube's 12 triangles come out with 8 shared points", "[import]") {
  const TempFolder folder("stl_cube");
  const gfem::TriangleMesh mesh = gfem::read_triangle_mesh(folder.write("cube.stl", ascii_stl(cube_triangles())));
  REQUIRE(mesh.triangles.size() == 12);
  REQUIRE(mesh.points.size() == 8);
  // Every corner of the unit cube once, each shared by three triangles or more.
  std::set<std::array<double, 3>> corners;
  for (const gfem::Vec3& p : mesh.points) corners.insert({p.x(), p.y(), p.z()});
  CHECK(corners.size() == 8);
  for (const auto& c : corners)
    for (const double v : c) CHECK((v == 0.0 || v == 1.0));
  std::vector<int> uses(8, 0);
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    for (const std::uint32_t p : t) ++uses[p];
    area += 0.5 * (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]).norm();
  }
  for (const int u : uses) CHECK(u >= 3);
  CHECK(area == Approx(6.0).epsilon(1e-12));
}

TEST_CASE("a binary STL reads as the same ASCII one", "[import]") {
  const TempFolder folder("stl_binary");
  const auto triangles = cube_triangles();
  const gfem::TriangleMesh ascii = gfem::read_triangle_mesh(folder.write("a.stl", ascii_stl(triangles)));
  const gfem::TriangleMesh binary = gfem::read_triangle_mesh(folder.write("b.stl", binary_stl(triangles)));
  CHECK(binary.points == ascii.points);
  CHECK(binary.triangles == ascii.triangles);
}

TEST_CASE("an STL wall becomes fixed nodes carrying the facets' mass, and triangle facets", "[import]") {
  const TempFolder folder("stl_wall");
  // In millimetres, scaled to metres and moved.
  const fs::path file = folder.write("floor.stl", ascii_stl(square_triangles(0.0, 0.0, 200.0, 0.0)));
  const gfem::Scenario s = accepted(
      sphere_and(file_wall(file, "rigid = true\nscale = 0.001\ntranslate = [-0.1, -0.1, -0.002]\n")));
  REQUIRE(s.walls.size() == 1);
  const gfem::WallSource& w = s.walls[0];
  CHECK(w.rigid);
  CHECK(w.node_count == 4);
  CHECK(w.element_count == 0);
  REQUIRE(w.facet_count == 2);
  CHECK(gfem::shell_elements(s.model).size() == 0);
  double mass = 0.0;
  for (std::uint32_t v = w.first_node; v < w.first_node + w.node_count; ++v) {
    CHECK(s.model.nodes.fixed[v] == gfem::kAllDofsFixed);
    CHECK(s.model.nodes.mass[v] > 0.0);
    mass += s.model.nodes.mass[v];
    const gfem::Vec3& x = s.model.nodes.position[v];
    CHECK(std::abs(x.x()) == Approx(0.1));
    CHECK(std::abs(x.y()) == Approx(0.1));
    CHECK(x.z() == Approx(-0.002));
  }
  CHECK(mass == Approx(7860.0 * 0.004 * 0.2 * 0.2).epsilon(1e-12));
  for (std::uint32_t f = w.first_facet; f < w.first_facet + w.facet_count; ++f) {
    CHECK(s.model.facets.is_triangle(f));
    CHECK(s.model.facets.half_thickness[f] == 0.002);
  }
  // The diagonal's two nodes are shared by both triangles.
  int shared = 0;
  for (const std::uint32_t a : s.model.facets.nodes[w.first_facet])
    for (const std::uint32_t b : s.model.facets.nodes[w.first_facet + 1]) shared += a == b && a != gfem::kNoNode;
  CHECK(shared == 2);
}

TEST_CASE("a sphere on a rigid STL floor moves as it does on the plane", "[import][facet]") {
  const TempFolder folder("stl_floor");
  // Two triangles whose upper contact face, half the thickness above the
  // mid-surface, lies at z = 0. STL holds single-precision floats, so every
  // coordinate here is a power of two: -2^-9 + 2^-9 is exactly 0, as the
  // plane is (a mid-surface at -0.002 would be off by 1e-10 m, which shows
  // in the Hertz force at 1e-5).
  const fs::path file = folder.write("floor.stl", ascii_stl(square_triangles(-0.125, -0.125, 0.25, -0.001953125)));
  gfem::Simulation on_plane = gfem::test::simulation_from(gfem::test::scenario_from(sphere_and(R"(
[[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)")));
  std::string stl_toml = sphere_and(file_wall(file, "rigid = true\n"));
  stl_toml = with(stl_toml, "thickness = 0.004", "thickness = 0.00390625");
  gfem::Simulation on_stl = gfem::test::simulation_from(gfem::test::scenario_from(stl_toml));
  REQUIRE(on_stl.model().facets.size() == 2);
  const auto plane = gfem::test::track_sphere(on_plane, 0, 0.03);
  const auto stl = gfem::test::track_sphere(on_stl, 0, 0.03);
  REQUIRE(plane.t.size() == stl.t.size());
  double largest_force = 0.0;
  for (const auto& f : plane.f) largest_force = std::max(largest_force, f.norm());
  REQUIRE(largest_force > 0.0);
  // It crosses the shared diagonal y = x (it starts above it and moves
  // faster in x than in y).
  const gfem::Vec3 start = plane.x.front(), end = plane.x.back();
  REQUIRE(start.y() > start.x());
  REQUIRE(end.y() < end.x());
  const auto worst = gfem::test::largest_difference(stl, plane);
  CAPTURE(largest_force, worst.force, worst.position, worst.spin);
  // A facet's closest point is computed otherwise than a plane's distance:
  // agreement to round-off, as for generated facet floors
  // (test_facet_contact.cpp).
  CHECK(worst.force < 1e-7 * largest_force);
  CHECK(worst.position < 1e-10);
  CHECK(worst.spin < 1e-6);
}

TEST_CASE("a .vtu shell wall is deformable, with supports chosen by box", "[import]") {
  const TempFolder folder("vtu_wall");
  std::vector<gfem::Vec3> points = square_points();
  for (gfem::Vec3& p : points) p = 0.2 * p + gfem::Vec3(-0.1, -0.1, -0.05);
  const fs::path file = folder.write("plate.vtu", vtu(points, square_quads()));
  const gfem::Scenario s = accepted(sphere_and(file_wall(file, R"(
[[shell_mesh.support]]
min = [-1.0, -0.11, -1.0]
max = [1.0, -0.09, 1.0]
fix = "clamped"
)")));
  REQUIRE(s.walls.size() == 1);
  const gfem::WallSource& w = s.walls[0];
  CHECK_FALSE(w.rigid);
  CHECK(w.node_count == 9);
  CHECK(w.element_count == 4);
  CHECK(w.facet_count == 4);
  int clamped = 0;
  for (std::uint32_t v = w.first_node; v < w.first_node + w.node_count; ++v)
    clamped += s.model.nodes.fixed[v] == gfem::kAllDofsFixed;
  CHECK(clamped == 3);  // the edge y = -0.1
  double mass = 0.0;
  for (std::uint32_t v = w.first_node; v < w.first_node + w.node_count; ++v) mass += s.model.nodes.mass[v];
  CHECK(mass == Approx(7860.0 * 0.004 * 0.2 * 0.2).epsilon(1e-12));
}

TEST_CASE("a relative mesh file is found next to the scenario file", "[import]") {
  const TempFolder folder("relative");
  folder.write("floor.stl", ascii_stl(square_triangles(-0.1, -0.1, 0.2, -0.002)));
  const fs::path scenario = folder.write("floor.toml", sphere_and(file_wall("floor.stl", "rigid = true\n")));
  const gfem::Scenario s = gfem::load_scenario(scenario);
  REQUIRE(s.walls.size() == 1);
  CHECK(s.walls[0].facet_count == 2);
}

TEST_CASE("imported walls are refused at the file key: missing file, STL without rigid, a triangle in a .vtu",
          "[import][input]") {
  const TempFolder folder("refusals");
  const fs::path stl = folder.write("floor.stl", ascii_stl(square_triangles(-0.1, -0.1, 0.2, -0.002)));
  std::vector<Cell> cells = square_quads();
  cells[3] = {5, {4, 5, 8}};
  const fs::path tri_vtu = folder.write("tri.vtu", vtu(square_points(), cells));
  struct Case {
    fs::path file;
    std::string extra;
    std::vector<std::string> words;
  };
  const Case c = GENERATE_REF(values<Case>({
      {folder.path() / "missing.stl", "rigid = true\n", {"missing.stl: no such file"}},
      {stl, "", {"floor.stl' is an STL surface", "rigid = true"}},
      {stl, "rigid = false\n", {"rigid = true"}},
      {tri_vtu, "", {"tri.vtu", "cell 3 is a vtkTriangle"}},
      {folder.path() / "floor.obj", "", {"expected a .vtu or .vtk file"}},
  }));
  const std::string toml = sphere_and(file_wall(c.file, c.extra));
  const std::string value = fmt::format("\"{}\"", c.file.string());
  require_refused(toml, spot_of(toml, "file = " + value, value), c.words);
}

TEST_CASE("element_size and node sets do not apply to an imported mesh", "[import][input]") {
  const TempFolder folder("keys");
  const fs::path file = folder.write("plate.vtu", vtu(square_points(), square_quads()));
  const std::string sized = sphere_and(file_wall(file, "element_size = 0.1\n"));
  require_refused(sized, spot_of(sized, "element_size = 0.1", "element_size"), {"unknown key 'element_size'"});
  const std::string named = sphere_and(file_wall(file, "\n[[shell_mesh.support]]\nnode_set = \"rim\"\nfix = \"clamped\"\n"));
  require_refused(named, spot_of(named, "node_set = \"rim\"", "\"rim\""), {"no node set 'rim'", "min and max"});
}

TEST_CASE("an STL triangle with its corners on one line is refused, named", "[import]") {
  const TempFolder folder("stl_flat");
  std::vector<Triangle> triangles = square_triangles(0.0, 0.0, 1.0, 0.0);
  triangles.push_back({gfem::Vec3(0.0, 0.0, 1.0), gfem::Vec3(1.0, 0.0, 1.0), gfem::Vec3(2.0, 0.0, 1.0)});
  CHECK_THROWS_WITH(gfem::read_triangle_mesh(folder.write("flat.stl", ascii_stl(triangles))),
                    Contains("flat.stl: triangle 2 is degenerate"));
}
