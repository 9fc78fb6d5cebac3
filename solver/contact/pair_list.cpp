#include "solver/contact/pair_list.hpp"

namespace gfem {

void carry_history(const PairList& previous, PairList& fresh) {
  std::size_t old_index = 0;
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    while (old_index < previous.size() && previous.key[old_index] < fresh.key[i]) ++old_index;
    if (old_index < previous.size() && previous.key[old_index] == fresh.key[i]) {
      fresh.history[i] = previous.history[old_index];
    } else {
      fresh.history[i] = TangentialHistory{};
    }
    fresh.record[i] = ForceRecord{};
    fresh.engaged[i] = !fresh.history[i].normal.isZero();
  }
}

}  // namespace gfem
