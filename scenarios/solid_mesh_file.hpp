#pragma once
// Tetrahedral meshes read from files made elsewhere (docs/solids.md):
// .vtu/.vtk with VTK_TETRA cells (through VTK) and Gmsh .msh files (through
// the Gmsh SDK), checked before they become elements.
#include <filesystem>

#include "scenarios/solid_mesh.hpp"

namespace gfem {

// The file's tetrahedra and the points they use, in the file's order and
// units, with the boundary triangles. Node sets: a .msh file's named
// physical groups (the nodes of their entities, any dimension); none from
// VTK files. Throws MeshImportError naming the file and, where one is to
// blame, the cell (VTK: 0-based cell number; .msh: the element's tag) and
// why: a type other than the 4-node tetrahedron (vertices, lines and
// triangles are skipped), a repeated point, (next to) no volume, a negative
// volume (inverted: corners 1, 2, 3 turn clockwise seen from corner 0), a
// point that is not finite or that no tetrahedron uses, no tetrahedra, a
// file that is missing, empty or cannot be read as the format it is named.
SolidMesh read_solid_mesh_file(const std::filesystem::path& file);

}  // namespace gfem
