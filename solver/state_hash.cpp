#include "solver/state_hash.hpp"

#include <algorithm>
#include <bit>
#include <numeric>
#include <vector>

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
  std::vector<std::size_t> by_id(nodes.size());
  std::iota(by_id.begin(), by_id.end(), std::size_t{0});
  if (!std::is_sorted(nodes.id.begin(), nodes.id.end()))
    std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return nodes.id[a] < nodes.id[b]; });
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const std::size_t v : by_id)
    for (const Vec3* field : {&nodes.position[v], &nodes.velocity[v], &nodes.angular_velocity[v]})
      for (int k = 0; k < 3; ++k) mix(h, (*field)[k]);
  return h;
}

}  // namespace gfem
