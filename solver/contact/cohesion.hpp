#pragma once
// Cohesion of one contact: an attraction added to the normal law's force,
// one sub-model per `cohesion` of an [[interaction]] (docs/scenarios.md,
// "Cohesion"). The sphere kernel sends the contacts of a law with cohesion
// to the one-contact path.
//   sjkr (simplified JKR, as LIGGGHTS's `cohesion sjkr`): F_c = k_c A, k_c a
//     cohesion energy density (J/m3) and A the area of the circle where the
//     two undeformed surfaces intersect: between spheres the lens' circle,
//     on a wall the cap's. It acts only while the bodies overlap, so it
//     vanishes at first touch and at separation: a conservative force with
//     potential -k_c V (V the overlap volume, dV/d(delta) = A), and no
//     pull-off force at zero overlap.
//   jkr (Johnson, Kendall & Roberts 1971; jkr.hpp): not an added force but
//     the normal law itself, Hertz with adhesion, on a `normal = "hertz"`
//     interaction: its F(a) replaces the Hertz spring (contact_law.cpp).
//     A contact exists from first touch (delta >= 0) until it is pulled
//     beyond delta_c < 0 (contact_forces.cpp keeps such pairs).
#include <array>
#include <cstdint>
#include <string_view>

namespace gfem {

enum class CohesionModel : std::uint8_t { none, sjkr, jkr };

struct CohesionModelDescriptor {
  CohesionModel model;
  std::string_view name;  // the value of `cohesion`
};

// In the enumerators' order.
inline constexpr std::array<CohesionModelDescriptor, 3> kCohesionModels{{
    {CohesionModel::none, "none"},
    {CohesionModel::sjkr, "sjkr"},
    {CohesionModel::jkr, "jkr"},
}};

constexpr const CohesionModelDescriptor& describe(CohesionModel model) {
  switch (model) {  // no default: a new model does not compile until it has a descriptor
    case CohesionModel::none: return kCohesionModels[0];
    case CohesionModel::sjkr: return kCohesionModels[1];
    case CohesionModel::jkr: return kCohesionModels[2];
  }
  __builtin_unreachable();  // not an enumerator
}

// The descriptor a scenario names; nullptr for none.
const CohesionModelDescriptor* cohesion_model_named(std::string_view name);

struct CohesionLaw {
  CohesionModel model = CohesionModel::none;
  double energy_density = 0.0;  // k_c, J/m3 (= N/m2), sjkr
  double work_of_adhesion = 0.0;  // w, J/m2 (twice the surface energy), jkr
};

struct CohesionResponse {
  double force = 0.0;   // N, > 0 pulls the bodies together
  double energy = 0.0;  // J, its potential (<= 0)
};

// The force sjkr adds: r1, r2 the radii (r2 = 0 for a wall), delta > 0 the
// overlap (m). None for jkr, which is a normal law (jkr.hpp).
CohesionResponse cohesion_response(const CohesionLaw& law, double r1, double r2, double delta);

}  // namespace gfem
