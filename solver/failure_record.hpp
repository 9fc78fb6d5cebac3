#pragma once
// What went wrong in a step, found by a kernel: which element, where, and the
// measure that broke its limit. Kernels keep the first one of their range
// (the lowest `order`, their loop index) in their tally, so that the record a
// step reports is the same on any thread count; the words are made only
// once a step has failed (tasks/failure_report.hpp). Every element kind
// reports through this record, its elements' failures as element_* with the
// kind's index (the step graph sets it) and the kind's FailureWords.
#include <cstdint>
#include <limits>

#include "solver/vec3.hpp"

namespace gfem {

enum class FailureKind : std::uint8_t {
  none,
  sphere_overlap,       // index, other: spheres; value: overlap, limit: half the smaller radius
  sphere_coincident,    // index, other: spheres with one centre (no contact normal)
  plane_overlap,        // index: sphere, other: plane; value: overlap, limit: half the radius
  facet_overlap,        // index: sphere, other: facet; value: depth into the wall's face, limit: half the radius
  facet_centre_on_wall, // index: sphere, other: facet; the centre on the mid-surface (no contact normal)
  element_inverted,     // index: element, other: its corner with the smallest measure;
                        // value: its size, limit: that corner's measure (Kind::failure_words)
  element_non_finite,   // index: element; its internal forces came out NaN or infinite
  node_through_face,    // index: node (NodeStore), other: a solid's facet; value: depth behind the face,
                        // limit: half the face's longest edge (docs/solids.md, "Contact between bodies")
};

inline constexpr std::uint32_t kNoFailureIndex = std::numeric_limits<std::uint32_t>::max();

struct FailureRecord {
  FailureKind kind = FailureKind::none;
  std::uint64_t order = 0;                  // the kernel's loop index: the lowest is kept
  std::uint32_t index = 0;                  // the element (sphere, shell element) or node that failed
  std::uint32_t other = kNoFailureIndex;    // what it failed against (sphere, plane, facet, corner)
  Vec3 position = Vec3::Zero();             // m: the element's centre when it failed
  Vec3 other_position = Vec3::Zero();       // m: the other sphere's centre, the closest point on a facet
  double value = 0.0;                       // the measure that broke its limit (see FailureKind)
  double limit = 0.0;
  std::uint8_t element_kind = 0;            // element_*: its kind's index in ElementKinds

  bool found() const { return kind != FailureKind::none; }
};

// Keeps in `into` whichever of the two comes first by order (none counts last).
inline void keep_first(FailureRecord& into, const FailureRecord& candidate) {
  if (candidate.found() && (!into.found() || candidate.order < into.order)) into = candidate;
}

}  // namespace gfem
