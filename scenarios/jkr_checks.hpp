#pragma once
// What a scenario with cohesion = "jkr" must satisfy beyond its keys
// (solver/contact/jkr.hpp): a JKR contact pulled into tension lives until
// its overlap passes delta_c < 0, so the pair lists must hold pairs that
// far apart, and only the sphere-sphere and sphere-plane kernels keep such
// pairs: facet walls have no JKR contact.
#include <cstdint>
#include <vector>

#include "scenarios/scenario.hpp"
#include "scenarios/scenario_error.hpp"

namespace gfem {

// One [[interaction]] with cohesion = "jkr": its materials and its key.
struct JkrInteraction {
  std::uint16_t materials[2];
  SourceLocation where;  // of its `cohesion`
};

// Throws ScenarioError at the interaction where a facet wall has one of
// its materials (and a sphere the other), or where |delta_c| of the largest
// R* it can meet (two of its largest spheres; a wall: R* = the radius)
// reaches [run].skin.
void check_jkr_interactions(const Scenario& scenario, const std::vector<JkrInteraction>& interactions);

}  // namespace gfem
