// Column (b, d) of K is the internal force of the unit displacement of corner
// b along axis d: grad u = e_d (grad N_b)^T, sigma = C : sym(grad u), and
// corner a resists with V sigma grad N_a (the kernel's force, sign turned).
#include "solver/elements/tet/tet_stiffness.hpp"

#include "solver/elements/tet/tet_geometry.hpp"
#include "solver/elements/tet/tet_stress.hpp"

namespace gfem {

Eigen::Matrix<double, 12, 12> tet_stiffness(const std::array<Vec3, 4>& corner_position_m, const Material& material) {
  const TetShape shape = tet_shape(corner_position_m);
  const Lame constants = lame(material);
  Eigen::Matrix<double, 12, 12> k;
  for (int b = 0; b < 4; ++b)
    for (int d = 0; d < 3; ++d) {
      const Mat3 displacement_gradient = Vec3::Unit(d) * shape.gradient[b].transpose();
      const Mat3 stress = linear_stress(displacement_gradient, constants);
      for (int a = 0; a < 4; ++a) k.block<3, 1>(3 * a, 3 * b + d) = shape.volume * (stress * shape.gradient[a]);
    }
  return k;
}

}  // namespace gfem
