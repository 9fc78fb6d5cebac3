#pragma once
// Contact laws for one material pair (Wang et al. 2006, section 2.3):
// normal Hooke, Hertz or Winkler with restitution damping (or a given normal
// dashpot), the elasto-plastic Coulomb law with co-rotated history for the
// tangential part (with an optional dashpot: contact_dashpots.hpp),
// rolling resistance (rolling_resistance.hpp) and cohesion (cohesion.hpp;
// its jkr replaces the Hertz spring by the JKR force, jkr.hpp).
#include <optional>
#include <vector>

#include "solver/contact/cohesion.hpp"
#include "solver/contact/rolling_resistance.hpp"
#include "solver/material.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// Each law's name, keys, damping and estimates: contact_law_table.hpp.
enum class NormalModel { hooke, hertz, winkler };

struct ContactLaw {
  // No law is a default: whoever builds one names it.
  explicit ContactLaw(NormalModel normal_model) : normal(normal_model) {}

  // As given in the scenario.
  NormalModel normal;
  double stiffness = 0.0;     // k_n: N/m for hooke, N/m3 for winkler, unused for hertz
  double restitution = 1.0;   // e in [0, 1]; unused where normal_damping is given
  // C_n (N s/m) of the normal dashpot C_n d(delta)/dt, instead of the one
  // calibrated from the restitution (contact_dashpots.hpp).
  std::optional<double> normal_damping;
  double friction = 0.0;      // mu >= 0
  std::optional<double> tangential_stiffness;  // N/m; empty: Mindlin 8 G* sqrt(R* delta)
  // k_t as a fraction of the normal law's tangent stiffness dF_n/d delta
  // (hooke and hertz); 2/7 makes the tangential-rotational oscillation of a
  // sphere as fast as the normal one (Schaefer, Dippel & Wolf 1996), where
  // Mindlin's makes it about 1.8 times faster and sets the stable step.
  std::optional<double> tangential_stiffness_ratio;
  bool clip_attraction = false;  // true: the normal force never pulls (raises e); refused with jkr
  // The tangential dashpot (contact_dashpots.hpp): C_s in N s/m, or its
  // ratio xi_t of the critical 2 sqrt(m* k_t); neither: none.
  double tangential_damping = 0.0;
  std::optional<double> tangential_damping_ratio;
  RollingLaw rolling;  // none by default
  CohesionLaw cohesion;  // none by default

  // Derived by make_contact_law.
  double effective_young = 0.0;   // E*, Pa
  double effective_shear = 0.0;   // G*, Pa
  double damping_coefficient = 0.0;  // the dimensionless a of restitution.hpp
};

// Fills the derived members for the two materials in contact (b may equal a;
// for a rigid wall pass the wall's material). Throws std::invalid_argument
// for a tangential_stiffness_ratio or a normal_damping on a law that refuses
// it (winkler).
ContactLaw make_contact_law(ContactLaw given, const Material& a, const Material& b);

// Normal force and stored elastic energy for an overlap.
struct NormalResponse {
  double force = 0.0;           // N, positive pushes the bodies apart
  double elastic_energy = 0.0;  // J
  double stiffness = 0.0;       // dF/d(delta), N/m, of the elastic part
};

// delta: overlap (m, > 0); delta_rate: d(delta)/dt (m/s, > 0 approaching);
// r_eff: R* (m); m_eff: m* (kg). For winkler, r1 and r2 are the radii and
// centre_distance the distance (a plane: r2 = 0, centre_distance unused).
struct NormalGeometry {
  double delta = 0.0;
  double delta_rate = 0.0;
  double r_eff = 0.0;
  double m_eff = 0.0;
  double r1 = 0.0;
  double r2 = 0.0;  // 0 for a plane
};

NormalResponse normal_response(const ContactLaw& law, const NormalGeometry& g);

// Tangential stiffness k_t at the current overlap (N/m).
double tangential_stiffness(const ContactLaw& law, double r_eff, double delta);

// Tangential history of one contact: the tangential force on the first body
// and the contact normal it was stored in.
struct TangentialHistory {
  Vec3 force = Vec3::Zero();   // N
  Vec3 normal = Vec3::Zero();  // zero: no history yet
};

// Co-rotates the stored force into the plane of `normal` keeping its length
// (eqs. 14-15): the smallest rotation taking the old normal onto the new one,
// then the twist of the pair about the normal, `twist_angle` (rad).
Vec3 corotate_tangential(const TangentialHistory& history, const Vec3& normal,
                         double twist_angle);

// One step of eqs. 16-18: trial force F_R - k_t du_t (du_t: tangential slip of
// the first body relative to the second over the step, m), returned to the
// Coulomb bound mu |F_n| when the slip criterion is exceeded.
Vec3 tangential_force(const Vec3& corotated_force, const Vec3& slip_increment, double kt,
                      double coulomb_bound);

}  // namespace gfem
