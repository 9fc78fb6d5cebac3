#pragma once
// The last check of a built model: every quantity the step divides by or
// multiplies with (node masses and rotary inertias, facet areas and
// thicknesses, sphere radii, each element's stable step) finite and
// positive. Input values are each finite, but their products need not be:
// a radius of 1e150 m gives an infinite mass, a mesh scale of 1e-200 a zero
// area. Such a model would step into NaN at once; it is refused instead,
// naming the entry and the key that set the quantity. Nodes no entry claims
// (a future element kind's) are checked too, by node number.
#include <cmath>

#include "scenarios/scenario.hpp"

namespace gfem {

// Throws ScenarioError at the offending entry's key.
void check_model_quantities(const Scenario& scenario);

// "infinite", "NaN", "zero" or "negative", for a value that is not finite and positive.
const char* out_of_range_word(double value);
inline bool finite_positive(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace gfem
