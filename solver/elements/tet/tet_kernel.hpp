#pragma once
// The explicit kernel of the four-node tetrahedron (docs/solids.md): lumped
// mass, internal forces f_a = V sigma grad N_a in three formulations, and
// the stable step of one element.
#include <cstddef>
#include <vector>

#include "solver/elements/element_kind.hpp"
#include "solver/elements/tet/tet_elements.hpp"
#include "solver/material.hpp"
#include "solver/node_store.hpp"

namespace gfem {

using TetCornerLoads = CornerLoads<4>;

// Adds rho V0 / 4 to each corner node's mass (translations only; rotary
// inertia untouched). Accumulates: nodes are shared.
void add_tet_lumped_mass(const TetElements& tets, const std::vector<Material>& materials, NodeStore& nodes);

// Updates the stress of elements [begin, end) and writes minus their
// internal forces into out.force (sized by the caller to tets.size(); no
// moments). updated_lagrangian: from the velocities v(n-1/2) on the mid-step
// geometry x(n) - dt/2 v(n-1/2); almansi: from x(n) and the reference;
// both with forces on x(n). linear: from u = x(n) - X, forces on the
// reference. An element whose current volume is not positive is skipped
// (zero loads, stress kept) and counted as inverted; loads that come out
// not finite are zeroed, the stress kept, and counted as non-finite.
// With tets.stiffness_damping_s = beta > 0 the forces also carry the
// viscous stress beta C : D, D = sym grad v(n-1/2) on the mid-step geometry
// (linear: on the reference), so that they are those of beta K v.
ElementTally tet_internal_forces(TetElements& tets, const std::vector<Material>& materials, const NodeStore& nodes,
                                 double dt_s, std::size_t begin, std::size_t end, TetCornerLoads& out);

// tet_stable_length / c_d on the current geometry, shortened for the
// stiffness damping by damped_stable_step (s; 0 when degenerate).
double tet_element_stable_step(const TetElements& tets, std::size_t element, const std::vector<Material>& materials,
                               const NodeStore& nodes);

}  // namespace gfem
