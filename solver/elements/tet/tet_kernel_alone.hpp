#pragma once
// The tetrahedron kernel of tet_kernel.hpp with every element alone: the
// same arithmetic (tet_block.hpp) on T = double instead of blocks of four in
// lanes. It gives the bits tet_internal_forces gives, whichever elements
// share a block there (tests/test_tet_blocks.cpp); the program runs the
// blocks, the tests this.
#include <cstddef>
#include <vector>

#include "solver/elements/tet/tet_kernel.hpp"

namespace gfem {

ElementTally tet_internal_forces_one_at_a_time(TetElements& tets, const std::vector<Material>& materials,
                                               const NodeStore& nodes, double dt_s, std::size_t begin,
                                               std::size_t end, TetCornerLoads& out);

}  // namespace gfem
