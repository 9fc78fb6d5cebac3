#include "scenarios/sphere_pack.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <numbers>
#include <unordered_map>

namespace gfem {
namespace {

constexpr double kPi = std::numbers::pi;

double sphere_volume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// Two unit vectors that complete the cylinder's axis to a right-handed frame.
std::pair<Vec3, Vec3> frame_around(const Vec3& axis) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = axis.cross(helper).normalized();
  return {u, axis.cross(u)};
}

// A uniformly random centre where a sphere of radius r (plus the gap) lies
// inside the region; false if it cannot fit at all.
class CentreSampler {
 public:
  explicit CentreSampler(const PackRegion& region) : region_(region) {
    std::tie(u_, v_) = frame_around(region.axis);
  }
  bool fits(double r) const {
    if (region_.shape == PackRegion::Shape::box) return (region_.upper - region_.lower).minCoeff() >= 2.0 * r;
    return region_.radius >= r && region_.height >= 2.0 * r;
  }
  Vec3 draw(double r, PackRandom& random) const {
    if (region_.shape == PackRegion::Shape::box) {
      Vec3 x;
      for (int d = 0; d < 3; ++d) {
        const double low = region_.lower[d] + r, high = region_.upper[d] - r;
        x[d] = low + (high - low) * uniform01(random);
      }
      return x;
    }
    // Uniform in the disc of radius R - r: radius sqrt(u) (R - r), angle 2 pi u'.
    const double reach = (region_.radius - r) * std::sqrt(uniform01(random));
    const double angle = 2.0 * kPi * uniform01(random);
    const double along = r + (region_.height - 2.0 * r) * uniform01(random);
    return region_.base + along * region_.axis + reach * (std::cos(angle) * u_ + std::sin(angle) * v_);
  }

 private:
  const PackRegion& region_;
  Vec3 u_, v_;
};

// Placed spheres binned by every cell their bounding box (grown by the gap)
// touches: two spheres that overlap share a cell, whatever their sizes.
class PlacedSpheres {
 public:
  PlacedSpheres(double cell_m, double gap_m) : cell_(cell_m), gap_(gap_m) {}

  bool overlaps_any(const Vec3& x, double r) const {
    bool hit = false;
    for_cells(x, r, [&](std::uint64_t key) {
      const auto it = bins_.find(key);
      if (it == bins_.end() || hit) return;
      for (std::uint32_t s : it->second) {
        const double reach = r + radius_[s] + gap_;
        if ((centre_[s] - x).squaredNorm() < reach * reach) {
          hit = true;
          return;
        }
      }
    });
    return hit;
  }
  void add(const Vec3& x, double r) {
    const auto index = static_cast<std::uint32_t>(centre_.size());
    centre_.push_back(x);
    radius_.push_back(r);
    for_cells(x, r, [&](std::uint64_t key) { bins_[key].push_back(index); });
  }

 private:
  template <class Body>
  void for_cells(const Vec3& x, double r, Body&& body) const {
    const double reach = r + 0.5 * gap_;
    std::int64_t low[3], high[3];
    for (int d = 0; d < 3; ++d) {
      low[d] = static_cast<std::int64_t>(std::floor((x[d] - reach) / cell_));
      high[d] = static_cast<std::int64_t>(std::floor((x[d] + reach) / cell_));
    }
    for (std::int64_t i = low[0]; i <= high[0]; ++i)
      for (std::int64_t j = low[1]; j <= high[1]; ++j)
        for (std::int64_t k = low[2]; k <= high[2]; ++k)
          body((static_cast<std::uint64_t>(i) & 0x1fffff) | (static_cast<std::uint64_t>(j) & 0x1fffff) << 21 |
               (static_cast<std::uint64_t>(k) & 0x1fffff) << 42);
  }

  double cell_, gap_;
  std::vector<Vec3> centre_;
  std::vector<double> radius_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> bins_;
};

}  // namespace

double PackRegion::volume() const {
  if (shape == Shape::box) return (upper - lower).prod();
  return kPi * radius * radius * height;
}

std::vector<double> draw_pack_radii(const PackRequest& request, PackRandom& random) {
  const double mean_volume = sphere_volume(1.0) * request.radii.mean_cube();
  const double solid_volume = request.target.kind == PackTarget::Kind::volume_fraction
                                  ? request.target.value * request.region.volume()
                                  : request.target.value / request.density;
  const double expected = request.target.kind == PackTarget::Kind::count ? request.target.value
                                                                          : solid_volume / mean_volume;
  if (expected > static_cast<double>(request.max_spheres))
    throw PackFailure(fmt::format("the target makes about {:.3g} spheres, and the scenario may have at most {}; is "
                                  "the target right?", expected, request.max_spheres));
  std::vector<double> radii;
  if (request.target.kind == PackTarget::Kind::count) {
    radii.resize(static_cast<std::size_t>(request.target.value));
    for (double& r : radii) r = draw_radius(request.radii, random);
  } else {
    // Spheres until their volume reaches the target's: the last one crosses it.
    double volume = 0.0;
    while (volume < solid_volume) {
      if (radii.size() >= request.max_spheres)
        throw PackFailure(fmt::format("the target needs more than {} spheres", request.max_spheres));
      radii.push_back(draw_radius(request.radii, random));
      volume += sphere_volume(radii.back());
    }
  }
  std::stable_sort(radii.begin(), radii.end(), std::greater<>());
  return radii;
}

PackedSpheres pack_spheres(const PackRequest& request) {
  PackRandom random(request.seed);
  const std::vector<double> radii = draw_pack_radii(request, random);
  const CentreSampler sampler(request.region);
  // Cells of the mean diameter: a small sphere looks at few cells, a large
  // one at more, and no cell holds many spheres.
  double mean_radius = 0.0;
  for (double r : radii) mean_radius += r / static_cast<double>(radii.size());
  PlacedSpheres placed(2.0 * mean_radius + request.gap, request.gap);
  if (request.existing_centre)
    for (std::size_t s = 0; s < request.existing_centre->size(); ++s)
      placed.add((*request.existing_centre)[s], (*request.existing_radius)[s]);
  PackedSpheres out;
  out.centre.reserve(radii.size());
  out.radius.reserve(radii.size());
  double placed_volume = 0.0;
  for (std::size_t s = 0; s < radii.size(); ++s) {
    const double r = radii[s], inset = r + request.gap;
    if (!sampler.fits(inset))
      throw PackFailure(fmt::format("a sphere of radius {} m (with the gap {} m) does not fit in the region", r,
                                    request.gap));
    bool done = false;
    for (int attempt = 0; attempt < request.attempts_per_sphere && !done; ++attempt) {
      const Vec3 x = sampler.draw(inset, random);
      if (placed.overlaps_any(x, r)) continue;
      placed.add(x, r);
      out.centre.push_back(x);
      out.radius.push_back(r);
      placed_volume += sphere_volume(r);
      done = true;
    }
    if (!done)
      throw PackFailure(fmt::format(
          "placed {} of {} spheres (volume fraction {:.3f}) before {} random places for sphere {} (radius {} m) "
          "all overlapped: random insertion does not reach this target (loose random packs jam near 0.3-0.38); "
          "lower the target, enlarge the region, or pack in stages and let them settle",
          s, radii.size(), placed_volume / request.region.volume(), request.attempts_per_sphere, s + 1, r));
  }
  return out;
}

}  // namespace gfem
