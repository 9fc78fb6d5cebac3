#pragma once
// The contact law of contact_law.hpp (Hooke or Hertz normal, co-rotated
// Coulomb tangential), written once for a scalar type T: double for one
// contact (respond, normal_response, ...), Lanes<L> for L contacts of one
// law side by side (the sphere-sphere kernel, contact_forces.cpp). The cases
// a lane cannot take (the Winkler law, a normal that turned by more than
// about 150 degrees, a twist of more than 0.01 rad in one step) are left to
// the double path in contact_law.cpp; has_common_path() says which.
#include "solver/contact/contact_dashpots.hpp"
#include "solver/contact/contact_law.hpp"
#include "solver/lanes.hpp"

namespace gfem::contact {

// Between the solver's Eigen vectors and the scalar instance's.
inline Vec3Of<double> of(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 eigen(const Vec3Of<double>& v) { return {v.x, v.y, v.z}; }

// Geometry and motion of contacts, from the first body's point of view
// (as ContactKinematics, less the radii only the Winkler law needs).
template <class T>
struct Kinematics {
  Vec3Of<T> normal;             // unit, from the first body towards the second
  T overlap;                    // m
  T lever_first, lever_second;  // m, centre to contact point; 0 for a wall
  Vec3Of<T> relative_velocity;  // m/s, contact point of the first relative to the second
  T twist_rate;                 // rad/s, mean spin of the pair about the normal
  T r_eff, m_eff;               // R* (m), m* (kg)
};

template <class T>
struct History {
  Vec3Of<T> force;   // N
  Vec3Of<T> normal;  // zero: no history yet
};

template <class T>
struct Outcome {
  History<T> history;                        // for the next step
  Vec3Of<T> force;                           // N, on the first body
  Vec3Of<T> torque_first, torque_second;     // N m
  T elastic_energy;                          // J
  T normal_force;                            // N, > 0 pushing apart
  T normal_stiffness;                        // N/m, dF_n/d delta of the spring (epsd's k_r)
};

// The normal response of contacts.
template <class T>
struct Normal {
  T force;           // N, > 0 pushing apart, damping included
  T elastic_energy;  // J
  T stiffness;       // N/m, dF/d delta of the elastic part
  T root_delta;      // sqrt(m), the square root of the overlap (the tangential law reuses it)
  // N, >= 0: the N of the Coulomb bound mu N: the force where it pushes
  // (JKR: |F_elastic + 2 F_pulloff|, contact_law.cpp).
  T friction_load;
};

// A law on a path it has no form for: the callers route by the law's
// descriptor (has_lane_form; make_contact_law refuses a ratio the law does
// not take), so this is a bug, and it stops the program.
[[noreturn, gnu::cold, gnu::noinline]] void no_lane_form(NormalModel model);

// Hooke or Hertz (not Winkler) with restitution damping, or the given
// dashpot C_n (contact_dashpots.hpp); delta_rate > 0 approaching.
template <class T>
GFEM_ALWAYS_INLINE Normal<T> normal_law(const ContactLaw& law, const T& delta, const T& delta_rate, const T& r_eff,
                                        const T& m_eff) {
  using std::sqrt;
  Normal<T> out;
  T damping;
  switch (law.normal) {
    case NormalModel::hooke: {
      const T k(law.stiffness);
      out.force = k * delta;
      out.elastic_energy = T(0.5) * k * delta * delta;
      out.stiffness = k;
      out.root_delta = sqrt(delta);  // for Mindlin's k_t
      damping = law.normal_damping ? T(*law.normal_damping) : T(law.damping_coefficient) * sqrt(m_eff * k);
      break;
    }
    case NormalModel::hertz: {
      const T k_hertz = T(4.0 / 3.0 * law.effective_young) * sqrt(r_eff);
      out.root_delta = sqrt(delta);
      out.force = k_hertz * delta * out.root_delta;
      out.elastic_energy = T(0.4) * out.force * delta;
      out.stiffness = T(1.5) * k_hertz * out.root_delta;
      damping = law.normal_damping ? T(*law.normal_damping)
                                   : T(law.damping_coefficient) * sqrt(m_eff * k_hertz * out.root_delta);
      break;
    }
    case NormalModel::winkler: no_lane_form(law.normal);
  }
  out.force = out.force + damping * delta_rate;
  if (law.clip_attraction) out.force = select(out.force < T(0.0), T(0.0), out.force);
  out.friction_load = select(out.force < T(0.0), T(0.0), out.force);
  return out;
}

// The normal law's elastic tangent dF_n/d delta in closed form, for
// tangential_stiffness_ratio: k for Hooke, d/d delta of 4/3 E* sqrt(R)
// delta^1.5 for Hertz.
template <class T>
GFEM_ALWAYS_INLINE T ratio_tangent(const ContactLaw& law, const T& r_eff, const T& root_delta) {
  using std::sqrt;
  switch (law.normal) {
    case NormalModel::hooke: return T(law.stiffness);
    case NormalModel::hertz: return T(2.0 * law.effective_young) * (sqrt(r_eff) * root_delta);
    case NormalModel::winkler: no_lane_form(law.normal);  // refuses the ratio
  }
  no_lane_form(law.normal);  // not an enumerator
}

// k_t (N/m) at the overlap whose square root is root_delta.
template <class T>
GFEM_ALWAYS_INLINE T tangential_law_stiffness(const ContactLaw& law, const T& r_eff, const T& root_delta) {
  using std::sqrt;
  if (law.tangential_stiffness) return T(*law.tangential_stiffness);
  if (law.tangential_stiffness_ratio) return T(*law.tangential_stiffness_ratio) * ratio_tangent(law, r_eff, root_delta);
  return T(8.0 * law.effective_shear) * (sqrt(r_eff) * root_delta);
}

// The common path of the co-rotation (eqs. 14-15), for a cosine between the
// old and the new normal above -0.85 and a twist below 0.01 rad: Rodrigues'
// smallest rotation, then the twist about the new normal with series sine
// and cosine (the first dropped terms are 2e-16 and 2.5e-21 relative at
// 0.01 rad), then the stored length restored.
template <class T>
GFEM_ALWAYS_INLINE Vec3Of<T> corotate_common(const History<T>& h, const Vec3Of<T>& normal, const T& twist_angle) {
  using std::sqrt;
  const T length_squared = dot(h.force, h.force);
  // With k = a x b and c = a . b: R v = c v + k x v + k (k . v) / (1 + c).
  const Vec3Of<T>& a = h.normal;
  const T c = dot(a, normal);
  const Vec3Of<T> k = cross(a, normal);
  const Vec3Of<T> tilted = c * h.force + cross(k, h.force) + (dot(k, h.force) / (T(1.0) + c)) * k;
  // Multiplications by the rounded reciprocals, not divisions: divisions
  // and square roots are what this kernel waits on.
  const T a2 = twist_angle * twist_angle;
  const T s = twist_angle * (T(1.0) - a2 * T(1.0 / 6.0) * (T(1.0) - a2 * T(1.0 / 20.0)));
  const T co = T(1.0) - a2 * T(0.5) * (T(1.0) - a2 * T(1.0 / 12.0) * (T(1.0) - a2 * T(1.0 / 30.0)));
  Vec3Of<T> rotated = co * tilted + s * cross(normal, tilted) + ((T(1.0) - co) * dot(normal, tilted)) * normal;
  rotated = rotated - dot(rotated, normal) * normal;  // remove round-off out of the plane
  const T rotated_squared = dot(rotated, rotated);
  const auto none = (length_squared == T(0.0)) | (dot(a, a) == T(0.0)) | (rotated_squared == T(0.0));
  const Vec3Of<T> zero{T(0.0), T(0.0), T(0.0)};
  return select(none, zero, sqrt(length_squared / rotated_squared) * rotated);
}

// Where corotate_common holds.
template <class T>
GFEM_ALWAYS_INLINE MaskOf<T> has_common_path(const History<T>& h, const Vec3Of<T>& normal, const T& twist_angle) {
  using std::abs;
  return (dot(h.normal, normal) > T(-0.85)) & (abs(twist_angle) < T(1e-2));
}

// Trial force F_R - k_t du_t returned to the Coulomb bound mu |F_n| (eqs. 16-18).
template <class T>
GFEM_ALWAYS_INLINE Vec3Of<T> coulomb(const Vec3Of<T>& corotated, const Vec3Of<T>& slip_increment, const T& kt,
                                     const T& bound) {
  using std::sqrt;
  const Vec3Of<T> trial = corotated - kt * slip_increment;
  const T trial_squared = dot(trial, trial);
  return select(trial_squared <= bound * bound, trial, (bound / sqrt(trial_squared)) * trial);
}

// The law applied to touching contacts, given their normal response (normal_law,
// or the double path's Winkler law) and their co-rotated history
// (corotate_common, or the double path's general rotation; unused without
// friction).
template <class T>
GFEM_ALWAYS_INLINE Outcome<T> respond_with(const ContactLaw& law, const Kinematics<T>& k, const T& normal_speed,
                                           const Normal<T>& normal, double dt, const Vec3Of<T>& corotated) {
  Vec3Of<T> tangential{T(0.0), T(0.0), T(0.0)}, spring{T(0.0), T(0.0), T(0.0)};  // N: the force, its spring's part
  T tangential_energy(0.0);
  if (law.friction > 0.0) {
    const T kt = tangential_law_stiffness(law, k.r_eff, normal.root_delta);
    const Vec3Of<T> slip_velocity = k.relative_velocity - normal_speed * k.normal;
    const T bound = T(law.friction) * normal.friction_load;
    if (has_tangential_dashpot(law)) {
      const DampedTangential<T> damped = coulomb_with_dashpot(corotated, T(dt) * slip_velocity, slip_velocity, kt,
                                                              tangential_dashpot(law, k.m_eff, kt), bound);
      tangential = damped.force;
      spring = damped.spring;
    } else {
      tangential = coulomb(corotated, T(dt) * slip_velocity, kt, bound);
      spring = tangential;
    }
    tangential_energy = select(kt > T(0.0), T(0.5) * dot(spring, spring) / kt, T(0.0));
  }
  Outcome<T> out;
  out.history = {spring, k.normal};
  out.force = tangential - normal.force * k.normal;
  out.torque_first = cross(k.lever_first * k.normal, tangential);
  out.torque_second = cross(k.lever_second * k.normal, tangential);
  out.elastic_energy = normal.elastic_energy + tangential_energy;
  out.normal_force = normal.force;
  out.normal_stiffness = normal.stiffness;
  return out;
}

// Kinematics of sphere pairs from their nodes' state; distance > 0.
template <class T>
GFEM_ALWAYS_INLINE Kinematics<T> sphere_pair(const Vec3Of<T>& xi, const Vec3Of<T>& xj, const Vec3Of<T>& vi,
                                             const Vec3Of<T>& vj, const Vec3Of<T>& wi, const Vec3Of<T>& wj,
                                             const T& ri, const T& rj, const T& mi, const T& mj,
                                             const T& distance) {
  Kinematics<T> k;
  k.normal = (T(1.0) / distance) * (xj - xi);
  k.overlap = ri + rj - distance;
  k.lever_first = ri - T(0.5) * k.overlap;
  k.lever_second = rj - T(0.5) * k.overlap;
  k.relative_velocity = vi + cross(wi, k.lever_first * k.normal) - vj - cross(wj, -(k.lever_second * k.normal));
  k.twist_rate = T(0.5) * dot(wi + wj, k.normal);
  // R* = ri rj / (ri + rj) and m* = mi mj / (mi + mj) with one division.
  const T radius_sum = ri + rj, mass_sum = mi + mj;
  const T inverse = T(1.0) / (radius_sum * mass_sum);
  k.r_eff = ri * rj * mass_sum * inverse;
  k.m_eff = mi * mj * radius_sum * inverse;
  return k;
}

}  // namespace gfem::contact
