#pragma once
// The Belytschko-Lin-Tsay quad's geometry, strain operator B, material C and
// B^T, applied without forming the matrices, written once for a scalar type
// T: double (one element: shell_geometry, the stiffness, the tests) or
// Lanes<L> (a block of L elements: the explicit kernel). shell_operator()
// builds the same B and C as dense matrices by hand (shell_operator.cpp), and
// the tests compare the two forms. Conventions: shell_quad.hpp.
#include <initializer_list>

#include "solver/lanes.hpp"
#include "solver/elements/shell_elements.hpp"

namespace gfem::shell {

// Local frame and centre derivatives of one element (or of L elements).
template <class T>
struct Frame {
  Vec3Of<T> e1, e2, e3;           // local axes in global components (rows of the rotation)
  T cx[4], cy[4];             // m, corners in the local plane, about the centroid
  T warp[4];                  // m, local z of the corners off the mean plane
  T area;                     // m2, |d13 x d24| / 2
  T b1[4], b2[4];             // 1/m, dN_I/dx, dN_I/dy at the centre
  T gamma[4];                 // -, hourglass vector (orthogonal to linear fields)
  T xi_x, xi_y, eta_x, eta_y; // m, dx/dxi and dx/deta at the centre
  MaskOf<T> inverted;         // a corner angle >= 180 deg or a degenerate element
};

template <class T>
Frame<T> frame(const Vec3Of<T> (&x)[4]) {
  Frame<T> g;
  const Vec3Of<T> normal = cross(x[2] - x[0], x[3] - x[1]);
  const T normal2 = dot(normal, normal);
  // e1 along edge 1-2 less its normal part, scaled by |normal|^2 so that it
  // needs no square root of the normal's: the two square roots and
  // divisions, the latency of the kernel, then run side by side.
  const Vec3Of<T> edge12 = x[1] - x[0];
  const Vec3Of<T> e1_scaled = normal2 * edge12 - dot(edge12, normal) * normal;
  using std::sqrt;
  const T twice_area = sqrt(normal2);
  const T inv = T(1.0) / twice_area;
  g.e3 = inv * normal;
  g.e1 = (T(1.0) / sqrt(dot(e1_scaled, e1_scaled))) * e1_scaled;
  g.e2 = cross(g.e3, g.e1);
  const T quarter(0.25);
  const Vec3Of<T> centroid{quarter * (x[0].x + x[1].x + x[2].x + x[3].x), quarter * (x[0].y + x[1].y + x[2].y + x[3].y),
                       quarter * (x[0].z + x[1].z + x[2].z + x[3].z)};
  for (int i = 0; i < 4; ++i) {
    const Vec3Of<T> r = x[i] - centroid;
    g.cx[i] = dot(g.e1, r);
    g.cy[i] = dot(g.e2, r);
    g.warp[i] = dot(g.e3, r);
  }
  g.area = T(0.5) * twice_area;

  // Centre derivatives of the bilinear shape functions (BLT's B1, B2).
  const T* cx = g.cx;
  const T* cy = g.cy;
  for (int i = 0; i < 4; ++i) {
    g.b1[i] = inv * (cy[(i + 1) % 4] - cy[(i + 3) % 4]);
    g.b2[i] = inv * (cx[(i + 3) % 4] - cx[(i + 1) % 4]);
  }
  // Flanagan-Belytschko hourglass vector: h minus its linear part, so that a
  // linear field (rigid motion, constant strain) has no hourglass component.
  const T hx = cx[0] - cx[1] + cx[2] - cx[3], hy = cy[0] - cy[1] + cy[2] - cy[3];
  for (int i = 0; i < 4; ++i) g.gamma[i] = quarter * (T(i % 2 == 0 ? 1.0 : -1.0) - hx * g.b1[i] - hy * g.b2[i]);
  g.xi_x = quarter * (-cx[0] + cx[1] + cx[2] - cx[3]);
  g.xi_y = quarter * (-cy[0] + cy[1] + cy[2] - cy[3]);
  g.eta_x = quarter * (-cx[0] - cx[1] + cx[2] + cx[3]);
  g.eta_y = quarter * (-cy[0] - cy[1] + cy[2] + cy[3]);

  // Convex and non-degenerate: every corner turns counter-clockwise.
  g.inverted = not_positive_finite(twice_area);
  const T tolerance = T(1e-12) * twice_area;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4, k = (i + 3) % 4;
    const T turn = (cx[j] - cx[i]) * (cy[k] - cy[i]) - (cy[j] - cy[i]) * (cx[k] - cx[i]);
    g.inverted |= turn <= tolerance;
  }
  return g;
}

// Local DOFs of node i in the 24-vector: ux, uy, uz, theta_x, theta_y, theta_z.
constexpr int ux(int i) { return 6 * i; }
constexpr int uy(int i) { return 6 * i + 1; }
constexpr int uz(int i) { return 6 * i + 2; }
constexpr int rx(int i) { return 6 * i + 3; }
constexpr int ry(int i) { return 6 * i + 4; }
constexpr int rz(int i) { return 6 * i + 5; }

// Covariant transverse shear strain of edge i -> j (MITC4 tying point at the
// edge midpoint): (1/2) [w_j - w_i + phi_mid . (x_j - x_i)], phi =
// (theta_y, -theta_x), phi_mid the mean of the two end nodes.
template <class T>
GFEM_ALWAYS_INLINE T edge_shear(const Frame<T>& g, const T* w, const T* theta_x, const T* theta_y, int i, int j) {
  const T dx = g.cx[j] - g.cx[i], dy = g.cy[j] - g.cy[i];
  return T(0.5) * (w[j] - w[i]) + T(0.25) * ((theta_y[i] + theta_y[j]) * dx - (theta_x[i] + theta_x[j]) * dy);
}

// Adds the nodal loads conjugate to edge i -> j's covariant shear strain;
// conjugate is the derivative of the work with respect to that strain.
template <class T>
GFEM_ALWAYS_INLINE void add_edge_shear_load(const Frame<T>& g, const T& conjugate, int i, int j, T* fw, T* f_theta_x, T* f_theta_y) {
  const T dx = g.cx[j] - g.cx[i], dy = g.cy[j] - g.cy[i];
  const T half = T(0.5) * conjugate, quarter = T(0.25) * conjugate;
  fw[j] += half;
  fw[i] -= half;
  for (int k : {i, j}) {
    f_theta_y[k] += quarter * dx;
    f_theta_x[k] -= quarter * dy;
  }
}

// Generalised strains e = B v (ShellResultant order) from local nodal DOFs.
template <class T>
void strain(const Frame<T>& g, const T (&v)[24], T (&e)[kShellResultantCount]) {
  // The strains see the corners' projections onto the mean plane: a warped
  // corner is tied rigidly, through its own rotation, to its projection,
  // u - z theta_y, v + z theta_x, so that a rigid rotation strains nothing.
  T u[4], vy[4], w[4], tx[4], ty[4];
  for (int i = 0; i < 4; ++i) {
    tx[i] = v[rx(i)];
    ty[i] = v[ry(i)];
    w[i] = v[uz(i)];
    u[i] = v[ux(i)] - g.warp[i] * ty[i];
    vy[i] = v[uy(i)] + g.warp[i] * tx[i];
  }
  for (std::size_t k = 0; k < 6; ++k) e[k] = T(0.0);
  for (std::size_t k = kShellMembraneHourglass; k < kShellShearHourglass; ++k) e[k] = T(0.0);
  for (int i = 0; i < 4; ++i) {
    const T &b1 = g.b1[i], &b2 = g.b2[i], &gi = g.gamma[i];
    e[kShellMembrane + 0] += b1 * u[i];
    e[kShellMembrane + 1] += b2 * vy[i];
    e[kShellMembrane + 2] += b2 * u[i] + b1 * vy[i];
    e[kShellBending + 0] += b1 * ty[i];
    e[kShellBending + 1] -= b2 * tx[i];
    e[kShellBending + 2] += b2 * ty[i] - b1 * tx[i];
    e[kShellMembraneHourglass + 0] += gi * u[i];
    e[kShellMembraneHourglass + 1] += gi * vy[i];
    e[kShellBendingHourglass + 0] += gi * ty[i];
    e[kShellBendingHourglass + 1] -= gi * tx[i];
  }
  // Transverse shear from the assumed covariant field tied at the edge
  // midpoints: at the centre the mean of opposite edges, turned Cartesian by
  // J^-T; its gradients, half their differences.
  const T e01 = edge_shear(g, w, tx, ty, 0, 1), e32 = edge_shear(g, w, tx, ty, 3, 2);
  const T e03 = edge_shear(g, w, tx, ty, 0, 3), e12 = edge_shear(g, w, tx, ty, 1, 2);
  const T cov_xi = T(0.5) * (e01 + e32), cov_eta = T(0.5) * (e03 + e12);
  const T inv_det = T(1.0) / (g.xi_x * g.eta_y - g.xi_y * g.eta_x);  // det = A / 4
  e[kShellShear + 0] = (g.eta_y * cov_xi - g.xi_y * cov_eta) * inv_det;
  e[kShellShear + 1] = (g.xi_x * cov_eta - g.eta_x * cov_xi) * inv_det;
  e[kShellShearHourglass + 0] = T(0.5) * (e32 - e01);
  e[kShellShearHourglass + 1] = T(0.5) * (e12 - e03);
  // Drilling (Hughes-Brezzi at the centre): the corners' mean theta_z less
  // the in-plane rotation omega = (dv/dx - du/dy) / 2 of the projections.
  e[kShellDrilling] = T(0.25) * (v[rz(0)] + v[rz(1)] + v[rz(2)] + v[rz(3)]);
  for (int i = 0; i < 4; ++i) e[kShellDrilling] -= T(0.5) * (g.b1[i] * vy[i] - g.b2[i] * u[i]);
}

// Local nodal loads f = B^T s conjugate to generalised stresses s.
template <class T>
void strain_transpose(const Frame<T>& g, const T (&s)[kShellResultantCount], T (&f)[24]) {
  T fu[4], fv[4], fw[4], ftx[4], fty[4];
  for (int i = 0; i < 4; ++i) {
    const T &b1 = g.b1[i], &b2 = g.b2[i], &gi = g.gamma[i];
    fu[i] = b1 * s[kShellMembrane + 0] + b2 * s[kShellMembrane + 2] + gi * s[kShellMembraneHourglass + 0];
    fv[i] = b2 * s[kShellMembrane + 1] + b1 * s[kShellMembrane + 2] + gi * s[kShellMembraneHourglass + 1];
    fu[i] += T(0.5) * b2 * s[kShellDrilling];
    fv[i] -= T(0.5) * b1 * s[kShellDrilling];
    fty[i] = b1 * s[kShellBending + 0] + b2 * s[kShellBending + 2] + gi * s[kShellBendingHourglass + 0];
    ftx[i] = -(b2 * s[kShellBending + 1] + b1 * s[kShellBending + 2] + gi * s[kShellBendingHourglass + 1]);
    fw[i] = T(0.0);
  }
  const T half_inv_det = T(0.5) / (g.xi_x * g.eta_y - g.xi_y * g.eta_x);
  const T along_xi = (g.eta_y * s[kShellShear] - g.eta_x * s[kShellShear + 1]) * half_inv_det;
  const T along_eta = (g.xi_x * s[kShellShear + 1] - g.xi_y * s[kShellShear]) * half_inv_det;
  const T half_xi = T(0.5) * s[kShellShearHourglass + 0], half_eta = T(0.5) * s[kShellShearHourglass + 1];
  add_edge_shear_load(g, along_xi - half_xi, 0, 1, fw, ftx, fty);
  add_edge_shear_load(g, along_xi + half_xi, 3, 2, fw, ftx, fty);
  add_edge_shear_load(g, along_eta - half_eta, 0, 3, fw, ftx, fty);
  add_edge_shear_load(g, along_eta + half_eta, 1, 2, fw, ftx, fty);
  for (int i = 0; i < 4; ++i) {
    f[ux(i)] = fu[i];
    f[uy(i)] = fv[i];
    f[uz(i)] = fw[i];
    f[rx(i)] = ftx[i] + g.warp[i] * fv[i];
    f[ry(i)] = fty[i] - g.warp[i] * fu[i];
    f[rz(i)] = T(0.25) * s[kShellDrilling];
  }
}

// Shape factors of the hourglass moduli. In-plane: the energy of the xi*eta
// displacement mode u = q xi eta with only its normal strains along xi and
// eta kept (the mode's shear strain is the parasitic one that locks),
// uniaxial modulus E: exact for pure in-plane bending of a rectangle
// (docs/shells.md); bending is the same for every layer z, integrated
// through the thickness (t^3/12 instead of t). Shear: the integral of the
// linear part of the assumed shear, grad(xi) eta Delta_xi + grad(eta) xi
// Delta_eta, squared over the element: (A/3) (g^11 Delta_xi^2 + g^22 Delta_eta^2).
template <class T>
struct HourglassShape {
  T mode_xx, mode_xy, mode_yy;  // m2, (A/3) (x_xi x_xi^T / |x_xi|^4 + x_eta x_eta^T / |x_eta|^4)
  T shear_xi, shear_eta;        // -, (A/3) |x_eta|^2 / det^2 and (A/3) |x_xi|^2 / det^2
};

template <class T>
HourglassShape<T> hourglass_shape(const Frame<T>& g) {
  const T lxi2 = g.xi_x * g.xi_x + g.xi_y * g.xi_y, leta2 = g.eta_x * g.eta_x + g.eta_y * g.eta_y;
  const T det = g.xi_x * g.eta_y - g.xi_y * g.eta_x;
  const T third = g.area / T(3.0);
  const T a = third / (lxi2 * lxi2), b = third / (leta2 * leta2), c = third / (det * det);
  return {a * g.xi_x * g.xi_x + b * g.eta_x * g.eta_x, a * g.xi_x * g.xi_y + b * g.eta_x * g.eta_y,
          a * g.xi_y * g.xi_y + b * g.eta_y * g.eta_y, c * leta2, c * lxi2};
}

// Elastic moduli of one element (or of L): C e needs only these.
template <class T>
struct Moduli {
  T young, poisson, thickness;  // Pa, -, m
};

// Resultant rates r = C e (rows 0-7 per unit length, 8-14 per element).
template <class T>
void material(const Frame<T>& g, const Moduli<T>& m, const T (&e)[kShellResultantCount],
              T (&r)[kShellResultantCount]) {
  const T& nu = m.poisson;
  const T& t = m.thickness;
  const T membrane = m.young * t / (T(1.0) - nu * nu), bending = membrane * t * t / T(12.0);
  const T shear = T(kShellShearFactor) * m.young / (T(2.0) * (T(1.0) + nu)) * t;
  const T in_plane = m.young * t, out_of_plane = m.young * t * t * t / T(12.0);
  const HourglassShape<T> h = hourglass_shape(g);
  const T half_one_minus_nu = T(0.5) * (T(1.0) - nu);
  r[kShellMembrane + 0] = membrane * (e[kShellMembrane] + nu * e[kShellMembrane + 1]);
  r[kShellMembrane + 1] = membrane * (nu * e[kShellMembrane] + e[kShellMembrane + 1]);
  r[kShellMembrane + 2] = membrane * half_one_minus_nu * e[kShellMembrane + 2];
  r[kShellBending + 0] = bending * (e[kShellBending] + nu * e[kShellBending + 1]);
  r[kShellBending + 1] = bending * (nu * e[kShellBending] + e[kShellBending + 1]);
  r[kShellBending + 2] = bending * half_one_minus_nu * e[kShellBending + 2];
  r[kShellShear + 0] = shear * e[kShellShear + 0];
  r[kShellShear + 1] = shear * e[kShellShear + 1];
  const auto hourglass = [&](int row, const T& modulus) {
    r[row + 0] = modulus * (h.mode_xx * e[row] + h.mode_xy * e[row + 1]);
    r[row + 1] = modulus * (h.mode_xy * e[row] + h.mode_yy * e[row + 1]);
  };
  hourglass(kShellMembraneHourglass, in_plane);
  hourglass(kShellBendingHourglass, out_of_plane);
  r[kShellShearHourglass + 0] = shear * h.shear_xi * e[kShellShearHourglass + 0];
  r[kShellShearHourglass + 1] = shear * h.shear_eta * e[kShellShearHourglass + 1];
  const T drilling = T(kShellDrillingModulus) * m.young / (T(2.0) * (T(1.0) + nu)) * t * g.area;  // N m per rad
  r[kShellDrilling] = drilling * e[kShellDrilling];
}

}  // namespace gfem::shell
