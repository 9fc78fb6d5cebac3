#include "solver/elements/tet/tet_stress.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace gfem {

Lame lame(const Material& m) {
  const double nu = m.poisson;
  return {m.young * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), m.young / (2.0 * (1.0 + nu))};
}

double dilatational_wave_speed(const Material& m) {
  const Lame c = lame(m);
  return std::sqrt((c.lambda + 2.0 * c.mu) / m.density);
}

Mat3 isotropic_stress(const Lame& c, const Mat3& e) {
  return c.lambda * e.trace() * Mat3::Identity() + 2.0 * c.mu * e;
}

Mat3 tensor_of(const TetStress& s) {
  Mat3 t;
  t << s[kTetXX], s[kTetXY], s[kTetZX],  //
      s[kTetXY], s[kTetYY], s[kTetYZ],   //
      s[kTetZX], s[kTetYZ], s[kTetZZ];
  return t;
}

TetStress voigt_of(const Mat3& t) {
  // The mean of the two off-diagonal entries keeps the stored stress symmetric.
  return {t(0, 0), t(1, 1), t(2, 2), 0.5 * (t(1, 2) + t(2, 1)), 0.5 * (t(2, 0) + t(0, 2)), 0.5 * (t(0, 1) + t(1, 0))};
}

Mat3 hughes_winget_update(const Mat3& stress, const Mat3& l, double dt_s, const Lame& c) {
  // The strain increment D dt and the axial vector w of half the spin
  // increment W = skew(L) dt/2, from the symmetric and skew parts of L.
  const double half = 0.5 * dt_s, quarter = 0.25 * dt_s;
  const double dxx = l(0, 0) * dt_s, dyy = l(1, 1) * dt_s, dzz = l(2, 2) * dt_s;
  const double dyz = half * (l(1, 2) + l(2, 1)), dzx = half * (l(2, 0) + l(0, 2)), dxy = half * (l(0, 1) + l(1, 0));
  const double wx = quarter * (l(2, 1) - l(1, 2)), wy = quarter * (l(0, 2) - l(2, 0)), wz = quarter * (l(1, 0) - l(0, 1));
  // (I - W)^-1 (I + W) of a skew W is I + k (W + W^2), k = 2 / (1 + |w|^2),
  // with W^2 = w w^T - |w|^2 I (W^3 = -|w|^2 W): the same rotation without
  // a general 3 x 3 inverse.
  const double w2 = wx * wx + wy * wy + wz * wz;
  const double k = 2.0 / (1.0 + w2);
  Mat3 q;
  q << 1.0 + k * (wx * wx - w2), k * (wx * wy - wz), k * (wx * wz + wy),  //
      k * (wy * wx + wz), 1.0 + k * (wy * wy - w2), k * (wy * wz - wx),   //
      k * (wz * wx - wy), k * (wz * wy + wx), 1.0 + k * (wz * wz - w2);
  // Q sigma Q^T is symmetric: its upper half, mirrored.
  const Mat3 t = q * stress;
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) r(j, i) = r(i, j) = t(i, 0) * q(j, 0) + t(i, 1) * q(j, 1) + t(i, 2) * q(j, 2);
  // + C : (D dt) = lambda tr(D dt) I + 2 mu D dt.
  const double pressure = c.lambda * (dxx + dyy + dzz), shear = 2.0 * c.mu;
  r(0, 0) += pressure + shear * dxx;
  r(1, 1) += pressure + shear * dyy;
  r(2, 2) += pressure + shear * dzz;
  r(2, 1) = r(1, 2) += shear * dyz;
  r(0, 2) = r(2, 0) += shear * dzx;
  r(1, 0) = r(0, 1) += shear * dxy;
  return r;
}

Mat3 almansi_stress(const Mat3& f, const Lame& c) {
  const Mat3 f_inverse = f.inverse();
  const Mat3 e = 0.5 * (Mat3::Identity() - f_inverse.transpose() * f_inverse);
  return isotropic_stress(c, e);
}

Mat3 linear_stress(const Mat3& h, const Lame& c) { return isotropic_stress(c, 0.5 * (h + h.transpose())); }

double strain_energy_density(const TetStress& s, const Material& m) {
  // Isotropic compliance: eps_xx = (s_xx - nu (s_yy + s_zz)) / E, gamma_yz = s_yz / G, ...
  const double normal = s[kTetXX] * s[kTetXX] + s[kTetYY] * s[kTetYY] + s[kTetZZ] * s[kTetZZ] -
                        2.0 * m.poisson * (s[kTetXX] * s[kTetYY] + s[kTetYY] * s[kTetZZ] + s[kTetZZ] * s[kTetXX]);
  const double shear = s[kTetYZ] * s[kTetYZ] + s[kTetZX] * s[kTetZX] + s[kTetXY] * s[kTetXY];
  return 0.5 * normal / m.young + 0.5 * shear / m.shear_modulus();
}

double von_mises(const TetStress& s) {
  const double a = s[kTetXX] - s[kTetYY], b = s[kTetYY] - s[kTetZZ], d = s[kTetZZ] - s[kTetXX];
  const double shear = s[kTetYZ] * s[kTetYZ] + s[kTetZX] * s[kTetZX] + s[kTetXY] * s[kTetXY];
  return std::sqrt(0.5 * (a * a + b * b + d * d) + 3.0 * shear);
}

std::array<double, 3> principal_stresses(const TetStress& s) {
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(tensor_of(s), Eigen::EigenvaluesOnly);
  const Vec3 v = solver.eigenvalues();  // ascending
  return {v[2], v[1], v[0]};
}

}  // namespace gfem
