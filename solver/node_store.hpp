#pragma once
// One store for every node of every element kind (docs/architecture.md,
// "The model").
// Structure of arrays: each field is its own contiguous array indexed by node.
#include <cstdint>
#include <vector>

#include "solver/global_id.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// Bit mask of fixed degrees of freedom: bits 0-2 translations x, y, z,
// bits 3-5 rotations about x, y, z.
using DofMask = std::uint8_t;
inline constexpr DofMask kAllDofsFree = 0;
inline constexpr DofMask kAllDofsFixed = 0x3f;

struct NodeStore {
  // Per-step state.
  std::vector<Vec3> position;          // m, at step n
  std::vector<Vec3> velocity;          // m/s, at step n - 1/2 (central difference)
  std::vector<Vec3> angular_velocity;  // rad/s, at step n - 1/2
  std::vector<Vec3> force;             // N, total of contacts and elements at step n
  std::vector<Vec3> torque;            // N m
  std::vector<Vec3> contact_force;     // N, the contact part of `force` (for probes)

  // Setup data, constant during a run.
  std::vector<double> mass;            // kg, lumped
  std::vector<double> rotary_inertia;  // kg m2, lumped, isotropic (0: no rotations)
  std::vector<DofMask> fixed;

  // The node's stable global id (solver/global_id.hpp), moved with its data
  // by any renumbering; next_id is the id the next node gets.
  std::vector<GlobalId> id;
  GlobalId next_id = 0;

  std::size_t size() const { return position.size(); }

  // Appends a free node at rest and returns its index.
  std::size_t add(const Vec3& x, double mass_kg, double inertia_kg_m2) {
    const GlobalId new_id = take_id(next_id);  // first: it may throw
    position.push_back(x);
    velocity.push_back(Vec3::Zero());
    angular_velocity.push_back(Vec3::Zero());
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    contact_force.push_back(Vec3::Zero());
    mass.push_back(mass_kg);
    rotary_inertia.push_back(inertia_kg_m2);
    fixed.push_back(kAllDofsFree);
    id.push_back(new_id);
    return position.size() - 1;
  }
};

}  // namespace gfem
