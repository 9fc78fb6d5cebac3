#include "solver/state_hash.hpp"

#include <bit>

namespace gfem {

namespace {
// FNV-1a over the 8 bytes of each double: simple, and stable across builds.
void mix(std::uint64_t& h, double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  for (int b = 0; b < 8; ++b) {
    h ^= (bits >> (8 * b)) & 0xffu;
    h *= 0x100000001b3ull;
  }
}
}  // namespace

std::uint64_t state_hash(const NodeStore& nodes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t v = 0; v < nodes.size(); ++v)
    for (const Vec3* field : {&nodes.position[v], &nodes.velocity[v], &nodes.angular_velocity[v]})
      for (int k = 0; k < 3; ++k) mix(h, (*field)[k]);
  return h;
}

}  // namespace gfem
