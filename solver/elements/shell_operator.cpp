// Geometry, strain operator and material matrix of the Belytschko-Lin-Tsay
// quad; shared by the explicit kernel (shell_quad.cpp) and the linear
// stiffness (shell_stiffness.cpp), so that both are the same element.
#include <cmath>

#include <Eigen/Cholesky>

#include "solver/elements/shell_kinematics.hpp"
#include "solver/elements/shell_quad.hpp"

namespace gfem {

namespace {

shell::Frame<double> frame_of(const ShellGeometry& g) {
  shell::Frame<double> f;
  f.e1 = {g.rotation(0, 0), g.rotation(0, 1), g.rotation(0, 2)};
  f.e2 = {g.rotation(1, 0), g.rotation(1, 1), g.rotation(1, 2)};
  f.e3 = {g.rotation(2, 0), g.rotation(2, 1), g.rotation(2, 2)};
  for (int i = 0; i < 4; ++i) {
    f.cx[i] = g.corner[i].x();
    f.cy[i] = g.corner[i].y();
    f.warp[i] = g.warp[i];
    f.b1[i] = g.b1[i];
    f.b2[i] = g.b2[i];
    f.gamma[i] = g.gamma[i];
  }
  f.area = g.area;
  f.xi_x = g.x_xi.x();
  f.xi_y = g.x_xi.y();
  f.eta_x = g.x_eta.x();
  f.eta_y = g.x_eta.y();
  f.inverted = g.inverted;
  return f;
}

}  // namespace

ShellGeometry shell_geometry(const std::array<Vec3, 4>& x) {
  Vec3Of<double> corner[4];
  for (int i = 0; i < 4; ++i) corner[i] = {x[i].x(), x[i].y(), x[i].z()};
  const shell::Frame<double> f = shell::frame(corner);
  ShellGeometry g;
  g.rotation << f.e1.x, f.e1.y, f.e1.z, f.e2.x, f.e2.y, f.e2.z, f.e3.x, f.e3.y, f.e3.z;
  for (int i = 0; i < 4; ++i) {
    g.corner[i] = Eigen::Vector2d(f.cx[i], f.cy[i]);
    g.warp[i] = f.warp[i];
    g.b1[i] = f.b1[i];
    g.b2[i] = f.b2[i];
    g.gamma[i] = f.gamma[i];
  }
  g.area = f.area;
  g.x_xi = Eigen::Vector2d(f.xi_x, f.xi_y);
  g.x_eta = Eigen::Vector2d(f.eta_x, f.eta_y);
  g.inverted = f.inverted;
  return g;
}

namespace {

using shell::rx;
using shell::ry;
using shell::rz;
using shell::ux;
using shell::uy;
using shell::uz;

// Adds s times the covariant transverse shear strain of edge i -> j (MITC4
// tying point at the edge midpoint): (1/2) [w_j - w_i + phi_mid . (x_j - x_i)],
// phi = (theta_y, -theta_x), phi_mid the mean of the two end nodes.
void add_edge_shear(ShellStrainMatrix& b, int row, double s, const ShellGeometry& g, int i, int j) {
  const Eigen::Vector2d d = g.corner[j] - g.corner[i];
  b(row, uz(j)) += 0.5 * s;
  b(row, uz(i)) -= 0.5 * s;
  for (int k : {i, j}) {
    b(row, ry(k)) += 0.25 * s * d.x();
    b(row, rx(k)) -= 0.25 * s * d.y();
  }
}

Eigen::Matrix3d plane_stress(double nu) {
  Eigen::Matrix3d q;
  q << 1.0, nu, 0.0, nu, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - nu);
  return q / (1.0 - nu * nu);
}

ShellMaterialMatrix shell_material_matrix(const ShellGeometry& g, double t, const Material& m) {
  const double e = m.young, nu = m.poisson, shear = kShellShearFactor * m.shear_modulus() * t;
  const shell::HourglassShape<double> h = shell::hourglass_shape(frame_of(g));
  Eigen::Matrix2d mode;
  mode << h.mode_xx, h.mode_xy, h.mode_xy, h.mode_yy;
  ShellMaterialMatrix c = ShellMaterialMatrix::Zero();
  c.block<3, 3>(kShellMembrane, kShellMembrane) = e * t * plane_stress(nu);
  c.block<3, 3>(kShellBending, kShellBending) = e * t * t * t / 12.0 * plane_stress(nu);
  c(kShellShear, kShellShear) = shear;
  c(kShellShear + 1, kShellShear + 1) = shear;
  c.block<2, 2>(kShellMembraneHourglass, kShellMembraneHourglass) = e * t * mode;
  c.block<2, 2>(kShellBendingHourglass, kShellBendingHourglass) = e * t * t * t / 12.0 * mode;
  c(kShellShearHourglass, kShellShearHourglass) = shear * h.shear_xi;
  c(kShellShearHourglass + 1, kShellShearHourglass + 1) = shear * h.shear_eta;
  c(kShellDrilling, kShellDrilling) = kShellDrillingModulus * m.shear_modulus() * t * g.area;
  return c;
}

}  // namespace

ShellOperator shell_operator(const ShellGeometry& g, double t, const Material& m) {
  ShellOperator op;
  ShellStrainMatrix& b = op.strain;
  b.setZero();
  for (int i = 0; i < 4; ++i) {
    const double b1 = g.b1[i], b2 = g.b2[i], gi = g.gamma[i];
    b(kShellMembrane + 0, ux(i)) = b1;  // eps_xx
    b(kShellMembrane + 1, uy(i)) = b2;  // eps_yy
    b(kShellMembrane + 2, ux(i)) = b2;  // 2 eps_xy
    b(kShellMembrane + 2, uy(i)) = b1;
    b(kShellBending + 0, ry(i)) = b1;   // kappa_xx
    b(kShellBending + 1, rx(i)) = -b2;  // kappa_yy
    b(kShellBending + 2, ry(i)) = b2;   // 2 kappa_xy
    b(kShellBending + 2, rx(i)) = -b1;
    b(kShellMembraneHourglass + 0, ux(i)) = gi;
    b(kShellMembraneHourglass + 1, uy(i)) = gi;
    b(kShellBendingHourglass + 0, ry(i)) = gi;   // phi_x = theta_y
    b(kShellBendingHourglass + 1, rx(i)) = -gi;  // phi_y = -theta_x
    b(kShellDrilling, rz(i)) = 0.25;              // mean theta_z - (dv/dx - du/dy) / 2
    b(kShellDrilling, uy(i)) = -0.5 * b1;
    b(kShellDrilling, ux(i)) = 0.5 * b2;
  }
  // Transverse shear from the assumed (MITC4, Bathe-Dvorkin) covariant field
  // tied at the edge midpoints. Centre value: the mean of opposite tying
  // points, turned Cartesian by J^-T at the centre. On a parallelogram this is
  // BLT's dw/dx + (1/4) sum theta_y exactly; on a trapezoid BLT's nodal mean
  // of the rotations fails the Kirchhoff (constant curvature) patch and locks
  // (docs/shells.md: MacNeal-Harder out-of-plane on trapezoids 0.016 instead
  // of 0.43), the edge form does not.
  ShellStrainMatrix covariant = ShellStrainMatrix::Zero();  // rows 0, 1: mean e_xi, e_eta
  add_edge_shear(covariant, 0, 0.5, g, 0, 1);
  add_edge_shear(covariant, 0, 0.5, g, 3, 2);
  add_edge_shear(covariant, 1, 0.5, g, 0, 3);
  add_edge_shear(covariant, 1, 0.5, g, 1, 2);
  const double det = g.x_xi.x() * g.x_eta.y() - g.x_xi.y() * g.x_eta.x();  // = A / 4
  b.row(kShellShear) = (g.x_eta.y() * covariant.row(0) - g.x_xi.y() * covariant.row(1)) / det;        // gamma_xz
  b.row(kShellShear + 1) = (-g.x_eta.x() * covariant.row(0) + g.x_xi.x() * covariant.row(1)) / det;   // gamma_yz
  // Its gradients across the element: half the difference of opposite tying
  // points (edges 4-3 minus 1-2, 2-3 minus 1-4).
  add_edge_shear(b, kShellShearHourglass + 0, 0.5, g, 3, 2);
  add_edge_shear(b, kShellShearHourglass + 0, -0.5, g, 0, 1);
  add_edge_shear(b, kShellShearHourglass + 1, 0.5, g, 1, 2);
  add_edge_shear(b, kShellShearHourglass + 1, -0.5, g, 0, 3);

  // Warping: a corner z_I off the mean plane is tied rigidly (through its own
  // rotation) to its projection, whose in-plane motion the strains see:
  // u_proj = u - z theta_y, v_proj = v + z theta_x. A rigid rotation of a
  // warped element then moves the projections rigidly too and strains nothing.
  for (int i = 0; i < 4; ++i) {
    b.col(ry(i)) -= g.warp[i] * b.col(ux(i));
    b.col(rx(i)) += g.warp[i] * b.col(uy(i));
  }

  op.material = shell_material_matrix(g, t, m);
  op.weight.setOnes();
  op.weight.head<8>().setConstant(g.area);
  return op;
}

ShellResultantVector shell_strain_times(const ShellGeometry& g, const ShellDofVector& v) {
  double dofs[24], e[kShellResultantCount];
  for (int k = 0; k < 24; ++k) dofs[k] = v[k];
  shell::strain(frame_of(g), dofs, e);
  return Eigen::Map<const ShellResultantVector>(e);
}

ShellDofVector shell_strain_transpose_times(const ShellGeometry& g, const ShellResultantVector& s) {
  double resultant[kShellResultantCount], f[24];
  for (std::size_t k = 0; k < kShellResultantCount; ++k) resultant[k] = s[k];
  shell::strain_transpose(frame_of(g), resultant, f);
  return Eigen::Map<const ShellDofVector>(f);
}

ShellResultantVector shell_material_times(const ShellGeometry& g, double t, const Material& m,
                                          const ShellResultantVector& strain) {
  double e[kShellResultantCount], r[kShellResultantCount];
  for (std::size_t k = 0; k < kShellResultantCount; ++k) e[k] = strain[k];
  shell::material(frame_of(g), shell::Moduli<double>{m.young, m.poisson, t}, e, r);
  return Eigen::Map<const ShellResultantVector>(r);
}

double shell_strain_energy(const ShellGeometry& g, double t, const Material& m, const ShellState& state) {
  // The state is C times the generalised strain (linear elastic rate form,
  // integrated from the unstrained start), so the strain is C^-1 times it and
  // U = 1/2 sigma . W C^-1 sigma. LDLT's solve treats a zero pivot as a zero
  // stiffness: a mode the element does not resist holds no energy.
  const ShellResultantVector sigma = Eigen::Map<const ShellResultantVector>(state.resultant.data());
  const ShellResultantVector strain = shell_material_matrix(g, t, m).ldlt().solve(sigma);
  double energy = 0.0;
  for (std::size_t k = 0; k < kShellResultantCount; ++k)
    energy += (k < kShellMembraneHourglass ? g.area : 1.0) * sigma[k] * strain[k];
  return 0.5 * energy;
}

}  // namespace gfem
