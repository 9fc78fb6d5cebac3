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

}  // namespace test_scenarios
