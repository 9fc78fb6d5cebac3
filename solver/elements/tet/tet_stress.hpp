#pragma once
// The constitutive side of the tetrahedron (docs/solids.md): linear
// isotropic elasticity in Lame's constants and the three ways an element's
// motion becomes Cauchy stress. Pure functions of 3 x 3 tensors.
#include <array>

#include "solver/elements/tet/tet_elements.hpp"
#include "solver/material.hpp"
#include "solver/vec3.hpp"

namespace gfem {

using TetStress = std::array<double, kTetStressCount>;

struct Lame {
  double lambda = 0.0;  // Pa
  double mu = 0.0;      // Pa, the shear modulus
};
Lame lame(const Material& m);
// c_d = sqrt((lambda + 2 mu) / rho), the dilatational wave speed (m/s).
double dilatational_wave_speed(const Material& m);

// C : e = lambda tr(e) I + 2 mu e, for a symmetric e.
Mat3 isotropic_stress(const Lame& c, const Mat3& strain);

Mat3 tensor_of(const TetStress& s);
TetStress voigt_of(const Mat3& symmetric);

// Updated Lagrangian (Komodromos & Williams): with L the velocity gradient on
// the mid-step geometry, D = sym L, W = skew L, the stress is turned by the
// Hughes-Winget rotation Q = (I - W dt/2)^-1 (I + W dt/2) and then gets
// C : (D dt). A rigid rotation turns the stress and adds none.
Mat3 hughes_winget_update(const Mat3& stress, const Mat3& velocity_gradient, double dt_s, const Lame& c);

// Total, from the deformation gradient F = dx/dX: the Euler-Almansi strain
// e = 1/2 (I - F^-T F^-1) and sigma = C e, exactly objective.
Mat3 almansi_stress(const Mat3& deformation_gradient, const Lame& c);

// Small strain from the displacement gradient H = du/dX: sigma = C sym(H).
Mat3 linear_stress(const Mat3& displacement_gradient, const Lame& c);

// 1/2 sigma : C^-1 : sigma (J/m3), the small-strain elastic energy density
// of the stress s (the complementary energy, equal to it for linear elasticity).
double strain_energy_density(const TetStress& s, const Material& m);

double von_mises(const TetStress& s);                // Pa
std::array<double, 3> principal_stresses(const TetStress& s);  // Pa, s1 >= s2 >= s3

}  // namespace gfem
