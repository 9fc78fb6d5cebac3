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
  const Mat3 d = 0.5 * (l + l.transpose()) * dt_s;      // strain increment
  const Mat3 w = 0.5 * (l - l.transpose()) * (0.5 * dt_s);  // half the spin increment
  const Mat3 q = (Mat3::Identity() - w).inverse() * (Mat3::Identity() + w);
  return q * stress * q.transpose() + isotropic_stress(c, d);
}

Mat3 almansi_stress(const Mat3& f, const Lame& c) {
  const Mat3 f_inverse = f.inverse();
  const Mat3 e = 0.5 * (Mat3::Identity() - f_inverse.transpose() * f_inverse);
  return isotropic_stress(c, e);
}

Mat3 linear_stress(const Mat3& h, const Lame& c) { return isotropic_stress(c, 0.5 * (h + h.transpose())); }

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
