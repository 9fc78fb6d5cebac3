#pragma once
// What a scenario's [analysis] table asks for (docs/scenarios.md,
// "[analysis]"): today's explicit dynamic run, a static analysis (linear,
// K u = F, or nonlinear, R(u) = F in load steps), or the natural modes
// K phi = omega^2 M phi. Plain data.
#include "scenarios/scenario_error.hpp"
#include "solver/structure/nonlinear_static_settings.hpp"

namespace gfem {

enum class AnalysisType { dynamic, static_analysis, modal };
enum class StaticGeometry { linear, nonlinear };

struct AnalysisSettings {
  AnalysisType type = AnalysisType::dynamic;
  StaticGeometry geometry = StaticGeometry::linear;  // static only
  NonlinearStaticSettings newton;  // static, geometry = "nonlinear" only
  int modes = 10;         // modal only: the lowest modes wanted, 1..1000
  double shift_hz = 0.0;  // modal only: the modes nearest this frequency (Hz, >= 0)
  SourceLocation where;   // the [analysis] table, or the file's start without one
  bool structural() const { return type != AnalysisType::dynamic; }
};

// "static", "modal", "dynamic": as a scenario writes it.
const char* analysis_name(AnalysisType type);

}  // namespace gfem
