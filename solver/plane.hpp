#pragma once
// A rigid analytic wall: particles live on the side its unit normal points to.
#include <cstdint>

#include "solver/vec3.hpp"

namespace gfem {

struct Plane {
  Vec3 point = Vec3::Zero();          // m, any point on the plane
  Vec3 normal = Vec3::UnitZ();        // unit, towards the particles
  std::uint16_t material = 0;
  // A moving plane's (solver/wall_motion.hpp, placed each step): the
  // velocity of `point` and the spin over the step. A plane at rest is not
  // `moving`, and its contacts take none of this into account.
  bool moving = false;
  Vec3 velocity = Vec3::Zero();  // m/s
  Vec3 spin = Vec3::Zero();      // rad/s

  // m/s: the plane's velocity at x (a point on or near it).
  Vec3 velocity_at(const Vec3& x) const { return velocity + spin.cross(x - point); }

  double signed_distance(const Vec3& x) const { return (x - point).dot(normal); }
};

}  // namespace gfem
