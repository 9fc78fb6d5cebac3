#pragma once
// Tetrahedral meshes of solid blocks, their boundary triangles (the faces
// spheres touch) and the node sets supports are put on (docs/solids.md).
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "solver/vec3.hpp"

namespace gfem {

// A boundary triangle as the face of its tetrahedron: the one opposite
// corner `opposite` (0..3) of tets[element].
struct BoundaryFace {
  std::uint32_t element = 0;
  std::uint8_t opposite = 0;
};

// A conforming tetrahedral mesh: neighbouring elements share the nodes of
// every shared face. Every tetrahedron has a positive volume (x1 - x0) .
// ((x2 - x0) x (x3 - x0)) / 6; every boundary triangle lists its corners
// counter-clockwise seen from outside.
struct SolidMesh {
  std::vector<Vec3> points;                                     // m
  std::vector<std::array<std::uint32_t, 4>> tets;               // indices into points
  std::vector<std::array<std::uint32_t, 3>> boundary;           // faces of one tetrahedron only, outward
  std::vector<BoundaryFace> boundary_face;                      // where each boundary triangle comes from
  std::map<std::string, std::vector<std::uint32_t>> node_sets;  // sorted, unique point indices
};

// The six tetrahedra of each cell of an nx x ny x nz grid, around the
// cell's main diagonal (Freudenthal: conforming across cells, each face of a
// cell cut in two triangles), by grid point i + (nx + 1) (j + (ny + 1) k),
// cell by cell in that order; their orientation is left to the caller.
std::vector<std::array<std::uint32_t, 4>> freudenthal_tetrahedra(std::size_t nx, std::size_t ny, std::size_t nz);

// The faces that belong to one tetrahedron only, oriented outward, in the
// order of their elements (element by element, face opposite corner 0 to 3).
std::vector<std::array<std::uint32_t, 3>> boundary_triangles(const std::vector<Vec3>& points,
                                                             const std::vector<std::array<std::uint32_t, 4>>& tets);

// The same faces as (element, opposite corner), in the same order.
std::vector<BoundaryFace> boundary_faces(const std::vector<std::array<std::uint32_t, 4>>& tets);

// Sets mesh.boundary and mesh.boundary_face from mesh.tets.
void set_boundary(SolidMesh& mesh);

// A mesher's output made usable: every tetrahedron turned right-handed (two
// corners swapped where its volume is negative), points no tetrahedron uses
// dropped (node sets renumbered, sets left empty removed), the boundary set.
void finish_generated_mesh(SolidMesh& mesh);

// The box [corner, corner + size] (size > 0 on every axis) cut into
// ceil(size_a / target) cells along each axis, each cell six tetrahedra.
// Node sets: "x0", "x1", "y0", "y1", "z0", "z1", the nodes on the faces at
// the box's lower and upper x, y and z. Throws std::invalid_argument on
// sizes that are not finite and positive, or on more than max_tets elements.
SolidMesh tetrahedral_box(const Vec3& corner, const Vec3& size_m, double target_size_m, std::size_t max_tets);

}  // namespace gfem
