#pragma once
// Whole-scenario checks that need the model built: spheres overlapping at
// the start, and the time step against its stable estimate.
#include "scenarios/scenario.hpp"

namespace gfem {

// Throws naming both spheres' entries if two overlap by more than the
// tolerance at t = 0.
void check_initial_overlaps(const Scenario& scenario);

// Throws naming the sphere and the wall if a sphere overlaps a mesh wall's
// face (half the wall's thickness off its mid-surface) by more than the
// tolerance times its radius at t = 0, as for planes; the run would push
// it out violently or, deeper than half the radius, fail at once.
// check_initial_overlaps calls it.
void check_initial_wall_overlaps(const Scenario& scenario);

// Throws naming the sphere, the solid and its tetrahedron if a sphere's
// centre lies inside a solid at t = 0 (check_initial_wall_overlaps sees
// only spheres within reach of a boundary face). check_initial_overlaps
// calls it.
void check_spheres_outside_solids(const Scenario& scenario);

// The entry (its file location) that made sphere `sphere`.
const SphereSource& sphere_source_of(const Scenario& scenario, std::uint32_t sphere);

// Fills scenario.time_step; warns above 0.3 of the Rayleigh step and refuses
// above it unless allow_unstable_dt. `dt_where` locates dt in the file.
void check_time_step(Scenario& scenario, const SourceLocation& dt_where);

}  // namespace gfem
