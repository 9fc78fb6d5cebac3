#pragma once
// How solver/ code that works over many items is handed a loop: solver/
// has no threads (docs/architecture.md, "Folders"), so tasks/ passes one
// that splits [0, n) over its workers (tasks/parallel.hpp parallel_over,
// with the stage's grain size), and tests may pass serial_loop.
#include <cstddef>
#include <functional>

namespace gfem {

// body(begin, end) over [0, n), in ranges that cover it once, perhaps at the
// same time on several threads: a body writes only what its range owns.
using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;
using RangeLoop = std::function<void(std::size_t n, const RangeBody& body)>;

inline void serial_loop(std::size_t n, const RangeBody& body) {
  if (n > 0) body(0, n);
}

}  // namespace gfem
