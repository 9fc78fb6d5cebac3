#pragma once
// A rigid analytic wall: particles live on the side its unit normal points to.
#include <cstdint>

#include "solver/vec3.hpp"

namespace gfem {

struct Plane {
  Vec3 point = Vec3::Zero();          // m, any point on the plane
  Vec3 normal = Vec3::UnitZ();        // unit, towards the particles
  std::uint16_t material = 0;

  double signed_distance(const Vec3& x) const { return (x - point).dot(normal); }
};

}  // namespace gfem
