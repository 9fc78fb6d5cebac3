#pragma once
// Scenario texts shared by test files that otherwise have nothing in common
// (kept out of namespace gfem: test_cli.cpp has a function of that name).
#include <string>

namespace test_scenarios {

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

}  // namespace test_scenarios
