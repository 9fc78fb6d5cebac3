#pragma once
// Compressed sparse rows, built by a counting sort: the one builder of every
// row map gfem keeps (cells to spheres, cells to facets, nodes to the
// records of pairs, facet slots and element corners) and of the per-sphere
// slot ranges of the pair lists.
//
// Determinism (docs/architecture.md rule 2): within a row, items keep the
// order in which they were produced, so a sum along a row has one order
// whatever else happens; the builders here are serial, and the parallel
// two-pass fill of the pair lists (solver/detection/rebuild.cpp) gives each
// row its own fixed slots from counts_to_offsets.
#include <cassert>
#include <cstddef>
#include <vector>

namespace gfem {

// Exclusive prefix sum: offsets[0] = 0, offsets[r + 1] = offsets[r] +
// counts[r]; offsets gets counts.size() + 1 entries, the last the total.
template <class Count, class Offset>
void counts_to_offsets(const std::vector<Count>& counts, std::vector<Offset>& offsets) {
  offsets.resize(counts.size() + 1);
  offsets[0] = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) offsets[r + 1] = offsets[r] + counts[r];
}

// Builds the CSR map of `rows` rows: row r's items are entry[start[r]] up
// to entry[start[r + 1]] (start gets rows + 1 entries). for_each_item(emit)
// must call emit(row, value) once per item, row < rows; it is called twice,
// to count and then to fill, and must emit the same items in the same order
// both times. Within a row the values keep that order (a stable counting
// sort).
template <class Offset, class Value, class ForEachItem>
void build_csr(std::vector<Offset>& start, std::vector<Value>& entry, std::size_t rows, ForEachItem&& for_each_item) {
  start.assign(rows + 1, Offset{0});
  for_each_item([&](std::size_t row, const Value&) {
    assert(row < rows);
    ++start[row + 1];
  });
  for (std::size_t r = 0; r < rows; ++r) start[r + 1] += start[r];
  entry.resize(start[rows]);
  // start[r] is the fill cursor of row r: it ends at row r's end, which is
  // row r + 1's start; shifting start up by one then restores the starts.
  // No cursor array to allocate, and the same bits as with one.
  for_each_item([&](std::size_t row, const Value& value) { entry[start[row]++] = value; });
  for (std::size_t r = rows; r > 1; --r) start[r - 1] = start[r - 2];
  start[0] = Offset{0};
}

}  // namespace gfem
