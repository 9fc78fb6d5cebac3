#pragma once
// Contact force kernels: each pair reads positions, velocities and its
// history at step n and writes its own force record and history for n + 1.
#include <cstddef>
#include <cstdint>

#include "solver/failure_record.hpp"
#include "solver/model.hpp"
#include "solver/contact/pair_list.hpp"

namespace gfem {

// What a range of pairs found, for the step's status and series.
struct ContactTally {
  std::uint32_t touching = 0;
  // Pairs whose overlap exceeds half the smaller radius: the run has gone wrong.
  std::uint32_t excessive_overlaps = 0;
  FailureRecord first_failure;  // the lowest pair (or sphere) of those, when any

  ContactTally& operator+=(const ContactTally& o) {
    touching += o.touching;
    excessive_overlaps += o.excessive_overlaps;
    keep_first(first_failure, o.first_failure);
    return *this;
  }
};

ContactTally compute_sphere_contacts(const Model& model, PairList& pairs, double dt_s,
                                     std::size_t begin, std::size_t end);

ContactTally compute_plane_contacts(const Model& model, PairList& pairs, double dt_s,
                                    std::size_t begin, std::size_t end);

}  // namespace gfem
