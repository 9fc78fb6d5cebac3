#pragma once
// A scenario for the modal run's tests: a steel plate 0.4 x 0.2 m (8 x 4
// elements) clamped along one short edge, beside the rubber column of
// scenario_texts.hpp on its base (held in z only: it keeps three rigid
// modes, x, y and the turn about z).
#include <string>

#include "scenario_texts.hpp"

namespace test_scenarios {

inline const std::string kPlateAndColumn = R"([run]
dt = 1e-6
end_time = 1e-3

[[material]]
name = "steel"
young = 2.0e11
poisson = 0.3
density = 7800.0

[[shell_mesh]]
name = "plate"
shape = "plate"
material = "steel"
thickness = 0.005
element_size = 0.05
corner = [0.5, 0.0, 0.0]
edge_a = [0.4, 0.0, 0.0]
edge_b = [0.0, 0.2, 0.0]

[[shell_mesh.support]]
node_set = "edge_b0"
fix = "clamped"

# The dynamic run would need it (the column's nodes could touch the plate).
[[interaction]]
materials = ["rubber", "steel"]
normal = "hooke"
stiffness = 1e6
restitution = 0.5
)" + kRubberColumn;

}  // namespace test_scenarios
