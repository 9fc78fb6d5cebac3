#pragma once
// One descriptor per normal contact law: the name a scenario gives it, which
// law-dependent [[interaction]] keys it reads, how its dashpot follows from
// the restitution, what `gfem check` can estimate of its contact duration,
// and whether the sphere kernel runs it four contacts at a time. The parser,
// the checks and the kernels' routing read the table instead of comparing
// enumerators, so that a law is described in one place; describe() is the
// switch every enumerator must pass, and a missing case does not compile
// (-Werror=switch).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "solver/contact/contact_law.hpp"

namespace gfem {

// How a law treats one of the [[interaction]] keys that depend on the law.
enum class KeyUse : std::uint8_t {
  required,  // must be given
  optional,  // may be given
  unused,    // not read; given anyway, a warning names its line
  refused,   // not defined for the law; given, the scenario is refused
};

// How the dashpot coefficient a of restitution.hpp follows from e.
enum class DampingCalibration : std::uint8_t {
  linear_ratio,  // a = 2 zeta(e), closed form (exponent 1)
  tsuji_alpha,   // a = Tsuji's alpha(e), closed form (exponent 3/2)
  bisection,     // a by bisection on the integrated equation; e below 1e-3 taken as 1e-3
};

// The contact duration `gfem check` estimates for a law.
enum class ContactTimeEstimate : std::uint8_t {
  // pi / (omega0 sqrt(1 - zeta^2)), omega0 = sqrt(k / m*), and the central
  // difference's critical step 2 / omega0 (sqrt(1 + zeta^2) - zeta).
  damped_spring,
  // The elastic Hertz impact (Johnson ch. 11) at twice the fastest initial
  // speed; none when every sphere starts at rest.
  hertz_impact,
  none,  // no closed form
};

struct NormalLawDescriptor {
  NormalModel model;
  std::string_view name;              // the value of `normal` in a scenario
  KeyUse stiffness;                   // `stiffness`; unused: the law takes E* from the materials
  std::string_view stiffness_unit;    // of `stiffness`, where the law reads it
  KeyUse tangential_stiffness_ratio;  // needs the law's dF_n/d delta in closed form
  // A constant dashpot C_n (contact_dashpots.hpp): Winkler's dashpot is
  // calibrated to its delta^2 force and has no constant form here.
  KeyUse normal_damping;
  double force_exponent;              // p of F ~ delta^p at small overlaps (restitution.hpp)
  DampingCalibration damping;
  ContactTimeEstimate contact_time;
  bool has_lanes;  // a form for four contacts at once (contact_law_lanes.hpp)
};

// In the enumerators' order.
inline constexpr std::array<NormalLawDescriptor, 3> kNormalLaws{{
    {NormalModel::hooke, "hooke", KeyUse::required, "N/m", KeyUse::optional, KeyUse::optional, 1.0,
     DampingCalibration::linear_ratio, ContactTimeEstimate::damped_spring, true},
    {NormalModel::hertz, "hertz", KeyUse::unused, "", KeyUse::optional, KeyUse::optional, 1.5, DampingCalibration::tsuji_alpha,
     ContactTimeEstimate::hertz_impact, true},
    // F = k V, the overlap volume, about pi R* delta^2 at small overlaps.
    {NormalModel::winkler, "winkler", KeyUse::required, "N/m3", KeyUse::refused, KeyUse::refused, 2.0,
     DampingCalibration::bisection, ContactTimeEstimate::none, false},
}};

constexpr const NormalLawDescriptor& describe(NormalModel model) {
  switch (model) {  // no default: a new enumerator is a compile error until it has a descriptor
    case NormalModel::hooke: return kNormalLaws[0];
    case NormalModel::hertz: return kNormalLaws[1];
    case NormalModel::winkler: return kNormalLaws[2];
  }
  __builtin_unreachable();  // not an enumerator
}

// The descriptor of the law a scenario names; nullptr for no law.
constexpr const NormalLawDescriptor* normal_law_named(std::string_view name) {
  for (const NormalLawDescriptor& law : kNormalLaws)
    if (law.name == name) return &law;
  return nullptr;
}

// The sphere kernel asks this for every pair: each case is a constant, so it
// compiles to a comparison, not a load from the table.
constexpr bool has_lane_form(NormalModel model) {
  switch (model) {
    case NormalModel::hooke: return describe(NormalModel::hooke).has_lanes;
    case NormalModel::hertz: return describe(NormalModel::hertz).has_lanes;
    case NormalModel::winkler: return describe(NormalModel::winkler).has_lanes;
  }
  __builtin_unreachable();  // not an enumerator
}

namespace detail {
constexpr bool table_is_consistent() {
  for (std::size_t i = 0; i < kNormalLaws.size(); ++i) {
    const NormalLawDescriptor& law = kNormalLaws[i];
    if (&describe(law.model) != &law || static_cast<std::size_t>(law.model) != i) return false;
    if (normal_law_named(law.name) != &law || law.name.empty()) return false;  // names unique
    const bool reads_stiffness = law.stiffness == KeyUse::required || law.stiffness == KeyUse::optional;
    if (reads_stiffness == law.stiffness_unit.empty()) return false;
  }
  return true;
}
}  // namespace detail
static_assert(detail::table_is_consistent(), "kNormalLaws: one entry per NormalModel, in order, names unique");

}  // namespace gfem
