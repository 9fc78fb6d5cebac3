#pragma once
// The contact law applied to one touching pair of any kind (sphere-sphere,
// sphere-plane, sphere-facet): the pair's geometry and motion in, its force
// record and updated history out.
#include "solver/contact/contact_law.hpp"
#include "solver/contact/pair_list.hpp"

namespace gfem {

// Geometry and motion of one contact, from the first body's point of view.
struct ContactKinematics {
  Vec3 normal;              // unit, from the first body towards the second
  double overlap;           // m
  double lever_first;       // m, centre of the first body to the contact point
  double lever_second;      // m, centre of the second body (a facet: its mid-surface) to the contact point; 0 for a plane
  Vec3 relative_velocity;   // m/s, contact point of the first relative to the second
  double twist_rate;        // rad/s, mean spin of the pair about the normal
  double r_eff, m_eff;      // R*, m*
  double r1, r2;            // radii; r2 = 0 for a wall
  // For rolling resistance only (rolling_resistance.hpp; a law without it
  // leaves them unread): angular velocity of the first body minus the
  // second's (rad/s), and the inertias RollingContact names (kg m2).
  Vec3 relative_spin = Vec3::Zero();
  double spin_inertia = 0.0;
  double rolling_inertia = 0.0;
};

// Evaluates the law for one touching pair, writes its record and updates its
// history; returns the normal force (N, > 0 pushing apart).
double respond(const ContactLaw& law, const ContactKinematics& k, double dt, TangentialHistory& history,
               ForceRecord& record);

// As respond, and the law's rolling resistance with its spring torque
// history (N m; PairList::rolling): the contacts of spheres with spheres and
// planes. The couple goes into the record's two torques, its spring's energy
// into the elastic energy.
double respond_rolling(const ContactLaw& law, const ContactKinematics& k, double dt, TangentialHistory& history,
                       Vec3& rolling_spring, ForceRecord& record);

}  // namespace gfem
