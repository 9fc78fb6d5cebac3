#pragma once
// Sphere-facet candidates for the Verlet list. Facets are binned into the
// spheres' cell grid by their bounding boxes, grown by the reach of the
// largest sphere plus the skin, so that a sphere finds every facet it may
// touch in its own cell alone.
#include <cstdint>
#include <vector>

#include "solver/detection/cell_grid.hpp"
#include "solver/model.hpp"
#include "solver/detection/pair_detection.hpp"
#include "solver/contact/pair_list.hpp"

namespace gfem {

struct FacetBins {
  std::vector<std::uint32_t> cell_start;     // per cell of the grid, + 1 sentinel
  std::vector<std::uint32_t> facet_in_cell;  // facet ids ordered by (cell, id)
};

// Bins every facet whose grown box meets the grid (reach_m: largest
// ordinary radius plus the skin). Facets ascending within each cell.
void bin_facets(FacetBins& bins, const CellGrid& grid, const Model& model, double reach_m);
// The same with a reach of each facet's own (m, the half thickness not
// added): facet f lands in the cells its box grown by reach_m[f] meets.
void bin_facets_by_reach(FacetBins& bins, const CellGrid& grid, const Model& model, const std::vector<double>& reach_m);

// Number of facets within the skin of sphere i, and the same facets,
// ascending, with their keys (sphere id, facet index), into pairs at [offset, ...).
std::uint32_t count_facet_candidates(const DetectionInput& in, const FacetBins& bins, std::uint32_t i);
void fill_facet_candidates(const DetectionInput& in, const FacetBins& bins, std::uint32_t i, std::size_t offset,
                           PairList& pairs);

}  // namespace gfem
