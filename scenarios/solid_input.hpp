#pragma once
// [[solid_mesh]]: elastic blocks of tetrahedra, their supports, and their
// boundary faces as the facets spheres touch (docs/scenarios.md, docs/solids.md).
#include <toml++/toml.h>

#include <cstdint>
#include <map>
#include <string>

#include "scenarios/scenario.hpp"

namespace gfem {

// The most tetrahedra one [[solid_mesh]] may make.
inline constexpr std::size_t kMaxSolidMeshTets = 20'000'000;

// Reads every [[solid_mesh]] into out.model (nodes, tetrahedra, facets,
// fixities, initial velocities) and out.walls. Masses of the nodes come
// from their elements (added with every kind's, after all meshes are read).
void read_solid_meshes(const toml::table& root, const std::string& file,
                       const std::map<std::string, std::uint16_t>& material_index, Scenario& out);

}  // namespace gfem
