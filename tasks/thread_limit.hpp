#pragma once
// Caps oneTBB's worker threads for the lifetime of the object (`--threads N`).
#include <tbb/global_control.h>

#include <memory>

namespace gfem {

class ThreadLimit {
 public:
  // threads <= 0: leave oneTBB's default (all cores).
  explicit ThreadLimit(int threads) {
    if (threads > 0)
      control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                       static_cast<std::size_t>(threads));
  }
  static int active() {
    return static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  }

 private:
  std::unique_ptr<tbb::global_control> control_;
};

}  // namespace gfem
