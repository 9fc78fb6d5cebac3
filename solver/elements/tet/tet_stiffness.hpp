#pragma once
// Small-displacement stiffness of one linear tetrahedron for the static and
// modal analyses (solver/structure/): built from the same shape gradients
// (tet_shape) and the same constitutive function (linear_stress) as the
// explicit kernel's linear formulation, so that K u is the kernel's internal
// force for a displacement u from the given shape (tests/test_tet_stiffness.cpp).
#include <array>

#include <Eigen/Core>

#include "solver/material.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// DOF 3 a + d: corner a, axis d (global). N/m. For a degenerate shape the
// entries are not finite (the caller checks the volume first).
Eigen::Matrix<double, 12, 12> tet_stiffness(const std::array<Vec3, 4>& corner_position_m, const Material& material);

}  // namespace gfem
