// [[shell_mesh]] and [[region]]: walls built from a few dimensions, their
// supports, and the refusals a user meets when one is mistyped.
#include <catch2/catch.hpp>

#include "support/input.hpp"
#include "support/scenarios.hpp"
#include "solver/elements/shell_quad.hpp"

namespace {

using namespace gfem::test::input;

const std::string kWalls = R"([run]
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
material = "steel"
thickness = 0.005
element_size = 0.1
floor_centre = [0.0, 0.0, 0.0]
width_x = 0.4
width_y = 0.4
height = 0.3

[[shell_mesh.support]]
node_set = "floor_edges"
fix = "clamped"

[[shell_mesh]]
name = "lid"
shape = "plate"
material = "steel"
rigid = true
thickness = 0.002
element_size = 0.2
corner = [-0.2, -0.2, 0.5]
edge_a = [0.4, 0.0, 0.0]
edge_b = [0.0, 0.4, 0.0]

[[region]]
name = "inside"
min = [-0.2, -0.2, 0.0]
max = [0.2, 0.2, 0.3]
)";

}  // namespace

TEST_CASE("a shell mesh becomes nodes, shell elements and facets, with its supports", "[input][shell]") {
  const gfem::Scenario s = accepted(kWalls);
  REQUIRE(s.walls.size() == 2);
  const gfem::WallSource& bin = s.walls[0];
  const gfem::WallSource& lid = s.walls[1];
  // 0.4 m sides in 0.1 m elements: a 4 x 4 floor and four 4 x 3 walls.
  CHECK(bin.element_count == 16 + 4 * 12);
  CHECK(bin.facet_count == bin.element_count);
  CHECK(lid.element_count == 0);  // rigid: facets only
  CHECK(lid.facet_count == 4);
  CHECK(gfem::shell_elements(s.model).size() == bin.element_count);
  CHECK(s.model.facets.size() == bin.facet_count + lid.facet_count);
  // Clamped floor edges: the 16 nodes of the floor's perimeter, no others.
  int clamped = 0, free = 0;
  for (std::uint32_t v = bin.first_node; v < bin.first_node + bin.node_count; ++v) {
    if (s.model.nodes.fixed[v] == gfem::kAllDofsFixed) {
      ++clamped;
      CHECK(s.model.nodes.position[v].z() == Approx(0.0).margin(1e-12));
    } else {
      CHECK(s.model.nodes.fixed[v] == gfem::kAllDofsFree);
      ++free;
    }
  }
  CHECK(clamped == 16);
  CHECK(free > 0);
  for (std::uint32_t v = lid.first_node; v < lid.first_node + lid.node_count; ++v)
    CHECK(s.model.nodes.fixed[v] == gfem::kAllDofsFixed);
  // The bin's mass is its steel: rho t A, lumped onto its nodes.
  double mass = 0.0;
  for (std::uint32_t v = bin.first_node; v < bin.first_node + bin.node_count; ++v) mass += s.model.nodes.mass[v];
  const double area = 0.4 * 0.4 + 4 * 0.4 * 0.3;
  CHECK(mass == Approx(7860.0 * 0.005 * area).epsilon(1e-12));
  CHECK(s.time_step.element_step[gfem::kind_index<gfem::ShellKind>] > 0.0);
  REQUIRE(s.census.regions.size() == 1);
  CHECK(s.census.regions[0].contains(gfem::Vec3(0.0, 0.0, 0.1)));
}

TEST_CASE("a support by box fixes the nodes inside it", "[input][shell]") {
  const std::string toml = with(kWalls, "node_set = \"floor_edges\"\nfix = \"clamped\"",
                                "min = [-1.0, -1.0, -0.01]\nmax = [1.0, 1.0, 0.01]\nfix = \"x y z\"");
  const gfem::Scenario s = accepted(toml);
  int pinned = 0;
  for (std::uint32_t v = 0; v < s.walls[0].node_count; ++v)
    pinned += s.model.nodes.fixed[s.walls[0].first_node + v] == 0x07;
  CHECK(pinned == 25);  // the whole 5 x 5 floor
}

TEST_CASE("mistyped shell meshes are refused at the offending value", "[input][shell]") {
  struct Case {
    std::string from, to, needle, inner;
    std::vector<std::string> words;
  };
  const Case c = GENERATE(values<Case>({
      {"shape = \"open_box\"", "shape = \"cone\"", "shape = \"cone\"", "\"cone\"", {"unknown shape", "open_box"}},
      {"node_set = \"floor_edges\"", "node_set = \"rim\"", "node_set = \"rim\"", "\"rim\"", {"no node set 'rim'", "floor_edges"}},
      {"fix = \"clamped\"", "fix = \"x w\"", "fix = \"x w\"", "\"x w\"", {"unknown degree of freedom 'w'"}},
      {"thickness = 0.005", "thickness = -0.005", "thickness = -0.005", "-0.005", {"thickness"}},
      {"width_y = 0.4", "width_y = 0.4\ncorner = [0.0, 0.0, 0.0]", "corner = [0.0, 0.0, 0.0]", "corner", {"corner"}},
      {"name = \"lid\"", "name = \"bin\"", "name = \"bin\"\nshape = \"plate\"", "\"bin\"", {"'bin' names [[shell_mesh]] #1"}},
      {"node_set = \"floor_edges\"", "min = [5.0, 5.0, 5.0]\nmax = [6.0, 6.0, 6.0]", "min = [5.0, 5.0, 5.0]", "[5.0", {"holds no node"}},
      {"name = \"inside\"", "name = \"In side\"", "name = \"In side\"", "\"In side\"", {"lower-case"}},
  }));
  CAPTURE(c.to);
  const std::string toml = with(kWalls, c.from, c.to);
  require_refused(toml, spot_of(toml, c.needle, c.inner), c.words);
}

TEST_CASE("a wall material without an interaction with the spheres is refused", "[input][shell]") {
  std::string toml = with(kWalls, "materials = [\"ore\", \"steel\"]", "materials = [\"steel\", \"steel\"]");
  require_refused(toml, spot_of(toml, "material = \"steel\"\nthickness = 0.005", "\"steel\"", 1), {"no [[interaction]]", "'ore', 'steel'"});
}

TEST_CASE("dt above the smallest shell element's stable step is refused", "[input][shell]") {
  // 0.1 m steel elements: L/c = 0.1 / 5400 m/s, about 1.9e-5 s.
  const gfem::Scenario ok = accepted(kWalls);
  const double step = ok.time_step.element_step[gfem::kind_index<gfem::ShellKind>];
  CHECK(step == Approx(gfem::shell_stable_time_step(gfem::shell_elements(ok.model), ok.model.materials, ok.model.nodes)));
  const std::string toml = with(with(kWalls, "dt = 1e-6", fmt::format("dt = {}", 1.2 * step)), "end_time = 1e-4",
                                "end_time = 1e-3\nallow_unstable_dt = false");
  // The sphere's Rayleigh step (about 1e-5 s for ore of 10 mm) is the
  // smaller one; make the sphere large enough not to decide.
  const std::string big = with(toml, "radius = 0.01", "radius = 0.05");
  require_refused(big, spot_of(big, fmt::format("dt = {}", 1.2 * step), fmt::format("{}", 1.2 * step)),
                  {"stable step", "shell element"});
}
