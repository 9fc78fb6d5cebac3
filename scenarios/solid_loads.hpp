#pragma once
// [[solid_mesh.load]]: follower pressures on a solid's boundary faces and
// point forces on its nodes (docs/scenarios.md, docs/solids.md).
#include <toml++/toml.h>

#include <string>

#include "scenarios/scenario.hpp"
#include "scenarios/solid_mesh.hpp"
#include "scenarios/toml_reader.hpp"

namespace gfem {

// Reads the loads of one [[solid_mesh]] whose nodes start at wall.first_node
// and elements at wall.first_element: a pressure (Pa) on every boundary face
// whose three corners are all among the nodes chosen (node_set, or a box min
// and max), or a force (N, the total, shared equally by the nodes chosen, or
// all of it at the node nearest `point`).
void read_solid_loads(const toml::table& table, const TableReader& mesh_reader, const std::string& file,
                      const SolidMesh& mesh, const WallSource& wall, Scenario& out);

// Sizes the per-element face pressures to every tetrahedron once all meshes are read.
void finish_solid_loads(Model& model);

}  // namespace gfem
