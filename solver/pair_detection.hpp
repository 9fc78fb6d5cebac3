#pragma once
// Candidate pairs for the Verlet list: every pair whose surfaces are closer
// than the skin. Works per sphere so that the step graph can split the
// spheres over threads; two passes (count, fill) give every sphere a fixed
// slot range, so the list comes out sorted by (first, second) whatever the
// split.
#include <cstdint>
#include <vector>

#include "solver/cell_grid.hpp"
#include "solver/model.hpp"
#include "solver/pair_list.hpp"

namespace gfem {

struct DetectionInput {
  const Model& model;
  const CellGrid& grid;
  double skin;  // m
};

// Number of spheres j > i within range of sphere i.
std::uint32_t count_sphere_candidates(const DetectionInput& in, std::uint32_t i);

// Writes those j, ascending, and their keys into pairs at [offset, offset + count).
void fill_sphere_candidates(const DetectionInput& in, std::uint32_t i, std::size_t offset,
                            PairList& pairs);

// The same for the planes within range of sphere i.
std::uint32_t count_plane_candidates(const DetectionInput& in, std::uint32_t i);
void fill_plane_candidates(const DetectionInput& in, std::uint32_t i, std::size_t offset,
                           PairList& pairs);

// Exclusive prefix sum of per-sphere counts into offsets (size n + 1).
void counts_to_offsets(const std::vector<std::uint32_t>& counts, std::vector<std::size_t>& offsets);

// Largest squared distance any node has moved from `reference` (m2), over
// nodes [begin, end): spheres and the walls' facets alike. Max is exact, so
// splitting the range changes nothing.
double max_displacement_squared(const NodeStore& nodes, const std::vector<Vec3>& reference,
                                std::size_t begin, std::size_t end);

// Largest sphere radius (m).
double max_sphere_radius(const Model& model);

}  // namespace gfem
