#pragma once
#include <string>

namespace gfem {

struct Material {
  std::string name;
  double young = 0.0;    // Pa
  double poisson = 0.0;  // -
  double density = 0.0;  // kg/m3

  double shear_modulus() const { return young / (2.0 * (1.0 + poisson)); }  // Pa
};

// Effective contact modulus E* of two bodies (Johnson, Contact Mechanics):
// 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2.
inline double effective_young(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson * a.poisson) / a.young +
                (1.0 - b.poisson * b.poisson) / b.young);
}

// Effective shear modulus G* for Mindlin's tangential stiffness:
// 1/G* = (2 - nu1)/G1 + (2 - nu2)/G2.
inline double effective_shear(const Material& a, const Material& b) {
  return 1.0 / ((2.0 - a.poisson) / a.shear_modulus() +
                (2.0 - b.poisson) / b.shear_modulus());
}

}  // namespace gfem
