#pragma once
// The highest natural frequency of a model's finite elements, for
// `gfem check` (docs/scenarios.md, "Modal analysis"): the explicit central
// difference with the lumped mass is stable (undamped) exactly while
// dt <= 2 / omega_max, omega_max^2 the largest eigenvalue of M^-1 K over the
// unknowns; the element-wise steps (Kind::stable_step) estimate it from
// each element alone, and should be below it.
#include <optional>
#include <string>

#include "solver/model.hpp"

namespace gfem {

struct HighestMode {
  double omega_rad_s = 0.0;  // omega_max
  int unknowns = 0;
  std::string method;
  double stable_step_s() const { return 2.0 / omega_rad_s; }
};

// Spectra's Lanczos for the largest eigenvalue of M^-1/2 K M^-1/2, K the
// static analysis's (assemble_stiffness: its shell drilling regulariser of
// 1e-6 G t A changes omega_max by less than 1e-6 of it), M the lumped mass;
// only products with K, no factorisation. nullopt when the model has no
// unknowns, more than max_unknowns, or the Lanczos iteration does not
// converge (the check then says so rather than guess).
std::optional<HighestMode> highest_mode(const Model& model, int max_unknowns);

// The largest model `gfem check` solves for (a second or so).
inline constexpr int kCheckHighestModeUnknowns = 20000;

}  // namespace gfem
