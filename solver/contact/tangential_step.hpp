#pragma once
// The stable step of a contact's tangential spring together with the
// spheres' rotation, for the start checks (`gfem check`): with friction a
// stuck contact has a mode of its own, often faster than the normal bounce.
#include "solver/contact/contact_law.hpp"

namespace gfem {

struct TangentialStep {
  double step = 0.0;       // s, the central difference's 2 / omega_t; 0: not known before the run
  double stiffness = 0.0;  // N/m, the k_t it is for
  double overlap = 0.0;    // m, the overlap k_t was taken at (0: k_t does not depend on it)
  // k_t does not depend on the overlap (a given tangential_stiffness, or
  // hooke with a ratio): the step is exact, not an estimate.
  bool exact = false;
};

// A tangential force F at the contact point accelerates that point by F / m
// through a sphere's translation and by F r^2 / I = 2.5 F / m through its
// rotation (a solid sphere: I = 2/5 m r^2), 3.5 F / m in all, whatever its
// radius; for two spheres omega_t^2 = 3.5 k_t (1/m_1 + 1/m_2) = 3.5 k_t / m*,
// against a rigid wall 3.5 k_t / m (Schaefer, Dippel & Wolf 1996: k_t = 2/7
// k_n makes it the normal omega). m_eff (kg) and r_eff (m) are the pair's
// (against a wall, the sphere's own); where k_t grows with the overlap
// (Mindlin's, or a ratio of Hertz's tangent), the overlap is the elastic
// impact's largest at impact_speed (m/s), and without one (0) the step is
// not known. A tangential dashpot shortens it: (2 / omega_t)(sqrt(1 +
// zeta^2) - zeta), zeta its ratio for the mode's mass m* / 3.5. No friction:
// no tangential spring, no step.
TangentialStep tangential_rotational_step(const ContactLaw& law, double m_eff, double r_eff, double impact_speed);

}  // namespace gfem
