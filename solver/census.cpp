#include "solver/census.hpp"

#include <cmath>


namespace gfem {

bool Region::contains(const Vec3& x) const {
  if (shape == Shape::box) return (x.array() >= lower.array()).all() && (x.array() <= upper.array()).all();
  const double h = x.z() - bottom_centre.z();
  if (h < 0.0 || h > height) return false;
  const double half = 0.5 * (bottom_width + (top_width - bottom_width) * h / height);
  return std::abs(x.x() - bottom_centre.x()) <= half && std::abs(x.y() - bottom_centre.y()) <= half;
}

Census take_census(const CensusPlan& plan, const Model& model, const std::vector<Vec3>& position) {
  Census c;
  c.in_region.assign(plan.regions.size(), 0);
  for (const std::uint32_t node : model.spheres.node) {
    const Vec3& x = position[node];
    const bool outside = plan.has_domain && ((x.array() < plan.domain_lower.array()).any() ||
                                             (x.array() > plan.domain_upper.array()).any());
    if (!x.allFinite() || outside) {
      ++c.lost;
      continue;
    }
    bool counted = false;
    for (std::size_t r = 0; r < plan.regions.size() && !counted; ++r)
      if (plan.regions[r].contains(x)) {
        ++c.in_region[r];
        counted = true;
      }
    if (!counted) ++c.elsewhere;
  }
  return c;
}

std::array<LargestStress, kElementKindCount> largest_element_stress(const Model& model) {
  std::array<LargestStress, kElementKindCount> largest{};
  for_each_element_kind([&]<class Kind>() {
    largest[kind_index<Kind>] = Kind::largest_stress(model.elements.of<Kind>(), model.materials, model.nodes);
  });
  return largest;
}

}  // namespace gfem
