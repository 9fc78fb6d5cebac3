#pragma once
// Stable global ids of nodes and sphere elements (docs/architecture.md, "Ids
// and keys"): given at creation, never reused, kept by any renumbering of
// the arrays, so that contact history and checkpoints name what they mean,
// not where it happens to be stored.
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace gfem {

// 32 bits, so that a pair key packs two ids into one 64-bit word
// (solver/contact/pair_list.hpp): four billion creations per kind.
using GlobalId = std::uint32_t;

// Takes the next id of a counter. Ids are never reused, so running out is
// an error, not a wrap-around.
inline GlobalId take_id(GlobalId& next) {
  if (next == std::numeric_limits<GlobalId>::max()) throw std::length_error("out of 32-bit global ids");
  return next++;
}

}  // namespace gfem
