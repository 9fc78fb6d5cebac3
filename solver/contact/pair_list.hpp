#pragma once
// Candidate contact pairs of one kind (sphere-sphere, sphere-plane), sorted by
// their stable 64-bit key, with the per-pair history and the per-step force
// record each pair writes (docs/architecture.md rules 1 and 3).
#include <cstdint>
#include <vector>

#include "solver/contact/contact_law.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// (first id, second id) packed so that sorting keys sorts by first, then
// second. The ids are global ids (solver/global_id.hpp), never array
// positions: the sphere ids of a sphere pair (first < second), the sphere id
// and the plane index of a plane pair, the sphere id and the facet index of
// a facet contact (walls are never renumbered). A renumbering of the
// spheres leaves every key, and so every list's order, as it was.
inline std::uint64_t pair_key(std::uint32_t first, std::uint32_t second) {
  return (std::uint64_t{first} << 32) | second;
}

// What one pair contributes this step; written only by its own pair.
struct ForceRecord {
  Vec3 force = Vec3::Zero();          // N, on the first element (the second gets -force)
  Vec3 torque_first = Vec3::Zero();   // N m
  Vec3 torque_second = Vec3::Zero();  // N m
  double elastic_energy = 0.0;        // J, normal and tangential springs
  bool touching = false;
};

struct PairList {
  std::vector<std::uint64_t> key;     // pair_key of the ids: the pair's name across renumberings
  std::vector<std::uint32_t> first;   // sphere index (position): the one of smaller id in a sphere pair
  std::vector<std::uint32_t> second;  // sphere index, or plane (facet) index
  std::vector<TangentialHistory> history;
  // The spring torque of the epsd rolling model (N m on the first body;
  // solver/contact/rolling_resistance.hpp), zero for every other law: apart
  // from `history` so that the sphere kernel's common path reads and writes
  // no more than it did without it. Sphere, plane and facet lists (the
  // node contacts leave it zero).
  std::vector<Vec3> rolling;
  std::vector<ForceRecord> record;
  // Sphere and plane lists: 1 where the pair touched at its last contact
  // stage, 0 where its record and history are known to be clear, so that the
  // many pairs of a Verlet list that are in range but apart cost the contact
  // stage no writes and the gather no reads of their records. After the
  // contact stage engaged[p] == record[p].touching. Facet lists leave it 0.
  std::vector<std::uint8_t> engaged;

  std::size_t size() const { return key.size(); }
  void resize(std::size_t n) {
    key.resize(n);
    first.resize(n);
    second.resize(n);
    history.resize(n);
    rolling.resize(n, Vec3::Zero());
    record.resize(n);
    engaged.resize(n);
  }
};

// Gives each pair of `fresh` (keys filled, sorted) the history its key had in
// `previous` (sorted), or none: one merge over both lists. Clears the records
// (resize keeps stale ones) and marks the pairs with history engaged.
void carry_history(const PairList& previous, PairList& fresh);

}  // namespace gfem
