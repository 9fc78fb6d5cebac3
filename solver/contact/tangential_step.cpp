#include "solver/contact/tangential_step.hpp"

#include <cmath>

#include "solver/contact/contact_dashpots.hpp"
#include "solver/contact/jkr.hpp"
#include "solver/integration/stable_time_step.hpp"

namespace gfem {

namespace {

// The largest overlap of an undamped elastic impact at `speed`, where the
// law has a closed form for it (JKR: an energy balance); 0 otherwise.
double impact_overlap(const ContactLaw& law, double m_eff, double r_eff, double speed) {
  if (law.cohesion.model == CohesionModel::jkr) {  // adhesion's pull included: deeper than rest at any speed (jkr.hpp)
    const JkrParameters p{law.cohesion.work_of_adhesion, law.effective_young, r_eff};
    return jkr_overlap(p, jkr_largest_radius(p, 0.5 * m_eff * speed * speed));
  }
  if (speed <= 0.0) return 0.0;
  switch (law.normal) {
    case NormalModel::hooke: return speed * std::sqrt(m_eff / law.stiffness);  // v / omega_n
    case NormalModel::hertz: return hertz_impact(m_eff, r_eff, law.effective_young, speed).max_overlap;
    case NormalModel::winkler: return 0.0;  // no closed form
  }
  return 0.0;  // not an enumerator
}

}  // namespace

TangentialStep tangential_rotational_step(const ContactLaw& law, double m_eff, double r_eff, double impact_speed) {
  TangentialStep t;
  if (law.friction <= 0.0) return t;
  t.exact = law.tangential_stiffness.has_value() ||
            (law.tangential_stiffness_ratio.has_value() && law.normal == NormalModel::hooke);
  if (!t.exact) {
    t.overlap = impact_overlap(law, m_eff, r_eff, impact_speed);
    if (t.overlap <= 0.0) return t;
  }
  t.stiffness = tangential_stiffness(law, r_eff, t.exact ? 1.0 : t.overlap);  // exact: the overlap is not read
  if (t.stiffness <= 0.0) return t;
  // The mode's mass m* / 3.5 against k_t, and its tangential dashpot, whose
  // lagging force shortens the limit as the normal one's does:
  // (2 / omega)(sqrt(1 + zeta^2) - zeta), zeta = C_s / (2 sqrt(m_t k_t)).
  const double mode_mass = m_eff / 3.5;
  const double zeta = contact::tangential_dashpot(law, m_eff, t.stiffness) / (2.0 * std::sqrt(mode_mass * t.stiffness));
  t.step = 2.0 * std::sqrt(mode_mass / t.stiffness) * (std::sqrt(1.0 + zeta * zeta) - zeta);
  return t;
}

}  // namespace gfem
