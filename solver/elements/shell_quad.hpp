#pragma once
// The Belytschko-Lin-Tsay four-node shell (CMAME 42, 1984) with physical
// hourglass stabilisation; the derivation is in docs/shells.md.
//
// Local frame: e3 = (d13 x d24)/|d13 x d24| from the diagonals, e1 = edge 1-2
// made orthogonal to e3, e2 = e3 x e1. Kinematics (Mindlin): the in-plane
// displacement at height z is u0 + z (theta x e3) = u0 + z (theta_y, -theta_x),
// so kappa_xx = d theta_y/dx, kappa_yy = -d theta_x/dy,
// 2 kappa_xy = d theta_y/dy - d theta_x/dx, gamma_xz = dw/dx + theta_y,
// gamma_yz = dw/dy - theta_x. One in-plane point (the centre) for the
// membrane, bending and transverse shear; hourglass modes stabilised by the
// generalised strains 8..13 (see ShellResultant). No drilling stiffness.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "solver/elements/element_kind.hpp"
#include "solver/failure_record.hpp"
#include "solver/material.hpp"
#include "solver/node_store.hpp"
#include "solver/elements/shell_elements.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// Geometry of one element in its local frame.
struct ShellGeometry {
  Mat3 rotation;                           // rows e1, e2, e3: local = rotation * global
  std::array<Eigen::Vector2d, 4> corner;   // m, local in-plane coordinates about the centroid
  std::array<double, 4> warp{};            // m, local z of the corners (off the mean plane)
  double area = 0.0;                       // m2, |d13 x d24| / 2
  std::array<double, 4> b1{}, b2{};        // 1/m, dN_I/dx and dN_I/dy at the centre
  std::array<double, 4> gamma{};           // -, hourglass vector (orthogonal to linear fields)
  Eigen::Vector2d x_xi, x_eta;             // m, dx/dxi and dx/deta at the centre
  bool inverted = false;                   // a corner angle >= 180 deg or a degenerate element
};
ShellGeometry shell_geometry(const std::array<Vec3, 4>& corner_position_m);

// Generalised strains (15) from local nodal DOFs (24: per node ux, uy, uz,
// theta_x, theta_y, theta_z); rows in ShellResultant order.
using ShellStrainMatrix = Eigen::Matrix<double, kShellResultantCount, 24>;
// Resultant = material * strain (rows 0-7 per unit area, rows 8-14 per element).
using ShellMaterialMatrix = Eigen::Matrix<double, kShellResultantCount, kShellResultantCount>;
using ShellResultantVector = Eigen::Matrix<double, kShellResultantCount, 1>;
using ShellDofVector = Eigen::Matrix<double, 24, 1>;

struct ShellOperator {
  ShellStrainMatrix strain;        // B
  ShellMaterialMatrix material;    // C
  ShellResultantVector weight;     // area for rows 0-7, 1 for the hourglass and drilling rows
};
// B, C and the weights W: internal local force = B^T W sigma, stiffness B^T W C B.
ShellOperator shell_operator(const ShellGeometry& g, double thickness_m, const Material& m);

// The same operator applied without forming it, for one element: the
// double instance of the templates the explicit kernel runs on four elements
// at a time (shell_kinematics.hpp). B is 15 x 24 with about 100 non-zeros and
// C is block-diagonal; the tests hold these to the dense forms above.
ShellResultantVector shell_strain_times(const ShellGeometry& g, const ShellDofVector& v);         // B v
ShellDofVector shell_strain_transpose_times(const ShellGeometry& g, const ShellResultantVector& s);  // B^T s
ShellResultantVector shell_material_times(const ShellGeometry& g, double thickness_m, const Material& m,
                                          const ShellResultantVector& strain);                    // C e

// The elastic strain energy of one element (J): 1/2 sigma . W C^-1 sigma over
// its 15 generalised stresses (ShellResultant; W the area for the membrane,
// bending and shear rows, 1 for the hourglass and drilling rows), C the
// material matrix on the geometry g. For the linear elastic resultants this
// is 1/2 e . W C e, the energy whose gradient is the internal force.
double shell_strain_energy(const ShellGeometry& g, double thickness_m, const Material& m, const ShellState& state);

// Adds rho t A / 4 to each corner node's mass and m (A/8 + t^2/12) to its
// rotary inertia (docs/shells.md: keeps the rotational DOFs inside the
// translational stable step). Accumulates: nodes are shared.
void add_shell_lumped_mass(const ShellElements& shells, const std::vector<Material>& materials, NodeStore& nodes);

// Corner loads to ADD to the nodes, global frame, one record per element.
// The shell kind's names for the generic records (solver/elements/element_kind.hpp).
using ShellCornerLoads = CornerLoads<4>;
using ShellTally = ElementTally;

// Updates the resultants of elements [begin, end) from the velocities at
// t(n-1/2) (strain rates on the mid-step geometry x(n) - dt/2 v(n-1/2)) and
// writes minus the internal forces on the geometry x(n) into out (sized by the
// caller to shells.size()).
ShellTally shell_internal_forces(ShellElements& shells, const std::vector<Material>& materials,
                                 const NodeStore& nodes, double dt_s, std::size_t begin, std::size_t end,
                                 ShellCornerLoads& out);

// Follower pressure (Pa, positive along the current normal e3): p A / 4 per
// corner, for elements [begin, end); writes only out.force (moments zeroed).
void shell_pressure_loads(const ShellElements& shells, const NodeStore& nodes, double pressure_pa,
                          std::size_t begin, std::size_t end, ShellCornerLoads& out);

// Adds the follower pressure of each element (pressure_pa[e], Pa, along the
// current normal e3; 0: none) to out.force, p A / 4 per corner.
void add_shell_pressure_loads(const ShellElements& shells, const NodeStore& nodes,
                              const std::vector<double>& pressure_pa, std::size_t begin, std::size_t end,
                              ShellCornerLoads& out);

// L_s / c of one element, L_s = area / longest edge, c = sqrt(E / (rho (1 - nu^2))) (s).
double shell_element_stable_step(const ShellElements& shells, std::size_t element, const std::vector<Material>& materials,
                                 const NodeStore& nodes);
// min over elements of shell_element_stable_step (s).
double shell_stable_time_step(const ShellElements& shells, const std::vector<Material>& materials,
                              const NodeStore& nodes);

struct ShellStress {
  std::array<double, 3> membrane{};   // N/m: Nxx, Nyy, Nxy (local frame)
  std::array<double, 3> bending{};    // N m/m: Mxx, Myy, Mxy
  std::array<double, 3> von_mises{};  // Pa: bottom (z = -t/2), middle, top (z = +t/2) surface
};
ShellStress shell_stress(const ShellElements& shells, std::size_t element, const std::vector<Material>& materials);

}  // namespace gfem
