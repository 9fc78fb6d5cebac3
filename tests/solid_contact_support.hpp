#pragma once
// Scenarios and measures for the node-to-surface contact tests of solids
// (tests/test_solid_contact.cpp, test_shell_node_contact.cpp,
// test_node_contact_limits.cpp): solid bodies as [[solid_mesh]] boxes, shell
// plates, the momentum and contact force of one body, by its range of nodes.
#include <fmt/format.h>

#include <string>

#include "scenarios/scenario.hpp"
#include "solver/node_store.hpp"

namespace gfem::test::solid_contact {

// One material "rubber" (E, nu = 0, rho) and its interaction with itself
// (the node-to-surface law uses its friction and restitution only).
inline std::string rubber_toml(double young_pa, double density, double friction, double restitution) {
  return fmt::format(R"(
[[material]]
name = "rubber"
young = {}
poisson = 0.0
density = {}

[[interaction]]
materials = ["rubber", "rubber"]
normal = "hertz"
restitution = {}
friction = {}
)",
                     young_pa, density, restitution, friction);
}

// A [[solid_mesh]] box of rubber: name, corner, size and element size (m),
// initial velocity (m/s); `extra` lines go into the table (supports after).
inline std::string box_toml(const std::string& name, const Vec3& corner, const Vec3& size, double element_size,
                            const Vec3& velocity, const std::string& extra = "") {
  return fmt::format(R"(
[[solid_mesh]]
name = "{}"
shape = "box"
material = "rubber"
corner = [{}, {}, {}]
size = [{}, {}, {}]
element_size = {}
velocity = [{}, {}, {}]
{})",
                     name, corner.x(), corner.y(), corner.z(), size.x(), size.y(), size.z(), element_size,
                     velocity.x(), velocity.y(), velocity.z(), extra);
}

// A [[shell_mesh]] plate of rubber: name, corner, edges, thickness and
// element size (m).
inline std::string plate_toml(const std::string& name, const Vec3& corner, const Vec3& edge_a, const Vec3& edge_b,
                              double thickness, double element_size) {
  return fmt::format(R"(
[[shell_mesh]]
name = "{}"
shape = "plate"
material = "rubber"
thickness = {}
element_size = {}
corner = [{}, {}, {}]
edge_a = [{}, {}, {}]
edge_b = [{}, {}, {}]
)",
                     name, thickness, element_size, corner.x(), corner.y(), corner.z(), edge_a.x(), edge_a.y(),
                     edge_a.z(), edge_b.x(), edge_b.y(), edge_b.z());
}

// The nodes of one wall or solid of a scenario (its WallSource range).
struct Body {
  std::uint32_t first = 0, count = 0;
};
inline Body body_of(const Scenario& s, std::size_t wall) { return {s.walls.at(wall).first_node, s.walls.at(wall).node_count}; }

inline double mass_of(const NodeStore& nodes, Body b) {
  double m = 0.0;
  for (std::uint32_t v = b.first; v < b.first + b.count; ++v) m += nodes.mass[v];
  return m;
}
// kg m/s, with the half-step velocities v(n - 1/2).
inline Vec3 momentum_of(const NodeStore& nodes, Body b) {
  Vec3 p = Vec3::Zero();
  for (std::uint32_t v = b.first; v < b.first + b.count; ++v) p += nodes.mass[v] * nodes.velocity[v];
  return p;
}
inline Vec3 centre_of_mass(const NodeStore& nodes, Body b) {
  Vec3 x = Vec3::Zero();
  for (std::uint32_t v = b.first; v < b.first + b.count; ++v) x += nodes.mass[v] * nodes.position[v];
  return x / mass_of(nodes, b);
}
// N, the sum of the contact forces on the body's nodes this step.
inline Vec3 contact_force_on(const NodeStore& nodes, Body b) {
  Vec3 f = Vec3::Zero();
  for (std::uint32_t v = b.first; v < b.first + b.count; ++v) f += nodes.contact_force[v];
  return f;
}

}  // namespace gfem::test::solid_contact
