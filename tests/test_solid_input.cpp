// [[solid_mesh]]: a tetrahedral block from a corner, a size and an element
// size, its supports and boundary facets, and the refusals of mistyped ones.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "support/input.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "support/scenarios.hpp"

namespace {

using namespace gfem::test::input;

// A 0.2 x 0.1 x 0.3 m block in cells of 0.1 m: 2 x 1 x 3 cells.
const std::string kBlock = R"([run]
dt = 1e-5
end_time = 1e-3
gravity = [0.0, 0.0, -9.81]

[[material]]
name = "ore"
young = 1e8
poisson = 0.2
density = 2367.0

[[material]]
name = "rubber"
young = 1e7
poisson = 0.3
density = 1100.0

[[interaction]]
materials = ["ore", "ore"]
normal = "hertz"
restitution = 0.5
friction = 0.5

[[interaction]]
materials = ["ore", "rubber"]
normal = "hertz"
restitution = 0.5
friction = 0.5

[[sphere]]
material = "ore"
radius = 0.01
position = [0.1, 0.05, 0.4]

[[solid_mesh]]
name = "block"
shape = "box"
material = "rubber"
formulation = "linear"
corner = [0.0, 0.0, 0.0]
size = [0.2, 0.1, 0.3]
element_size = 0.1
velocity = [0.0, 0.0, 0.5]

[[solid_mesh.support]]
node_set = "z0"
fix = "z"
)";

constexpr std::size_t kCells[3] = {2, 1, 3};

}  // namespace

TEST_CASE("a solid box becomes nodes, six tetrahedra per cell and its boundary triangles", "[solid][input]") {
  const gfem::Scenario s = accepted(kBlock);
  const auto [nx, ny, nz] = kCells;
  REQUIRE(s.walls.size() == 1);
  const gfem::WallSource& w = s.walls[0];
  CHECK(w.name == "block");
  CHECK(w.element_kind == gfem::kind_index<gfem::TetKind>);
  CHECK(w.node_count == (nx + 1) * (ny + 1) * (nz + 1));
  CHECK(w.element_count == 6 * nx * ny * nz);
  CHECK(gfem::solid_elements(s.model).size() == 6 * nx * ny * nz);
  // Each face's cells are cut in two triangles.
  CHECK(w.facet_count == 2 * 2 * (nx * ny + ny * nz + nz * nx));
  CHECK(s.model.facets.size() == w.facet_count);
  for (std::uint32_t f = w.first_facet; f < w.first_facet + w.facet_count; ++f) {
    CHECK(s.model.facets.is_triangle(f));
    CHECK(s.model.facets.half_thickness[f] == 0.0);
  }
  for (const auto how : gfem::solid_elements(s.model).formulation) CHECK(how == gfem::TetFormulation::linear);
}

TEST_CASE("a solid box's nodes carry its mass rho V and its initial velocity", "[solid][input]") {
  const gfem::Scenario s = accepted(kBlock);
  const gfem::WallSource& w = s.walls[0];
  double mass = 0.0, volume = 0.0;
  for (std::uint32_t v = w.first_node; v < w.first_node + w.node_count; ++v) {
    mass += s.model.nodes.mass[v];
    CHECK(s.model.nodes.velocity[v] == gfem::Vec3(0.0, 0.0, 0.5));
  }
  for (const auto& r : gfem::solid_elements(s.model).reference) volume += r.volume;
  CHECK(volume == Approx(0.2 * 0.1 * 0.3).epsilon(1e-12));
  CHECK(mass == Approx(1100.0 * 0.2 * 0.1 * 0.3).epsilon(1e-12));
}

TEST_CASE("a solid box's boundary facets face outward and tile its surface", "[solid][input]") {
  const gfem::Scenario s = accepted(kBlock);
  const gfem::WallSource& w = s.walls[0];
  const auto& x = s.model.nodes.position;
  const gfem::Vec3 centre(0.1, 0.05, 0.15);
  double area = 0.0;
  for (std::uint32_t f = w.first_facet; f < w.first_facet + w.facet_count; ++f) {
    const auto& c = s.model.facets.nodes[f];
    const gfem::Vec3 n = (x[c[1]] - x[c[0]]).cross(x[c[2]] - x[c[0]]);
    area += 0.5 * n.norm();
    CHECK(n.dot((x[c[0]] + x[c[1]] + x[c[2]]) / 3.0 - centre) > 0.0);  // a box is convex: outward is away from its centre
  }
  CHECK(area == Approx(2.0 * (0.2 * 0.1 + 0.1 * 0.3 + 0.3 * 0.2)).epsilon(1e-12));
}

TEST_CASE("a solid box's support fixes the translations named on its node set", "[solid][input]") {
  const gfem::Scenario s = accepted(kBlock);
  const gfem::WallSource& w = s.walls[0];
  std::size_t fixed_z = 0;
  for (std::uint32_t v = w.first_node; v < w.first_node + w.node_count; ++v) {
    const bool on_base = s.model.nodes.position[v].z() == 0.0;
    CHECK(((s.model.nodes.fixed[v] & 0x04) != 0) == on_base);
    CHECK((s.model.nodes.fixed[v] & 0x03) == 0);
    fixed_z += on_base;
  }
  CHECK(fixed_z == (kCells[0] + 1) * (kCells[1] + 1));
}

TEST_CASE("a solid's formulation is updated Lagrangian unless named", "[solid][input]") {
  const gfem::Scenario s = accepted(with(kBlock, "formulation = \"linear\"\n", ""));
  for (const auto how : gfem::solid_elements(s.model).formulation)
    CHECK(how == gfem::TetFormulation::updated_lagrangian);
}

TEST_CASE("mistyped solid meshes are refused at the offending value", "[solid][input]") {
  struct Case {
    std::string from, to, needle, inner;
    std::vector<std::string> words;
  };
  const Case c = GENERATE(values<Case>({
      {"shape = \"box\"", "shape = \"ball\"", "shape = \"ball\"", "\"ball\"", {"unknown shape 'ball'", "box"}},
      {"formulation = \"linear\"", "formulation = \"green\"", "formulation = \"green\"", "\"green\"",
       {"unknown formulation 'green'", "updated_lagrangian", "almansi", "linear"}},
      {"element_size = 0.1", "element_size = 0.0", "element_size = 0.0", "0.0", {"element_size"}},
      {"element_size = 0.1", "element_size = 1e-4", "element_size = 1e-4", "1e-4", {"tetrahedra", "more than"}},
      {"size = [0.2, 0.1, 0.3]", "size = [0.2, -0.1, 0.3]", "size = [0.2, -0.1, 0.3]", "-0.1", {"size[1]", "> 0"}},
      {"velocity = [0.0, 0.0, 0.5]", "speed = 0.5", "speed = 0.5", "speed", {"speed"}},
      {"fix = \"z\"", "fix = \"clamped\"", "fix = \"clamped\"", "\"clamped\"", {"rotation", "translations only"}},
      {"fix = \"z\"", "fix = \"z rx\"", "fix = \"z rx\"", "\"z rx\"", {"rotation"}},
      {"node_set = \"z0\"", "node_set = \"bottom\"", "node_set = \"bottom\"", "\"bottom\"",
       {"no node set 'bottom'", "'z0'"}},
      {"material = \"rubber\"", "material = \"wood\"", "material = \"wood\"", "\"wood\"", {"wood"}},
  }));
  CAPTURE(c.to);
  const std::string toml = with(kBlock, c.from, c.to);
  require_refused(toml, spot_of(toml, c.needle, c.inner), c.words);
}

TEST_CASE("a solid whose material has no interaction with the spheres' is refused", "[solid][input]") {
  const std::string toml = with(kBlock, "materials = [\"ore\", \"rubber\"]", "materials = [\"rubber\", \"rubber\"]");
  require_refused(toml, spot_of(toml, "material = \"rubber\"\nformulation", "\"rubber\""),
                  {"no [[interaction]]", "'ore', 'rubber'"});
}

TEST_CASE("dt above the smallest tetrahedron's stable step is refused", "[solid][input]") {
  // No sphere, so that only the rubber's step limits dt: c_d = sqrt(E (1 - nu)
  // / ((1 + nu) (1 - 2 nu) rho)) = 110 m/s, and 0.1 m cells have altitudes of
  // 0.058 m and less: the step is a few 1e-4 s.
  const std::string no_sphere = with(kBlock, "[[sphere]]\nmaterial = \"ore\"\nradius = 0.01\nposition = [0.1, 0.05, 0.4]\n", "");
  const gfem::Scenario ok = accepted(no_sphere);
  const double step = ok.time_step.element_step[gfem::kind_index<gfem::TetKind>];
  CHECK(step > 1e-4);
  CHECK(step < 1e-3);
  const std::string toml = with(no_sphere, "dt = 1e-5", "dt = 1e-3");
  require_refused(toml, spot_of(toml, "dt = 1e-3", "1e-3"), {"stable step", "tetrahedra", "allow_unstable_dt"});
}

TEST_CASE("stiffness damping shortens the tetrahedra's stable step to (2/omega)(sqrt(1+xi^2)-xi)", "[solid][input]") {
  const std::string no_sphere = with(kBlock, "[[sphere]]\nmaterial = \"ore\"\nradius = 0.01\nposition = [0.1, 0.05, 0.4]\n", "");
  const double undamped = accepted(no_sphere).time_step.element_step[gfem::kind_index<gfem::TetKind>];
  const double xi = GENERATE(0.1, 1.0, 5.0);  // beta omega / 2 of the smallest element's omega = 2 / undamped
  const double beta = xi * undamped;          // s
  CAPTURE(xi, beta, undamped);
  const std::string damped_toml = with(no_sphere, "dt = 1e-5", fmt::format("dt = 1e-7\nstiffness_damping = {:.17g}", beta));
  const gfem::Scenario damped = accepted(damped_toml);
  const double step = damped.time_step.element_step[gfem::kind_index<gfem::TetKind>];
  CHECK(step == Approx(undamped * (std::sqrt(1.0 + xi * xi) - xi)).epsilon(1e-12));
  CHECK(gfem::solid_elements(damped.model).stiffness_damping_s == beta);
  // A dt the undamped step allows, above the damped one's 0.9: refused.
  const double dt = 0.9 * std::sqrt(step * undamped);
  const std::string dt_text = fmt::format("dt = {:.6g}", dt);
  const std::string refused = with(damped_toml, "dt = 1e-7", dt_text);
  require_refused(refused, spot_of(refused, dt_text, dt_text.substr(5)), {"stable step", "tetrahedra"});
}

TEST_CASE("a sphere overlapping a solid's face at the start is refused naming the solid", "[solid][input]") {
  // The block's top face is at z = 0.3 m: a 1 cm sphere at 0.305 m reaches 5 mm into it.
  const std::string toml = with(kBlock, "position = [0.1, 0.05, 0.4]", "position = [0.1, 0.05, 0.305]");
  require_refused(toml, spot_of(toml, "[[sphere]]"), {"overlaps wall 'block'", "[[solid_mesh]] #1"});
}

TEST_CASE("a sphere starting inside a solid, out of reach of its faces, is refused naming the tetrahedron",
          "[solid][input]") {
  // The block is 0.2 x 0.1 x 0.3 m: a 1 cm sphere at its centre lies 4 cm
  // inside every face, where no face check can see it. Just above the block
  // it is accepted.
  const std::string inside = with(kBlock, "position = [0.1, 0.05, 0.4]", "position = [0.1, 0.05, 0.15]");
  require_refused(inside, spot_of(inside, "[[sphere]]"),
                  {"starts inside solid 'block'", "[[solid_mesh]] #1", "its tetrahedron", "outside the solids"});
  const std::string above = with(kBlock, "position = [0.1, 0.05, 0.4]", "position = [0.1, 0.05, 0.311]");
  CHECK_NOTHROW(gfem::test::scenario_from(above));
}
