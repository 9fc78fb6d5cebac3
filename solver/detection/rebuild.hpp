#pragma once
// The detection rebuild: the Verlet lists of a step whose skin test failed
// (docs/architecture.md, the "detect pairs" stage and rule 4). Counts each
// sphere's candidates, turns the counts into each sphere's own slot range,
// fills the slots, carries history by key from the old lists and builds the
// gather maps. The slots make the lists sorted by key, the same bits however
// `over_spheres` splits the spheres (rule 2).
#include "solver/contact/contact_state.hpp"
#include "solver/core/range_loop.hpp"
#include "solver/model.hpp"

namespace gfem {

// Rebuilds the sphere-sphere, sphere-plane and (with facets) sphere-facet
// lists over c.grid (binned for the current positions), their history and
// gather maps; then marks the positions of this build and counts it.
// over_spheres runs the counting and the filling over sphere ranges, in
// parallel where tasks/ passes a parallel loop.
void rebuild_contact_lists(ContactState& c, const Model& model, const RangeLoop& over_spheres);

}  // namespace gfem
