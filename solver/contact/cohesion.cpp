#include "solver/contact/cohesion.hpp"

#include <algorithm>
#include <numbers>

#include "solver/contact/overlap_volume.hpp"

namespace gfem {

const CohesionModelDescriptor* cohesion_model_named(std::string_view name) {
  for (const CohesionModelDescriptor& d : kCohesionModels)
    if (d.name == name) return &d;
  return nullptr;
}

CohesionResponse cohesion_response(const CohesionLaw& law, double r1, double r2, double delta) {
  if (law.model != CohesionModel::sjkr || !(delta > 0.0)) return {};
  double area, volume;  // m2, m3
  if (r2 > 0.0) {
    // The lens' circle lies at x = (d^2 - r2^2 + r1^2) / (2 d) from the first
    // centre; its radius squared is r1^2 - x^2.
    const double d = r1 + r2 - delta;
    const double x = (d * d - r2 * r2 + r1 * r1) / (2.0 * d);
    area = std::numbers::pi * std::max(r1 * r1 - x * x, 0.0);
    volume = sphere_lens_volume(r1, r2, d);
  } else {
    area = std::numbers::pi * delta * (2.0 * r1 - delta);
    volume = sphere_cap_volume(r1, delta);
  }
  return {law.energy_density * area, -law.energy_density * volume};
}

}  // namespace gfem
