#include "solver/detection/facet_detection.hpp"

#include <algorithm>

#include "solver/core/csr.hpp"

namespace gfem {

namespace {

Bounds facet_bounds(const Model& model, std::size_t f) {
  Bounds box;
  for (std::size_t k = 0; k < model.facets.corner_count(f); ++k) box.include(model.nodes.position[model.facets.nodes[f][k]]);
  return box;
}

// Squared distance from x to the box (0 inside).
double squared_distance(const Bounds& box, const Vec3& x) {
  return (box.lower - x).cwiseMax(x - box.upper).cwiseMax(Vec3::Zero()).squaredNorm();
}

// Calls visit(cell) for the cells of the grid that the grown box meets.
template <class Visit>
void for_each_cell(const CellGrid& grid, const Bounds& box, Visit&& visit) {
  // Coordinates clamp: a facet beyond the grid's box lands in the cells at
  // its faces, where the spheres beyond it are too (the grid covers the
  // bulk of the spheres, not necessarily all of them).
  const auto lo = grid.coordinates(box.lower), hi = grid.coordinates(box.upper);
  for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
      for (std::int64_t x = lo[0]; x <= hi[0]; ++x) visit(grid.cell_index({x, y, z}));
}

template <class Visit>
void for_each_facet(const DetectionInput& in, const FacetBins& bins, std::uint32_t i, Visit&& visit) {
  const Vec3& xi = in.model.nodes.position[in.model.spheres.node[i]];
  const double ri = in.model.spheres.radius[i];
  auto consider = [&](std::uint32_t f) {
    const double range = ri + in.skin + in.model.facets.half_thickness[f];
    if (squared_distance(facet_bounds(in.model, f), xi) < range * range) visit(f);
  };
  // Facets are binned for the reach of ordinary spheres; a large one looks
  // at them all.
  if (in.sizes.is_large[i]) {
    for (std::uint32_t f = 0; f < in.model.facets.size(); ++f) consider(f);
    return;
  }
  const std::size_t cell = in.grid.cell_of[i];
  for (std::uint32_t k = bins.cell_start[cell]; k < bins.cell_start[cell + 1]; ++k) consider(bins.facet_in_cell[k]);
}

}  // namespace

void bin_facets(FacetBins& bins, const CellGrid& grid, const Model& model, double reach_m) {
  const auto grown = [&](std::size_t f) {
    Bounds box = facet_bounds(model, f);
    const double reach = reach_m + model.facets.half_thickness[f];
    box.lower -= Vec3::Constant(reach);
    box.upper += Vec3::Constant(reach);
    return box;
  };
  build_csr(bins.cell_start, bins.facet_in_cell, grid.cell_count(), [&](auto&& emit) {
    for (std::uint32_t f = 0; f < model.facets.size(); ++f)
      for_each_cell(grid, grown(f), [&](std::size_t c) { emit(c, f); });
  });
}

void bin_facets_by_reach(FacetBins& bins, const CellGrid& grid, const Model& model, const std::vector<double>& reach_m) {
  build_csr(bins.cell_start, bins.facet_in_cell, grid.cell_count(), [&](auto&& emit) {
    for (std::uint32_t f = 0; f < model.facets.size(); ++f) {
      Bounds box = facet_bounds(model, f);
      box.lower -= Vec3::Constant(reach_m[f]);
      box.upper += Vec3::Constant(reach_m[f]);
      for_each_cell(grid, box, [&](std::size_t c) { emit(c, f); });
    }
  });
}

std::uint32_t count_facet_candidates(const DetectionInput& in, const FacetBins& bins, std::uint32_t i) {
  std::uint32_t count = 0;
  for_each_facet(in, bins, i, [&](std::uint32_t) { ++count; });
  return count;
}

void fill_facet_candidates(const DetectionInput& in, const FacetBins& bins, std::uint32_t i, std::size_t offset,
                           PairList& pairs) {
  // Facets come ascending out of the cell (binned in id order).
  for_each_facet(in, bins, i, [&](std::uint32_t f) {
    pairs.first[offset] = i;
    pairs.second[offset] = f;
    pairs.key[offset] = pair_key(in.model.spheres.id[i], f);
    ++offset;
  });
}

}  // namespace gfem
