#pragma once
// A 64-bit fingerprint of every node's position, velocity and angular
// velocity bits, so that two runs can be compared exactly. The nodes go in
// the order of their global ids, not of their storage: it fingerprints the
// state, not where it is stored, so a renumbering of the spheres leaves it
// unchanged and two nodes that swap ids change it. The ids themselves are
// not mixed in, so that with ids equal to positions (every run that does not
// renumber) the hash is the value it always had.
#include <cstdint>

#include "solver/node_store.hpp"

namespace gfem {

std::uint64_t state_hash(const NodeStore& nodes);

}  // namespace gfem
