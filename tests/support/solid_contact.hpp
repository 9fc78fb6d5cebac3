#pragma once
// Scenarios and measures for the node-to-surface contact tests of solids
// (tests/test_solid_contact.cpp, test_shell_node_contact.cpp,
// test_node_contact_limits.cpp): solid bodies as [[solid_mesh]] boxes, shell
// plates, the momentum and contact force of one body, by its range of nodes.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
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

// Hertz's elastic sphere (radius R, E, nu) pressed on a rigid plane by a
// force F (Johnson, Contact Mechanics, sec. 4.2 and 3.4): E* = E / (1 - nu^2),
// contact radius a = (3 F R / (4 E*))^(1/3), approach delta = a^2 / R of the
// parts remote from the contact, pressure p0 sqrt(1 - r^2 / a^2) with
// p0 = 3 F / (2 pi a^2).
namespace hertz {

struct SphereOnPlane {
  double radius = 0.0, young = 0.0, poisson = 0.0;  // m, Pa, -
  double force = 0.0;                               // N
  double contact_radius = 0.0;                      // m, a
  double approach = 0.0;                            // m, delta
  double peak_pressure = 0.0;                       // Pa, p0
};

inline SphereOnPlane sphere_on_plane(double radius_m, double young_pa, double poisson, double force_n) {
  SphereOnPlane h{radius_m, young_pa, poisson, force_n};
  const double effective = young_pa / (1.0 - poisson * poisson);
  h.contact_radius = std::cbrt(3.0 * force_n * radius_m / (4.0 * effective));
  h.approach = h.contact_radius * h.contact_radius / radius_m;
  h.peak_pressure = 3.0 * force_n / (2.0 * std::numbers::pi * h.contact_radius * h.contact_radius);
  return h;
}

// The force that gives the contact radius a = ratio R: F = 4 E* a^3 / (3 R).
inline SphereOnPlane for_contact_ratio(double radius_m, double young_pa, double poisson, double ratio) {
  const double a = ratio * radius_m;
  return sphere_on_plane(radius_m, young_pa, poisson, 4.0 * young_pa / (1.0 - poisson * poisson) * a * a * a / (3.0 * radius_m));
}

// The same force with Hertz's elliptic pressure spread over another radius
// (what a mesh that spreads the contact does near it): p0 = 3 F / (2 pi a^2).
inline SphereOnPlane spread_over(SphereOnPlane h, double contact_radius_m) {
  h.contact_radius = contact_radius_m;
  h.peak_pressure = 3.0 * h.force / (2.0 * std::numbers::pi * contact_radius_m * contact_radius_m);
  return h;
}

// m: how much nearer the surface's centre the point at depth z on the axis
// comes, -integral_0^z eps_z dz, of the half-space under Hertz's pressure.
// On the axis (Johnson eq. 3.45), with s = z / a:
//   sigma_z = -p0 / (1 + s^2),
//   sigma_r = sigma_theta = p0 (-(1 + nu) (1 - s atan(1/s)) + 1 / (2 (1 + s^2))),
// eps_z = (sigma_z - 2 nu sigma_r) / E, and with the antiderivative
// d/ds [(1 + s^2) atan(1/s) / 2] = s atan(1/s) - 1/2:
//   integral_0^Z (1 - s atan(1/s)) ds = Z / 2 - (1 + Z^2) atan(1/Z) / 2 + pi / 4,
// so compression(z) = (a p0 / E) (atan Z - 2 nu ((1 + nu) (that) - atan(Z) / 2)).
// As z -> infinity it tends to (pi a p0 / (2 E)) (1 - nu^2) = delta: the
// approach of the remote parts.
inline double axial_compression(const SphereOnPlane& h, double depth_m) {
  const double s = depth_m / h.contact_radius, nu = h.poisson;
  const double radial_integral = s / 2.0 - (1.0 + s * s) * std::atan2(1.0, s) / 2.0 + std::numbers::pi / 4.0;
  return h.contact_radius * h.peak_pressure / h.young *
         (std::atan(s) - 2.0 * nu * ((1.0 + nu) * radial_integral - std::atan(s) / 2.0));
}

}  // namespace hertz

}  // namespace gfem::test::solid_contact
