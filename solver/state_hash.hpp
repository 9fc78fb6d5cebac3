#pragma once
// A 64-bit fingerprint of every node's position, velocity and angular
// velocity bits, in node order, so that two runs can be compared exactly.
#include <cstdint>

#include "solver/node_store.hpp"

namespace gfem {

std::uint64_t state_hash(const NodeStore& nodes);

}  // namespace gfem
