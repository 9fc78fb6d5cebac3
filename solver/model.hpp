#pragma once
// Everything the step needs to know about the system: the node store, the
// element arrays, rigid walls, materials and their contact laws.
#include <vector>

#include "solver/facets.hpp"
#include "solver/contact/interaction_table.hpp"
#include "solver/material.hpp"
#include "solver/node_store.hpp"
#include "solver/plane.hpp"
#include "solver/elements/shell_elements.hpp"
#include "solver/elements/sphere_elements.hpp"

namespace gfem {

struct Model {
  NodeStore nodes;
  SphereElements spheres;
  std::vector<Plane> planes;
  ShellElements shells;
  Facets facets;  // wall surfaces spheres touch
  std::vector<Material> materials;
  InteractionTable interactions;
  Vec3 gravity = Vec3::Zero();  // m/s2
  // Constant external loads: point forces (N) and moments (N m) on nodes,
  // sorted by node, one entry per node; and a follower pressure (Pa, along
  // each element's +e3 normal) per shell element (empty: none).
  struct PointLoad {
    std::uint32_t node = 0;
    Vec3 force = Vec3::Zero();
    Vec3 moment = Vec3::Zero();
  };
  std::vector<PointLoad> point_loads;
  std::vector<double> shell_pressure;
  double mass_damping = 0.0;    // alpha of C = alpha M, 1/s

  // Adds a sphere element with its own node, each with a new global id;
  // returns the sphere's index (its position in the arrays).
  std::size_t add_sphere(const Vec3& position, double radius_m, std::uint16_t material_index) {
    const GlobalId id = take_id(spheres.next_id);  // first: it may throw
    const double mass = sphere_mass(radius_m, materials.at(material_index).density);
    const std::size_t node = nodes.add(position, mass, sphere_rotary_inertia(mass, radius_m));
    spheres.node.push_back(static_cast<std::uint32_t>(node));
    spheres.radius.push_back(radius_m);
    spheres.material.push_back(material_index);
    spheres.id.push_back(id);
    return spheres.size() - 1;
  }
};

}  // namespace gfem
