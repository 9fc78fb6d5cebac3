#pragma once
// The consistent tangent of the almansi tetrahedron's internal force for the
// nonlinear static analysis (solver/structure/nonlinear_static.hpp): the
// derivative of f_a = v sigma g_a (v the current volume, g_a = grad_x N_a,
// sigma = C e, e = 1/2 (I - F^-T F^-1)) with respect to the corners'
// current positions, material and geometric parts together. The force
// itself is the kernel's (tet_internal_forces); this is only its derivative.
#include <array>

#include <Eigen/Core>

#include "solver/elements/tet/tet_elements.hpp"
#include "solver/elements/tet/tet_stress.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// d f_a / d x_b, block (3 a, 3 b), N/m: with b^-1 = F^-T F^-1 (left
// Cauchy-Green, inverted) and sigma the almansi stress at x,
//   K_ab = v [ lambda g_a (b^-1 g_b)^T + mu (g_a . g_b) b^-1 + mu g_b (b^-1 g_a)^T
//              + (sigma g_a) g_b^T - (sigma g_b) g_a^T ].
// Not symmetric in general: sigma = C e(Almansi) is elastic but not
// hyperelastic (no stored energy), so K_ab != K_ba^T away from x = X.
// At x = X it is the small-displacement tet_stiffness. Entries are not
// finite for a degenerate current shape (the caller checks the volume).
Eigen::Matrix<double, 12, 12> tet_almansi_tangent(const TetReference& reference, const std::array<Vec3, 4>& x,
                                                  const Lame& c);

}  // namespace gfem
