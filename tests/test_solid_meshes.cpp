// [[solid_mesh]] beyond the box: Gmsh cylinders and spheres against their
// exact volumes and areas, mesh files (.vtu, .vtk, .msh) read back and
// refused, loads on solids, the initial spin, and the quality warning.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

#include "support/input.hpp"
#include "support/program.hpp"
#include "scenarios/mesh_import.hpp"
#include "scenarios/solid_mesh_file.hpp"
#include "scenarios/solid_shapes.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "support/scenarios.hpp"
#include "support/tet.hpp"

namespace {

using gfem::Vec3;
using gfem::test::input::accepted;
using gfem::test::input::with;
using Catch::Matchers::Contains;
constexpr double kPi = std::numbers::pi;

double mesh_volume(const gfem::SolidMesh& m) {
  double v = 0.0;
  for (const auto& t : m.tets) {
    const auto& x = m.points;
    v += (x[t[1]] - x[t[0]]).dot((x[t[2]] - x[t[0]]).cross(x[t[3]] - x[t[0]])) / 6.0;
  }
  return v;
}

double smallest_volume(const gfem::SolidMesh& m) {
  double smallest = INFINITY;
  for (const auto& t : m.tets) {
    const auto& x = m.points;
    smallest = std::min(smallest, (x[t[1]] - x[t[0]]).dot((x[t[2]] - x[t[0]]).cross(x[t[3]] - x[t[0]])) / 6.0);
  }
  return smallest;
}

// Total area, and the sum of the outward area vectors (zero for a closed surface).
std::pair<double, Vec3> boundary_area(const gfem::SolidMesh& m) {
  double area = 0.0;
  Vec3 vector = Vec3::Zero();
  for (const auto& f : m.boundary) {
    const Vec3 a = 0.5 * (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]);
    area += a.norm();
    vector += a;
  }
  return {area, vector};
}

constexpr double kRadius = 0.1;  // m
constexpr double kLength = 0.2;  // m
constexpr double kCoarse = 0.06, kFine = 0.04;  // m, element sizes: a few hundred tetrahedra

}  // namespace

TEST_CASE("a Gmsh cylinder lies inside pi r^2 L and 2 pi r L + 2 pi r^2 and converges to them", "[solid][mesh]") {
  const double exact_volume = kPi * kRadius * kRadius * kLength;
  const double exact_area = 2.0 * kPi * kRadius * kLength + 2.0 * kPi * kRadius * kRadius;
  std::vector<double> volume_error, area_error;
  for (const double h : {kCoarse, kFine}) {
    const gfem::SolidMesh m = gfem::tetrahedral_cylinder(Vec3::Zero(), Vec3(0, 0, kLength), kRadius, h, 100'000);
    const auto [area, closure] = boundary_area(m);
    CAPTURE(h, m.tets.size(), mesh_volume(m), exact_volume, area, exact_area);
    CHECK(m.tets.size() < 2000);
    CHECK(smallest_volume(m) > 0.0);  // every tetrahedron right-handed
    CHECK(mesh_volume(m) < exact_volume);
    CHECK(area < exact_area);
    CHECK(closure.norm() < 1e-12 * area);
    volume_error.push_back(exact_volume - mesh_volume(m));
    area_error.push_back(exact_area - area);
  }
  // Chords of a circle miss O(h^2) of it: (0.06 / 0.04)^2 = 2.25.
  CAPTURE(volume_error, area_error);
  CHECK(volume_error[1] < volume_error[0] / 1.5);
  CHECK(area_error[1] < area_error[0] / 1.5);
}

TEST_CASE("a Gmsh sphere lies inside 4/3 pi r^3 and 4 pi r^2 and converges to them", "[solid][mesh]") {
  const double exact_volume = 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius;
  const double exact_area = 4.0 * kPi * kRadius * kRadius;
  std::vector<double> volume_error, area_error;
  for (const double h : {kCoarse, kFine}) {
    const gfem::SolidMesh m = gfem::tetrahedral_sphere(Vec3(1, 2, 3), kRadius, h, 100'000);
    const auto [area, closure] = boundary_area(m);
    CAPTURE(h, m.tets.size(), mesh_volume(m), exact_volume, area, exact_area);
    CHECK(m.tets.size() < 2000);
    CHECK(smallest_volume(m) > 0.0);
    CHECK(mesh_volume(m) < exact_volume);
    CHECK(area < exact_area);
    CHECK(closure.norm() < 1e-12 * area);
    volume_error.push_back(exact_volume - mesh_volume(m));
    area_error.push_back(exact_area - area);
  }
  CAPTURE(volume_error, area_error);
  CHECK(volume_error[1] < volume_error[0] / 1.5);
  CHECK(area_error[1] < area_error[0] / 1.5);
}

TEST_CASE("a cylinder's node sets are its two ends and its side; a sphere's its surface", "[solid][mesh]") {
  const Vec3 base(0.5, -0.2, 0.1), axis(0.1, 0.05, 0.15);  // oblique, length 0.187 m
  const gfem::SolidMesh c = gfem::tetrahedral_cylinder(base, axis, kRadius, kCoarse, 100'000);
  const Vec3 along = axis.normalized();
  for (const char* name : {"bottom", "top", "side"}) REQUIRE(c.node_sets.contains(name));
  for (const std::uint32_t p : c.node_sets.at("bottom")) CHECK(std::abs((c.points[p] - base).dot(along)) < 1e-12);
  for (const std::uint32_t p : c.node_sets.at("top"))
    CHECK(std::abs((c.points[p] - base).dot(along) - axis.norm()) < 1e-12);
  for (const std::uint32_t p : c.node_sets.at("side")) {
    const Vec3 r = c.points[p] - base;
    CHECK(std::abs((r - r.dot(along) * along).norm() - kRadius) < 1e-12);
  }
  // Every boundary node is on one of them.
  std::set<std::uint32_t> on_sets;
  for (const auto& [name, set] : c.node_sets) on_sets.insert(set.begin(), set.end());
  for (const auto& f : c.boundary)
    for (const std::uint32_t p : f) CHECK(on_sets.contains(p));
  const gfem::SolidMesh s = gfem::tetrahedral_sphere(base, kRadius, kCoarse, 100'000);
  REQUIRE(s.node_sets.contains("surface"));
  for (const std::uint32_t p : s.node_sets.at("surface")) CHECK(std::abs((s.points[p] - base).norm() - kRadius) < 1e-12);
  std::set<std::uint32_t> boundary_points;
  for (const auto& f : s.boundary) boundary_points.insert(f.begin(), f.end());
  CHECK(boundary_points.size() == s.node_sets.at("surface").size());
}

TEST_CASE("the same cylinder and sphere input gives the same mesh, bit for bit", "[solid][mesh]") {
  const Vec3 base(0.5, -0.2, 0.1), axis(0.1, 0.05, 0.15);
  const auto same = [](const gfem::SolidMesh& a, const gfem::SolidMesh& b) {
    return a.points == b.points && a.tets == b.tets && a.boundary == b.boundary && a.node_sets == b.node_sets;
  };
  CHECK(same(gfem::tetrahedral_cylinder(base, axis, kRadius, kCoarse, 100'000),
             gfem::tetrahedral_cylinder(base, axis, kRadius, kCoarse, 100'000)));
  CHECK(same(gfem::tetrahedral_sphere(base, kRadius, kCoarse, 100'000),
             gfem::tetrahedral_sphere(base, kRadius, kCoarse, 100'000)));
}

namespace {

// One rubber solid and nothing else: gravity off, mass damping for the
// settling cases. The [[solid_mesh]] table is appended by each case.
const std::string kRubber = R"([run]
dt = 5e-5
end_time = 0.06
gravity = [0.0, 0.0, 0.0]
mass_damping = 800.0

[[material]]
name = "rubber"
young = 1e7
poisson = 0.3
density = 1000.0

# Two rubber solids touch each other through their boundary nodes.
[[interaction]]
materials = ["rubber", "rubber"]
normal = "hertz"
restitution = 0.5
friction = 0.5
)";

const std::string kCylinder = R"(
[[solid_mesh]]
name = "roller"
shape = "cylinder"
material = "rubber"
base = [0.0, 0.0, 0.0]
axis = [0.0, 0.0, 0.2]
radius = 0.1
element_size = 0.06
)";

}  // namespace

TEST_CASE("[[solid_mesh]] cylinder and sphere become right-handed tetrahedra with their facets", "[solid][input]") {
  const std::string sphere = R"(
[[solid_mesh]]
name = "ball"
shape = "sphere"
material = "rubber"
centre = [0.0, 0.0, 0.5]
radius = 0.1
element_size = 0.06
)";
  const gfem::Scenario s = accepted(kRubber + kCylinder + sphere);
  REQUIRE(s.walls.size() == 2);
  const auto& tets = gfem::solid_elements(s.model);
  for (const gfem::WallSource& w : s.walls) {
    CAPTURE(w.name);
    CHECK(w.element_count > 100);
    CHECK(w.facet_count > 50);
    for (std::uint32_t e = w.first_element; e < w.first_element + w.element_count; ++e)
      CHECK(tets.reference[e].volume > 0.0);
  }
}

TEST_CASE("a mesh written to .vtu, .vtk and .msh reads back as the same points and tetrahedra", "[solid][mesh]") {
  const gfem_test::TempDir dir("solid_round_trip");
  const gfem::SolidMesh box = gfem::tetrahedral_box(Vec3(0.1, 0.2, 0.3), Vec3(0.3, 0.2, 0.1), 0.1, 1000);
  const std::string name = GENERATE("mesh.vtu", "mesh.vtk", "mesh.msh");
  if (name.ends_with(".vtu")) gfem::test::write_vtu_tetrahedra(dir / name, box.points, box.tets);
  if (name.ends_with(".vtk")) gfem::test::write_vtk_tetrahedra(dir / name, box.points, box.tets);
  if (name.ends_with(".msh")) gfem::test::write_msh_tetrahedra(dir / name, box.points, box.tets);
  CAPTURE(name);
  const gfem::SolidMesh read = gfem::read_solid_mesh_file(dir / name);
  CHECK(read.points == box.points);
  CHECK(read.tets == box.tets);
  CHECK(read.boundary == box.boundary);
}

namespace {

// One unit cube cut in the six Freudenthal tetrahedra.
gfem::SolidMesh unit_cube() { return gfem::tetrahedral_box(Vec3::Zero(), Vec3(1, 1, 1), 1.0, 100); }

struct BadMesh {
  std::string what;
  std::string file;                  // name, its extension the format
  std::vector<std::string> words;    // the message must hold them
};

// Writes the cube broken as `what` says.
void write_broken(const gfem_test::TempDir& dir, const BadMesh& bad) {
  gfem::SolidMesh m = unit_cube();
  std::vector<int> types;
  const bool msh = bad.file.ends_with(".msh");
  if (bad.what == "inverted") std::swap(m.tets[3][1], m.tets[3][2]);
  if (bad.what == "flat") m.tets[2] = {m.tets[2][0], m.tets[2][1], m.tets[2][1], m.tets[2][3]};
  if (bad.what == "zero volume") {  // four corners of one face of the cube
    m.points.push_back(Vec3(0.5, 0.5, 0.0));
    m.tets.push_back({0, 1, static_cast<std::uint32_t>(m.points.size() - 1), 3});
  }
  if (bad.what == "unused point") m.points.push_back(Vec3(2, 2, 2));
  if (bad.what == "unsupported") types = {10, 12};  // cell 1 a hexahedron (VTK type 12) of four points
  if (bad.what == "garbled") {
    gfem_test::write_file(dir / bad.file, msh ? "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 x\n" : "<VTKFile nonsense");
    return;
  }
  if (bad.what == "not finite") {
    gfem_test::write_file(dir / bad.file, "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                                           "POINTS 4 double\n0 0 0\n1 0 0\n0 1 nan\n0 0 1\n"
                                           "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n");
    return;
  }
  if (msh) {
    gfem::test::write_msh_tetrahedra(dir / bad.file, m.points, m.tets);
    // Gmsh's reader drops nodes no element names: the unused node is one
    // that only a boundary triangle (type 2) names. A prism (type 6).
    std::string text = gfem_test::read_file(dir / bad.file);
    const std::string extra = bad.what == "unused point" ? "99 2 2 1 1 1 2 9\n"
                              : bad.what == "unsupported" ? "99 6 2 1 1 1 2 3 5 6 7\n"
                                                          : "";
    if (!extra.empty()) {
      text = with(text, fmt::format("$Elements\n{}\n", m.tets.size()), fmt::format("$Elements\n{}\n", m.tets.size() + 1));
      text = with(text, "$EndElements", extra + "$EndElements");
    }
    gfem_test::write_file(dir / bad.file, text);
  } else {
    gfem::test::write_vtu_tetrahedra(dir / bad.file, m.points, m.tets, types);
  }
}

}  // namespace

TEST_CASE("a solid mesh file is refused, naming the file, the cell and why", "[solid][mesh][input]") {
  const BadMesh bad = GENERATE(values<BadMesh>({
      {"inverted", "bad.vtu", {"bad.vtu", "cell 3", "inverted", "negative"}},
      {"inverted", "bad.msh", {"bad.msh", "element 4", "inverted"}},
      {"flat", "bad.vtu", {"bad.vtu", "cell 2", "twice"}},
      {"zero volume", "bad.vtu", {"bad.vtu", "cell 6", "no volume"}},
      {"zero volume", "bad.msh", {"bad.msh", "element 7", "no volume"}},
      {"unused point", "bad.vtu", {"bad.vtu", "point 8", "belongs to no tetrahedron"}},
      {"unused point", "bad.msh", {"bad.msh", "node 9", "belongs to no tetrahedron"}},
      {"unsupported", "bad.vtu", {"bad.vtu", "cell 1", "Hexahedron", "VTK_TETRA"}},
      {"unsupported", "bad.msh", {"bad.msh", "element 99", "Prism", "type 6", "tetrahedra (type 4) only"}},
      {"not finite", "bad.vtk", {"bad.vtk", "point 2", "not finite"}},
      {"garbled", "bad.vtu", {"bad.vtu", "cannot be read"}},
      {"garbled", "bad.msh", {"bad.msh", "cannot be read", "Gmsh"}},
      {"missing", "none.vtu", {"none.vtu", "no such file"}},
  }));
  CAPTURE(bad.what, bad.file);
  const gfem_test::TempDir dir("solid_refusals");
  if (bad.what != "missing") write_broken(dir, bad);
  const std::string toml = kRubber + fmt::format(R"(
[[solid_mesh]]
name = "part"
shape = "file"
material = "rubber"
file = "{}"
)", bad.file);
  gfem_test::write_file(dir / "bad.toml", toml);
  try {
    gfem::load_scenario(dir / "bad.toml");
    FAIL("accepted");
  } catch (const gfem::ScenarioError& e) {
    INFO(e.what());
    CHECK(e.where().line == 1 + static_cast<int>(std::count(toml.begin(), toml.begin() + toml.find("file = "), '\n')));
    for (const std::string& w : bad.words) CHECK_THAT(e.message(), Contains(w));
  }
}

TEST_CASE("gfem check refuses an inverted solid mesh with exit 2", "[solid][mesh][cli]") {
  const gfem_test::TempDir dir("solid_check_inverted");
  write_broken(dir, {"inverted", "part.vtu", {}});
  gfem_test::write_file(dir / "s.toml", kRubber + R"(
[[solid_mesh]]
name = "part"
shape = "file"
material = "rubber"
file = "part.vtu"
)");
  const auto r = gfem_test::gfem(dir, "check " + gfem_test::quoted(dir / "s.toml"));
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("part.vtu") && Contains("cell 3") && Contains("inverted"));
}

TEST_CASE("a .msh file's named physical groups become node sets", "[solid][mesh]") {
  const gfem_test::TempDir dir("solid_msh_groups");
  const gfem::SolidMesh box = gfem::tetrahedral_box(Vec3::Zero(), Vec3(0.2, 0.2, 0.2), 0.1, 1000);
  gfem::test::write_msh_tetrahedra(dir / "box.msh", box.points, box.tets);
  // The base's boundary triangles as elements of physical group 2, "base".
  std::string text = gfem_test::read_file(dir / "box.msh");
  std::string triangles;
  std::size_t count = 0;
  for (const auto& f : box.boundary)
    if (box.points[f[0]].z() == 0.0 && box.points[f[1]].z() == 0.0 && box.points[f[2]].z() == 0.0)
      triangles += fmt::format("{} 2 2 2 2 {} {} {}\n", 1000 + ++count, f[0] + 1, f[1] + 1, f[2] + 1);
  REQUIRE(count == 8);  // 2 x 2 cells, two triangles each
  text = with(text, fmt::format("$Elements\n{}\n", box.tets.size()), fmt::format("$Elements\n{}\n", box.tets.size() + count));
  text = with(text, "$EndElements", triangles + "$EndElements");
  text = with(text, "$Nodes", "$PhysicalNames\n2\n3 1 \"body\"\n2 2 \"base\"\n$EndPhysicalNames\n$Nodes");
  gfem_test::write_file(dir / "box.msh", text);
  const gfem::SolidMesh read = gfem::read_solid_mesh_file(dir / "box.msh");
  REQUIRE(read.node_sets.contains("base"));
  REQUIRE(read.node_sets.contains("body"));
  CHECK(read.node_sets.at("base") == box.node_sets.at("z0"));
  CHECK(read.node_sets.at("body").size() == box.points.size());
}

TEST_CASE("a mistyped cylinder or sphere or solid load is refused at its key", "[solid][input]") {
  struct Case {
    std::string from, to, at;  // the change, and where the refusal points
    std::vector<std::string> words;
  };
  const Case c = GENERATE(values<Case>({
      {"axis = [0.0, 0.0, 0.2]", "axis = [0.0, 0.0, 0.0]", "axis = [0.0, 0.0, 0.0]", {"axis", "length > 0"}},
      {"radius = 0.1", "radius = 0.0", "radius = 0.0", {"radius"}},
      {"element_size = 0.06", "element_size = 0.0001", "element_size = 0.0001", {"tetrahedra, more than"}},
      {"shape = \"cylinder\"", "shape = \"cone\"", "shape = \"cone\"", {"unknown shape 'cone'", "\"cylinder\"", "\"sphere\""}},
      {"radius = 0.1", "radius = 0.1\ncorner = [0.0, 0.0, 0.0]", "corner = [0.0, 0.0, 0.0]", {"corner"}},
      {"element_size = 0.06", "element_size = 0.06\n[[solid_mesh.load]]\nnode_set = \"top\"\npressure = 1.0\nforce = [0.0, 0.0, 1.0]",
       "pressure = 1.0", {"either a pressure or a force"}},
      {"element_size = 0.06", "element_size = 0.06\n[[solid_mesh.load]]\nnode_set = \"lid\"\npressure = 1.0",
       "node_set = \"lid\"", {"no node set 'lid'", "'bottom', 'side', 'top'"}},
      {"element_size = 0.06", "element_size = 0.06\n[[solid_mesh.load]]\npoint = [0.0, 0.0, 0.2]\npressure = 1.0",
       "point = [0.0, 0.0, 0.2]", {"a pressure acts on faces"}},
  }));
  const std::string text = with(kRubber + kCylinder, c.from, c.to);
  CAPTURE(c.to);
  gfem::test::input::require_refused(text, gfem::test::input::spot_of(text, c.at), c.words,
                                     gfem::test::input::Column::ignore);
}
