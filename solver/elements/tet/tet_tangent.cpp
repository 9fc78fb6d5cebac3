// Derivation (docs/solids.md, "Nonlinear static tangent"): a variation dx
// of the corners has the spatial gradient dL = sum_b dx_b g_b^T. Then
//   d(v g_a) = v (tr(dL) I - dL^T) g_a            (d(J F^-T) = J (tr dL I - dL^T) F^-T)
//   d(b^-1)  = -(dL^T b^-1 + b^-1 dL)             (d F^-1 = -F^-1 dL)
//   d sigma  = C : sym(b^-1 dL)                   (d e = -1/2 d(b^-1))
// and f_a = v sigma g_a gives, for dx_b = e_j, the column j of K_ab.
#include "solver/elements/tet/tet_tangent.hpp"

#include <Eigen/LU>

#include "solver/elements/tet/tet_geometry.hpp"

namespace gfem {

Eigen::Matrix<double, 12, 12> tet_almansi_tangent(const TetReference& reference, const std::array<Vec3, 4>& x,
                                                  const Lame& c) {
  Mat3 deformation_gradient = Mat3::Zero();  // F = sum_a x_a (grad_X N_a)^T
  for (int a = 0; a < 4; ++a) deformation_gradient += x[a] * reference.gradient[a].transpose();
  const Mat3 f_inverse = deformation_gradient.inverse();
  const Mat3 b_inverse = f_inverse.transpose() * f_inverse;
  const Mat3 stress = almansi_stress(deformation_gradient, c);
  const TetShape now = tet_shape(x);
  const std::array<Vec3, 4>& g = now.gradient;
  Eigen::Matrix<double, 12, 12> k;
  for (int a = 0; a < 4; ++a) {
    const Vec3 b_inverse_ga = b_inverse * g[a], stress_ga = stress * g[a];
    for (int b = 0; b < 4; ++b) {
      const Vec3 b_inverse_gb = b_inverse * g[b], stress_gb = stress * g[b];
      const Mat3 block = c.lambda * g[a] * b_inverse_gb.transpose() + c.mu * g[a].dot(g[b]) * b_inverse +
                         c.mu * g[b] * b_inverse_ga.transpose() + stress_ga * g[b].transpose() -
                         stress_gb * g[a].transpose();
      k.block<3, 3>(3 * a, 3 * b) = now.volume * block;
    }
  }
  return k;
}

}  // namespace gfem
