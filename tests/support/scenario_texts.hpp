#pragma once
// Scenario texts shared by test files that otherwise have nothing in common
// (kept out of namespace gfem: test_cli.cpp has a function of that name).
#include <string>

#include "program.hpp"  // no gfem headers: see above
#include "paths.hpp"

namespace test_scenarios {

// Soft ore-like balls (E = 1e8 Pa) and a rubber (E = 1e7 Pa) for solids
// under spheres; the interactions are each test's own.
inline const std::string kBallAndRubberToml = R"(
[[material]]
name = "ball"
young = 1e8
poisson = 0.25
density = 2367.0

[[material]]
name = "rubber"
young = 1e7
poisson = 0.3
density = 1000.0
)";

// Two hooke spheres with a stiffness far too small for their speed: they
// pass through each other and the overlap soon exceeds half a radius: the
// run fails (exit 3). The first sphere is probed.
inline const std::string kPassingSpheres = R"([run]
dt = 2e-6
end_time = 2e-3
probe_every = 1e-5

[[material]]
name = "glass"
young = 4.8e10
poisson = 0.2
density = 2800.0

[[interaction]]
materials = ["glass", "glass"]
normal = "hooke"
stiffness = 1.0
restitution = 0.9

[[sphere]]
material = "glass"
radius = 0.01
position = [-0.0101, 0.0, 0.0]
velocity = [5.0, 0.0, 0.0]
probe = true

[[sphere]]
material = "glass"
radius = 0.01
position = [0.0101, 0.0, 0.0]
velocity = [-5.0, 0.0, 0.0]
)";

// A 0.1 x 0.1 x 0.4 m rubber column of 1 x 1 x 4 cells (E = 1e7 Pa, nu = 0,
// 1000 kg/m3) on its base (z0 fixed in z): the materials and the mesh, after
// a test's own [run] table.
inline const std::string kRubberColumn = R"(
[[material]]
name = "rubber"
young = 1e7
poisson = 0.0
density = 1000.0

[[solid_mesh]]
name = "column"
shape = "box"
material = "rubber"
corner = [0.0, 0.0, 0.0]
size = [0.1, 0.1, 0.4]
element_size = 0.1

[[solid_mesh.support]]
node_set = "z0"
fix = "z"
)";

// scenarios/ore_on_rubber_liner.toml shortened for a test: its ore placed
// as two layers resting on the middle of the liner (0.1 mm above it, well
// inside the bin's sides, about 200 spheres 0.01 mm apart), the liner in
// 4 x 4 x 1 cells (96 tetrahedra), mass damping (0.1 of critical for the
// liner's first mode, c_d / 4 H = 790 Hz, about half for a sphere on it;
// the spheres' terminal speed is 1 cm/s) to settle within 0.06 s, and
// `output_table` in place of its [output].
inline std::string shortened_liner_demo(const std::string& output_table) {
  auto with = [](std::string text, const std::string& from, const std::string& to) {
    INFO("replacing: " << from);
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    REQUIRE(text.find(from, at + 1) == std::string::npos);
    return text.replace(at, from.size(), to);
  };
  std::string toml =
      gfem_test::read_file(gfem_test::fs::path(gfem_test::gfem_source_dir()) / "scenarios" / "ore_on_rubber_liner.toml");
  toml = with(toml, "min = [-0.12, -0.12, 0.14]", "min = [-0.1, -0.1, 0.0601]");
  toml = with(toml, "max = [0.12, 0.12, 0.20]", "max = [0.1, 0.1, 0.1]");
  toml = with(toml, "gap = 1e-4", "gap = 1e-5");
  toml = with(toml, "element_size = 0.04", "element_size = 0.1");
  toml = with(toml, "end_time = 0.6 ", "end_time = 0.06 ");
  toml = with(toml, "gravity = [0.0, 0.0, -9.81]\n", "gravity = [0.0, 0.0, -9.81]\nmass_damping = 1000.0\n");
  return toml.substr(0, toml.find("[output]")) + output_table;
}

}  // namespace test_scenarios
