#pragma once
// The one-node sphere element of Wang et al. (2006): a node of the store, a
// radius and a material. Its lumped mass and rotary inertia go to its node.
#include <cstdint>
#include <numbers>
#include <vector>

#include "solver/global_id.hpp"

namespace gfem {

struct SphereElements {
  std::vector<std::uint32_t> node;      // index into NodeStore
  std::vector<double> radius;           // m
  std::vector<std::uint16_t> material;  // index into Model::materials
  // The sphere's stable global id, kept through renumberings; next_id is the
  // id of the next sphere. Separate from its node's id: element ids and node
  // ids are separate spaces in FE (a shell's four nodes have ids, so does
  // the shell), sphere ids stay dense from 0 in creation order whatever
  // walls were made before them, so they equal today's positions and the
  // pair keys keep their values (a format 3 checkpoint's keys read as they
  // are), and detection reads a sphere's id without going through its node.
  std::vector<GlobalId> id;
  GlobalId next_id = 0;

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
