#pragma once
// Structured shell meshes for the tests, and the serial glue (gather, load
// vectors) the shell tests share.
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "solver/elements/element_kinds.hpp"
#include "solver/integration/central_difference.hpp"
#include "solver/material.hpp"
#include "solver/node_store.hpp"
#include "solver/elements/shell_quad.hpp"
#include "solver/elements/shell_stiffness.hpp"

namespace gfem::test {

struct ShellMesh {
  NodeStore nodes;
  ElementArrays elements;  // the shell quads: shell_elements(mesh)
  std::vector<Material> materials;
  std::size_t nx = 0, ny = 0;  // elements; node (i, j) is j (nx + 1) + i
  std::uint32_t node(std::size_t i, std::size_t j) const { return static_cast<std::uint32_t>(j * (nx + 1) + i); }
};

// Flat plate [0, lx] x [0, ly] in z = 0, nx x ny elements, normal +z.
inline ShellMesh rectangular_plate(double lx, double ly, std::size_t nx, std::size_t ny, double thickness_m,
                                   const Material& material) {
  ShellMesh m;
  m.nx = nx;
  m.ny = ny;
  m.materials = {material};
  for (std::size_t j = 0; j <= ny; ++j)
    for (std::size_t i = 0; i <= nx; ++i)
      m.nodes.add(Vec3(lx * double(i) / double(nx), ly * double(j) / double(ny), 0.0), 0.0, 0.0);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i)
      gfem::shell_elements(m).add({m.node(i, j), m.node(i + 1, j), m.node(i + 1, j + 1), m.node(i, j + 1)}, thickness_m, 0);
  add_shell_lumped_mass(gfem::shell_elements(m), m.materials, m.nodes);
  return m;
}

// A quarter of the Scordelis-Lo roof: axis along y, crown at x = 0, z = R;
// i runs along the arc (phi = 0 .. half_angle, x = R sin phi, z = R cos phi),
// j along the axis (y = 0 diaphragm .. half_length midspan).
inline ShellMesh cylinder_quarter(double radius, double half_length, double half_angle_rad, std::size_t n_arc,
                                  std::size_t n_axis, double thickness_m, const Material& material) {
  ShellMesh m;
  m.nx = n_arc;
  m.ny = n_axis;
  m.materials = {material};
  for (std::size_t j = 0; j <= n_axis; ++j)
    for (std::size_t i = 0; i <= n_arc; ++i) {
      const double phi = half_angle_rad * double(i) / double(n_arc);
      m.nodes.add(Vec3(radius * std::sin(phi), half_length * double(j) / double(n_axis), radius * std::cos(phi)),
                  0.0, 0.0);
    }
  // Counter-clockwise seen from outside (+radial): edge 1-2 along the arc.
  for (std::size_t j = 0; j < n_axis; ++j)
    for (std::size_t i = 0; i < n_arc; ++i)
      gfem::shell_elements(m).add({m.node(i, j), m.node(i + 1, j), m.node(i + 1, j + 1), m.node(i, j + 1)}, thickness_m, 0);
  add_shell_lumped_mass(gfem::shell_elements(m), m.materials, m.nodes);
  return m;
}

// A strip of length L along x and width b, its cross-section turned about x
// from 0 at x = 0 to twist_rad at x = L (MacNeal-Harder's twisted beam for
// twist = pi/2; flat for 0): node (i, j) at (x, s cos phi, s sin phi),
// s = -b/2 .. b/2, phi = twist x / L.
inline ShellMesh twisted_strip(double length, double width, double twist_rad, std::size_t n_length,
                               std::size_t n_width, double thickness_m, const Material& material) {
  ShellMesh m;
  m.nx = n_length;
  m.ny = n_width;
  m.materials = {material};
  for (std::size_t j = 0; j <= n_width; ++j)
    for (std::size_t i = 0; i <= n_length; ++i) {
      const double x = length * double(i) / double(n_length), s = width * (double(j) / double(n_width) - 0.5);
      const double phi = twist_rad * x / length;
      m.nodes.add(Vec3(x, s * std::cos(phi), s * std::sin(phi)), 0.0, 0.0);
    }
  for (std::size_t j = 0; j < n_width; ++j)
    for (std::size_t i = 0; i < n_length; ++i)
      gfem::shell_elements(m).add({m.node(i, j), m.node(i + 1, j), m.node(i + 1, j + 1), m.node(i, j + 1)}, thickness_m, 0);
  add_shell_lumped_mass(gfem::shell_elements(m), m.materials, m.nodes);
  return m;
}

// Sums corner loads into nodes.force / nodes.torque (serial gather).
inline void gather(const ShellElements& shells, const ShellCornerLoads& loads, NodeStore& nodes, bool add = false) {
  if (!add)
    for (std::size_t v = 0; v < nodes.size(); ++v) {
      nodes.force[v].setZero();
      nodes.torque[v].setZero();
    }
  for (std::size_t e = 0; e < shells.size(); ++e)
    for (int i = 0; i < 4; ++i) {
      nodes.force[shells.nodes[e][i]] += loads.force[e][i];
      nodes.torque[shells.nodes[e][i]] += loads.moment[e][i];
    }
}

// A load vector of 6 DOFs per node from a uniform pressure or area load.
inline Eigen::VectorXd pressure_load_vector(const ShellMesh& m, double pressure_pa) {
  ShellCornerLoads loads;
  loads.resize(gfem::shell_elements(m).size());
  shell_pressure_loads(gfem::shell_elements(m), m.nodes, pressure_pa, 0, gfem::shell_elements(m).size(), loads);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * m.nodes.size());
  for (std::size_t e = 0; e < gfem::shell_elements(m).size(); ++e)
    for (int i = 0; i < 4; ++i) f.segment<3>(6 * gfem::shell_elements(m).nodes[e][i]) += loads.force[e][i];
  return f;
}

inline double plate_rigidity(const Material& m, double t) {
  return m.young * t * t * t / (12.0 * (1.0 - m.poisson * m.poisson));
}

}  // namespace gfem::test
