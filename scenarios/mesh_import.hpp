#pragma once
// Wall meshes read from files made elsewhere (a mesher, a CAD export): quad
// shells from VTK files, triangulated surfaces from STL. Only this pair of
// files knows VTK; the rest of gfem sees ShellMesh and TriangleMesh.
#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "scenarios/shell_mesh.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// A triangulated surface whose triangles share the points of shared edges.
struct TriangleMesh {
  std::vector<Vec3> points;                            // the file's units
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into points
};

// A mesh file that cannot be used. The message names the file and, where
// one is to blame, the cell or point (0-based, in the file's order).
class MeshImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MeshFileFormat { vtk_quads, stl_triangles, unknown };

// By the file name's extension, case ignored: .vtu and .vtk hold quads,
// .stl triangles.
MeshFileFormat mesh_file_format(const std::filesystem::path& file);

// A quad mesh from a VTK XML unstructured grid (.vtu) or a legacy VTK file
// (.vtk, unstructured grid or polydata). Points are kept as the file has them,
// in its order and units: none are merged, so quads that should be joined
// must share point ids in the file. Each quad keeps the file's corner order
// (its normal by the right-hand rule). VTK_VERTEX, VTK_POLY_VERTEX, VTK_LINE
// and VTK_POLY_LINE cells are skipped (meshers write boundary curves and
// corner points along with the surface); any other cell type is refused, and
// so are a mesh without quads, a point that is not finite or that no quad
// uses (it would be a node without mass), a quad that repeats a point, has
// (next to) no area or is not convex. Node sets: none.
ShellMesh read_quad_mesh(const std::filesystem::path& file);

// The tetrahedra of a VTK XML unstructured grid (.vtu) or a legacy VTK
// file (.vtk) as the file has them: every point (checked finite), and per
// VTK_TETRA cell its four point ids in the file's order with the cell's
// number. Vertex, line and triangle cells are skipped (meshers write
// boundary faces along with the volume); any other cell type is refused, and
// so is a cell naming a point the file does not have. Volumes, orientation
// and unused points are the caller's to check (solid_mesh_file.hpp).
struct TetrahedronCells {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 4>> tets;
  std::vector<std::size_t> cell;  // the file's cell number (0-based) of each tetrahedron
};
TetrahedronCells read_tetrahedron_cells(const std::filesystem::path& file);

// A triangulated surface from an STL file, ASCII or binary. Coincident
// corners are merged into one point (STL lists every triangle's corners on
// their own; facet contact needs neighbours to share nodes), and triangles
// left with two equal corners by that merge are dropped. Refused: no
// triangles, a point that is not finite, a triangle with (next to) no area.
TriangleMesh read_triangle_mesh(const std::filesystem::path& file);

}  // namespace gfem
