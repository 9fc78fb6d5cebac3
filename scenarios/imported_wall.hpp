#pragma once
// [[shell_mesh]] with shape = "file": a wall whose mesh is read from a file
// (scenarios/mesh_import.hpp) instead of generated (docs/scenarios.md).
#include <cstdint>
#include <optional>
#include <string>

#include "scenarios/mesh_import.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/shell_mesh.hpp"
#include "scenarios/toml_reader.hpp"

namespace gfem {

// What the file holds, in metres: quads (.vtu, .vtk) go the way of a
// generated mesh; triangles (.stl) have their own, rigid-only, way.
struct ImportedMesh {
  ShellMesh quads;
  std::optional<TriangleMesh> triangles;
};

// Reads t["file"] (relative to the scenario file's folder), then scales each
// point by t["scale"] (default 1) and adds t["translate"] (default 0). A
// triangle file needs `rigid`. Every refusal is a ScenarioError at `file`
// (or `scale`), naming the mesh file.
ImportedMesh import_wall_mesh(const TableReader& t, const std::string& scenario_file, bool rigid);

// Adds a rigid wall of triangle facets: one fully fixed node per point,
// carrying a third of each of its triangles' mass (density x thickness x
// area), for the energies' sake only, as rigid quads do; and one facet per
// triangle, its contact surfaces half the thickness off either side. Fills
// wall's node and facet ranges. Returns the points as a ShellMesh without
// quads, for supports chosen by box.
ShellMesh add_rigid_triangle_wall(const TriangleMesh& mesh, double thickness_m, std::uint16_t material,
                                  Model& model, WallSource& wall);

}  // namespace gfem
