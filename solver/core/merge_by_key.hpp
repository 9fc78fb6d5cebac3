#pragma once
// One walk over two key-sorted sequences: how state carried by key (the
// pair lists' tangential history, the facet slots' feature and point)
// moves from an old list to a new one (docs/architecture.md rule 3), a
// merge in O(old + new), never a lookup per item and never by slot.
#include <algorithm>
#include <cassert>
#include <cstddef>
#include <vector>

namespace gfem {

// For each fresh[f], in ascending f: matched(p, f) where previous[p] ==
// fresh[f], else fresh_only(f). Both sequences ascending, each key at most
// once in each; keys only in `previous` are passed over.
template <class Key, class Matched, class FreshOnly>
void merge_by_key(const std::vector<Key>& previous, const std::vector<Key>& fresh, Matched&& matched,
                  FreshOnly&& fresh_only) {
  assert(std::is_sorted(previous.begin(), previous.end()) && std::is_sorted(fresh.begin(), fresh.end()));
  const std::size_t old_count = previous.size();
  std::size_t p = 0;
  for (std::size_t f = 0; f < fresh.size(); ++f) {
    const Key key = fresh[f];
    while (p < old_count && previous[p] < key) ++p;
    if (p < old_count && previous[p] == key) {
      matched(p, f);
    } else {
      fresh_only(f);
    }
  }
}

}  // namespace gfem
