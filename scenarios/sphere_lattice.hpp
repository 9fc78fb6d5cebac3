#pragma once
// Regular packings of equal spheres that lie entirely inside a box.
#include <vector>

#include "solver/vec3.hpp"

namespace gfem {

enum class Lattice { cubic, hcp };

// Centres of spheres of radius r on the lattice, spacing 2 r + gap, anchored
// at lower + r. hcp: close-packed layers stacked along z (ABAB), each layer a
// triangular lattice with rows along x.
std::vector<Vec3> lattice_centres(Lattice lattice, double radius_m, double gap_m, const Vec3& lower,
                                  const Vec3& upper);

// How many centres lattice_centres would give, without making them (a double:
// a mistyped block may ask for more than any integer type holds).
double lattice_count(Lattice lattice, double radius_m, double gap_m, const Vec3& lower, const Vec3& upper);

}  // namespace gfem
