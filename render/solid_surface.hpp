#pragma once
// The boundary of a solid's tetrahedra, the surface a frame draws: every face
// that belongs to one tetrahedron only, oriented outward (its corners turn
// anticlockwise seen from outside a right-handed tetrahedron).
#include <array>
#include <cstdint>
#include <vector>

#include "render/frame_data.hpp"

namespace gfem::render {

struct SolidSurface {
  std::vector<std::array<std::uint32_t, 3>> triangles;  // SolidFrame point indices
  std::vector<std::uint32_t> cell;                      // the tetrahedron each triangle bounds
  std::size_t size() const { return triangles.size(); }
};

// In the order of the cells and, within a cell, of the corner each face is
// opposite to: the same surface for the same cells.
SolidSurface solid_surface(const std::vector<std::array<std::uint32_t, 4>>& cells);

}  // namespace gfem::render
