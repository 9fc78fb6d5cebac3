// Geometry, strain operator and material matrix of the Belytschko-Lin-Tsay
// quad; shared by the explicit kernel (shell_quad.cpp) and the linear
// stiffness (shell_stiffness.cpp), so that both are the same element.
#include <cmath>

#include "solver/shell_quad.hpp"

namespace gfem {

ShellGeometry shell_geometry(const std::array<Vec3, 4>& x) {
  ShellGeometry g;
  const Vec3 normal = (x[2] - x[0]).cross(x[3] - x[1]);
  const double twice_area = normal.norm();
  const Vec3 e3 = normal / twice_area;
  Vec3 e1 = x[1] - x[0];
  e1 -= e1.dot(e3) * e3;
  e1.normalize();
  const Vec3 e2 = e3.cross(e1);
  g.rotation.row(0) = e1.transpose();
  g.rotation.row(1) = e2.transpose();
  g.rotation.row(2) = e3.transpose();
  const Vec3 centroid = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  for (int i = 0; i < 4; ++i) {
    g.corner[i] = Eigen::Vector2d(e1.dot(x[i] - centroid), e2.dot(x[i] - centroid));
    g.warp[i] = e3.dot(x[i] - centroid);
  }
  g.area = 0.5 * twice_area;

  // Centre derivatives of the bilinear shape functions (BLT eq. for B1, B2).
  const auto& c = g.corner;
  const double inv = 1.0 / twice_area;
  g.b1 = {inv * (c[1].y() - c[3].y()), inv * (c[2].y() - c[0].y()), inv * (c[3].y() - c[1].y()),
          inv * (c[0].y() - c[2].y())};
  g.b2 = {inv * (c[3].x() - c[1].x()), inv * (c[0].x() - c[2].x()), inv * (c[1].x() - c[3].x()),
          inv * (c[2].x() - c[0].x())};
  // Flanagan-Belytschko hourglass vector: h minus its linear part, so that a
  // linear field (rigid motion, constant strain) has no hourglass component.
  const std::array<double, 4> h{1.0, -1.0, 1.0, -1.0};
  double hx = 0.0, hy = 0.0;
  for (int i = 0; i < 4; ++i) {
    hx += h[i] * c[i].x();
    hy += h[i] * c[i].y();
  }
  for (int i = 0; i < 4; ++i) g.gamma[i] = 0.25 * (h[i] - hx * g.b1[i] - hy * g.b2[i]);
  g.x_xi = 0.25 * (-c[0] + c[1] + c[2] - c[3]);
  g.x_eta = 0.25 * (-c[0] - c[1] + c[2] + c[3]);

  // Convex and non-degenerate: every corner turns counter-clockwise.
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d next = c[(i + 1) % 4] - c[i], prev = c[(i + 3) % 4] - c[i];
    if (next.x() * prev.y() - next.y() * prev.x() <= 1e-12 * twice_area) g.inverted = true;
  }
  if (!(twice_area > 0.0) || !std::isfinite(twice_area)) g.inverted = true;
  return g;
}

namespace {

// DOF columns of node i in the 24-vector.
constexpr int ux(int i) { return 6 * i; }
constexpr int uy(int i) { return 6 * i + 1; }
constexpr int uz(int i) { return 6 * i + 2; }
constexpr int rx(int i) { return 6 * i + 3; }
constexpr int ry(int i) { return 6 * i + 4; }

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

  const double e = m.young, nu = m.poisson, shear = kShellShearFactor * m.shear_modulus() * t;
  ShellMaterialMatrix& c = op.material;
  c.setZero();
  c.block<3, 3>(kShellMembrane, kShellMembrane) = e * t * plane_stress(nu);
  c.block<3, 3>(kShellBending, kShellBending) = e * t * t * t / 12.0 * plane_stress(nu);
  c(kShellShear, kShellShear) = shear;
  c(kShellShear + 1, kShellShear + 1) = shear;
  // Hourglass: the energy of the xi*eta displacement mode u = q xi eta with
  // only its normal strains along xi and eta kept (the shear strain of the
  // mode is the parasitic one that locks), uniaxial modulus E: exact for pure
  // in-plane bending of a rectangle (docs/shells.md). Bending: the same for
  // every layer z, integrated through the thickness (t^3/12 instead of t).
  const double lxi2 = g.x_xi.squaredNorm(), leta2 = g.x_eta.squaredNorm();
  const Eigen::Matrix2d mode = (g.area / 3.0) * (g.x_xi * g.x_xi.transpose() / (lxi2 * lxi2) +
                                                 g.x_eta * g.x_eta.transpose() / (leta2 * leta2));
  c.block<2, 2>(kShellMembraneHourglass, kShellMembraneHourglass) = e * t * mode;
  c.block<2, 2>(kShellBendingHourglass, kShellBendingHourglass) = e * t * t * t / 12.0 * mode;
  // Shear: kappa G t times the integral of the linear part of the assumed
  // shear, grad(xi) eta Delta_xi + grad(eta) xi Delta_eta, squared over the
  // element: (A/3) (g^11 Delta_xi^2 + g^22 Delta_eta^2).
  c(kShellShearHourglass, kShellShearHourglass) = shear * g.area / 3.0 * leta2 / (det * det);
  c(kShellShearHourglass + 1, kShellShearHourglass + 1) = shear * g.area / 3.0 * lxi2 / (det * det);

  op.weight.setOnes();
  op.weight.head<8>().setConstant(g.area);
  return op;
}

}  // namespace gfem
