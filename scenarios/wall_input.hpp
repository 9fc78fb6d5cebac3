#pragma once
// [[shell_mesh]]: walls made of shell elements (or rigid facets), generated
// from a few dimensions, with their supports (docs/scenarios.md).
#include <toml++/toml.h>

#include <cstdint>
#include <map>
#include <string>

#include "scenarios/scenario.hpp"

namespace gfem {

// Reads every [[shell_mesh]] into out.model (nodes, shell elements, facets,
// fixities) and out.walls. Masses of shell nodes come from their elements.
void read_shell_meshes(const toml::table& root, const std::string& file,
                       const std::map<std::string, std::uint16_t>& material_index, Scenario& out);

// Sizes the per-element pressure to every shell element once all meshes are read.
void finish_shell_loads(Model& model);

// Reads every [[region]] into out.
void read_regions(const toml::table& root, const std::string& file, Scenario& out);

}  // namespace gfem
