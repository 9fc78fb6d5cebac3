#pragma once
// Follower pressure on the boundary faces of tetrahedra (docs/solids.md):
// the load of a face follows its current area and normal.
#include <array>
#include <cstddef>

#include "solver/elements/element_kind.hpp"
#include "solver/elements/tet/tet_elements.hpp"
#include "solver/node_store.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// The nodal forces of pressures p_a (Pa, positive pushing into the element)
// on the faces opposite corners a of the tetrahedron x: a face of current
// area A and outward normal n takes -p A n, a third on each of its corners
// (exact for a uniform pressure on a flat face). Added to loads.
void add_face_pressure(const std::array<double, 4>& pressure_pa, const std::array<Vec3, 4>& x,
                       std::array<Vec3, 4>& loads);

// add_face_pressure for elements [begin, end) of tets.face_pressure (which
// is sized to the elements), into their private corner loads out.force.
void add_tet_face_pressure_loads(const TetElements& tets, const NodeStore& nodes, std::size_t begin, std::size_t end,
                                 CornerLoads<4>& out);

}  // namespace gfem
