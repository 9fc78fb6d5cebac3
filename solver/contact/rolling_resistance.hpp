#pragma once
// Rolling resistance of one contact: a couple that opposes the relative
// rolling of the two bodies, one sub-model per `rolling_model` of an
// [[interaction]] (docs/scenarios.md, "contact laws"). Each model has one
// descriptor and one function in rolling_resistance.cpp; the sphere kernel
// sends the contacts of a law with a model to the one-contact path.
//   constant_torque (CDT): M_r = -mu_r R* F_n w_t / |w_t|, its magnitude
//     capped where it would reverse the relative spin within one step.
//   epsd (Ai, Chen, Rotter & Ooi, Powder Technology 206 (2011) 269): an
//     elastic spring k_r = 2.25 k_n mu_r^2 R*^2 on the relative rotation
//     (LIGGGHTS' epsd2 stiffness), capped at mu_r R* F_n, with an optional
//     dashpot eta_r 2 sqrt(I_r k_r) while the spring is below its cap.
#include <array>
#include <cstdint>
#include <string_view>

#include "solver/vec3.hpp"

namespace gfem {

enum class RollingModel : std::uint8_t { none, constant_torque, epsd };

struct RollingModelDescriptor {
  RollingModel model;
  std::string_view name;  // the value of `rolling_model`
  bool needs_friction;    // rolling_friction > 0 required
  bool takes_damping;     // rolling_damping_ratio allowed
};

// In the enumerators' order.
inline constexpr std::array<RollingModelDescriptor, 3> kRollingModels{{
    {RollingModel::none, "none", false, false},
    {RollingModel::constant_torque, "constant_torque", true, false},
    {RollingModel::epsd, "epsd", true, true},
}};

constexpr const RollingModelDescriptor& describe(RollingModel model) {
  switch (model) {  // no default: a new model does not compile until it has a descriptor
    case RollingModel::none: return kRollingModels[0];
    case RollingModel::constant_torque: return kRollingModels[1];
    case RollingModel::epsd: return kRollingModels[2];
  }
  __builtin_unreachable();  // not an enumerator
}

constexpr const RollingModelDescriptor* rolling_model_named(std::string_view name) {
  for (const RollingModelDescriptor& d : kRollingModels)
    if (d.name == name) return &d;
  return nullptr;
}

// The rolling part of one interaction's law, as given.
struct RollingLaw {
  RollingModel model = RollingModel::none;
  double friction = 0.0;       // mu_r, dimensionless (a lever arm of mu_r R*)
  double damping_ratio = 0.0;  // eta_r, of the critical 2 sqrt(I_r k_r) (epsd)
};

// One contact's rolling state, from the first body's point of view.
struct RollingContact {
  Vec3 normal;              // unit, first body towards the second
  Vec3 relative_spin;       // rad/s, first body's angular velocity minus the second's
  double r_eff;             // R*, m
  double normal_force;      // N, > 0 pushing apart (the cap uses max(F_n, 0))
  double normal_stiffness;  // k_n = dF_n/d delta, N/m (epsd's k_r)
  double spin_inertia;      // kg m2, (1/I_1 + 1/I_2)^-1 of the bodies' own inertias (a wall: the sphere's)
  double rolling_inertia;   // kg m2, Ai's I_r: (1/(I_1 + m_1 r_1^2) + 1/(I_2 + m_2 r_2^2))^-1
};

struct RollingResponse {
  Vec3 torque = Vec3::Zero();  // N m on the first body; the second gets -torque
  double elastic_energy = 0.0;  // J, epsd's spring
};

// epsd's rolling stiffness k_r (N m/rad).
inline double epsd_rolling_stiffness(const RollingLaw& law, double normal_stiffness, double r_eff) {
  return 2.25 * normal_stiffness * law.friction * law.friction * r_eff * r_eff;
}

// The couple of one touching contact over a step of dt (s). spring_torque
// is epsd's history (N m on the first body, in the tangent plane of the
// last step), updated; the other models leave it zero.
RollingResponse rolling_torque(const RollingLaw& law, const RollingContact& c, double dt, Vec3& spring_torque);

}  // namespace gfem
