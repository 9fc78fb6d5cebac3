#include "solver/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace gfem {

std::array<std::int64_t, 3> CellGrid::coordinates(const Vec3& x) const {
  std::array<std::int64_t, 3> c{};
  for (int k = 0; k < 3; ++k) {
    const auto raw = static_cast<std::int64_t>(std::floor((x[k] - origin[k]) / cell_size));
    c[k] = std::clamp<std::int64_t>(raw, 0, dims[k] - 1);
  }
  return c;
}

void plan_grid(CellGrid& grid, const Bounds& bounds, double min_cell_size, std::size_t sphere_count) {
  const Vec3 extent = (bounds.upper - bounds.lower).cwiseMax(Vec3::Constant(min_cell_size));
  const double max_cells = 2.0 * static_cast<double>(std::max<std::size_t>(sphere_count, 1)) + 27.0;
  double size = min_cell_size;
  // A sparse cloud in a large box would otherwise ask for more cells than memory.
  while ((std::ceil(extent.x() / size) * std::ceil(extent.y() / size) * std::ceil(extent.z() / size)) >
         max_cells)
    size *= 1.25;
  grid.cell_size = size;
  grid.origin = bounds.lower;
  for (int k = 0; k < 3; ++k)
    grid.dims[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent[k] / size)));
  grid.cell_of.resize(sphere_count);
  grid.sphere_in_cell.resize(sphere_count);
  grid.cell_start.assign(grid.cell_count() + 1, 0);
}

void assign_cells(CellGrid& grid, const std::vector<Vec3>& node_position,
                  const std::vector<std::uint32_t>& sphere_node, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i)
    grid.cell_of[i] = static_cast<std::uint32_t>(grid.cell_index(grid.coordinates(node_position[sphere_node[i]])));
}

void sort_into_cells(CellGrid& grid) {
  std::fill(grid.cell_start.begin(), grid.cell_start.end(), 0u);
  for (const std::uint32_t cell : grid.cell_of) ++grid.cell_start[cell + 1];
  for (std::size_t c = 0; c + 1 < grid.cell_start.size(); ++c) grid.cell_start[c + 1] += grid.cell_start[c];
  std::vector<std::uint32_t> cursor(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (std::uint32_t i = 0; i < grid.cell_of.size(); ++i) grid.sphere_in_cell[cursor[grid.cell_of[i]]++] = i;
}

}  // namespace gfem
