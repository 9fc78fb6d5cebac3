#pragma once
// [[shell_mesh]]: walls made of shell elements (or rigid facets), generated
// from a few dimensions, with their supports (docs/scenarios.md).
#include <toml++/toml.h>

#include <cstdint>
#include <map>
#include <string>

#include "scenarios/scenario.hpp"
#include "scenarios/shell_mesh.hpp"
#include "scenarios/toml_reader.hpp"

namespace gfem {

// Reads every [[shell_mesh]] into out.model (nodes, shell elements, facets,
// fixities) and out.walls. Masses of shell nodes come from their elements.
void read_shell_meshes(const toml::table& root, const std::string& file,
                       const std::map<std::string, std::uint16_t>& material_index, Scenario& out);

// The nodes (indices into mesh.points) a table names by node_set, or by a box
// min, max (m); refused at the key when the set is unknown or the box empty.
std::vector<std::uint32_t> nodes_chosen(const TableReader& t, const ShellMesh& mesh);

// [[<mesh>.support]] of one mesh: fixities on node sets by name, or on the
// nodes in a box, of a mesh whose nodes start at first_node. A solid's
// supports (translations_only) refuse rotations: its nodes have none. A
// support with a `motion` drives the DOFs it fixes (not on a rigid wall,
// which moves as a whole).
void read_supports(const toml::table& table, const TableReader& mesh_reader, const std::string& file,
                   const ShellMesh& mesh, std::uint32_t first_node, Model& model, bool translations_only,
                   bool rigid_wall = false);

// Sizes the per-element pressure to every shell element once all meshes are read.
void finish_shell_loads(Model& model);

// Reads every [[region]] into out.
void read_regions(const toml::table& root, const std::string& file, Scenario& out);

}  // namespace gfem
