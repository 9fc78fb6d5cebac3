#pragma once
// The contact dashpots of Komodromos & Williams (seed 001 of the project's
// notes; eqs. 6-10): beside the springs, a normal dashpot F_n^d = C_n v_n and
// a tangential one F_s^d = C_s v_s, with coefficients given in N s/m. Written
// for a scalar type T as contact_law_lanes.hpp is (double, or Lanes<L>), so
// that the sphere kernel's four-contact path has the one-contact bits.
//   normal: `normal_damping` C_n replaces the dashpot calibrated from the
//     restitution; with Hooke's spring zeta = C_n / (2 sqrt(m* k_n)).
//   tangential: none unless `tangential_damping` C_s or
//     `tangential_damping_ratio` xi_t (C_s = 2 xi_t sqrt(m* k_t)) is given.
//     The dashpot's force adds to the spring's and the sum is bounded by
//     Coulomb's mu F_n; when the sum slides, the spring keeps the part of the
//     bounded force that is not the dashpot's (as LAMMPS' gran/hooke/history):
//     that stored spring may exceed mu F_n by up to C_s |v_s| where the
//     dashpot opposes it, and pushes back once the slip stops.
#include "solver/contact/contact_law.hpp"
#include "solver/lanes.hpp"

namespace gfem::contact {

inline bool has_tangential_dashpot(const ContactLaw& law) {
  return law.tangential_damping > 0.0 || law.tangential_damping_ratio.has_value();
}

// C_s (N s/m) of a contact of effective mass m_eff (kg) and tangential stiffness kt (N/m).
template <class T>
GFEM_ALWAYS_INLINE T tangential_dashpot(const ContactLaw& law, const T& m_eff, const T& kt) {
  using std::sqrt;
  if (law.tangential_damping_ratio) return T(2.0 * *law.tangential_damping_ratio) * sqrt(m_eff * kt);
  return T(law.tangential_damping);
}

// The tangential force on the first body and the spring's part of it.
template <class T>
struct DampedTangential {
  Vec3Of<T> force;   // N, spring and dashpot, within the Coulomb bound
  Vec3Of<T> spring;  // N, the history for the next step
};

// Spring trial F_R - k_t du_t plus the dashpot -C_s v_s, returned to the
// Coulomb bound when the sum exceeds it.
template <class T>
GFEM_ALWAYS_INLINE DampedTangential<T> coulomb_with_dashpot(const Vec3Of<T>& corotated, const Vec3Of<T>& slip_increment,
                                                            const Vec3Of<T>& slip_velocity, const T& kt, const T& cs,
                                                            const T& bound) {
  using std::sqrt;
  const Vec3Of<T> spring_trial = corotated - kt * slip_increment;
  const Vec3Of<T> dashpot = -(cs * slip_velocity);
  const Vec3Of<T> trial = spring_trial + dashpot;
  const T trial_squared = dot(trial, trial);
  const auto sticks = trial_squared <= bound * bound;
  const Vec3Of<T> force = select(sticks, trial, (bound / sqrt(trial_squared)) * trial);
  return {force, select(sticks, spring_trial, force - dashpot)};
}

}  // namespace gfem::contact
