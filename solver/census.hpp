#pragma once
// Where the spheres are and how hard the elements work: the per-row figures
// of a run's series.csv and of its final report (a hopper user asks how many
// particles reached the bin, whether any got lost, and where the walls are
// most stressed).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/model.hpp"

namespace gfem {

// A named part of space whose spheres are counted.
struct Region {
  enum class Shape { box, square_frustum };
  std::string name;
  Shape shape = Shape::box;
  Vec3 lower = Vec3::Zero(), upper = Vec3::Zero();  // box, m
  // square_frustum: axis along +z from the centre of its bottom square, m
  Vec3 bottom_centre = Vec3::Zero();
  double bottom_width = 0.0, top_width = 0.0, height = 0.0;

  bool contains(const Vec3& x) const;
};

struct CensusPlan {
  std::vector<Region> regions;
  // Spheres whose centre leaves this box (or whose state is not finite)
  // count as lost; without a domain only the latter do.
  bool has_domain = false;
  Vec3 domain_lower = Vec3::Zero(), domain_upper = Vec3::Zero();  // m
};

struct Census {
  std::vector<std::uint32_t> in_region;  // per region: spheres in it (the first region that holds one counts it)
  std::uint32_t elsewhere = 0;           // in the domain, in no region
  std::uint32_t lost = 0;
};

Census take_census(const CensusPlan& plan, const Model& model, const std::vector<Vec3>& position);

// Per element kind (kind_index), the largest von Mises stress over its
// elements in element order; zero when it has none.
std::array<LargestStress, kElementKindCount> largest_element_stress(const Model& model);

}  // namespace gfem
