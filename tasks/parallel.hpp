#pragma once
// The two loops the stages run: a parallel_for and a parallel_reduce over an
// index range, calling solver kernels as body(begin, end).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <cstddef>

namespace gfem {

using IndexRange = tbb::blocked_range<std::size_t>;

// body(begin, end) over [0, n) in chunks of about `grain`.
template <class Body>
void parallel_over(std::size_t n, std::size_t grain, Body&& body) {
  tbb::parallel_for(IndexRange(0, n, grain), [&](const IndexRange& r) { body(r.begin(), r.end()); });
}

// Reduces body(begin, end) -> T over [0, n) with `join`. The result must not
// depend on how the range is split (max, integer sums, logical and): that is
// what keeps the step deterministic (docs/architecture.md rule 2).
template <class T, class Body, class Join>
T reduce_over(std::size_t n, std::size_t grain, T identity, Body&& body, Join&& join) {
  return tbb::parallel_reduce(
      IndexRange(0, n, grain), identity,
      [&](const IndexRange& r, T partial) { return join(partial, body(r.begin(), r.end())); },
      [&](T a, const T& b) { return join(a, b); });
}

}  // namespace gfem
