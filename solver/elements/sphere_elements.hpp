#pragma once
// The one-node sphere element of Wang et al. (2006): a node of the store, a
// radius and a material. Its lumped mass and rotary inertia go to its node.
#include <cstdint>
#include <numbers>
#include <vector>

namespace gfem {

struct SphereElements {
  std::vector<std::uint32_t> node;      // index into NodeStore
  std::vector<double> radius;           // m
  std::vector<std::uint16_t> material;  // index into Model::materials

  std::size_t size() const { return node.size(); }
};

inline double sphere_mass(double radius_m, double density_kg_m3) {
  return 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m * density_kg_m3;
}

// Solid sphere: I = 2/5 m r^2 (kg m2).
inline double sphere_rotary_inertia(double mass_kg, double radius_m) {
  return 0.4 * mass_kg * radius_m * radius_m;
}

}  // namespace gfem
