#include "solver/contact/pair_list.hpp"

#include "solver/core/merge_by_key.hpp"

namespace gfem {

void carry_history(const PairList& previous, PairList& fresh) {
  // resize keeps stale records: every fresh pair gets a clear one.
  const auto carry = [&](std::size_t f, const TangentialHistory& history, const Vec3& rolling) {
    fresh.history[f] = history;
    fresh.rolling[f] = rolling;
    fresh.record[f] = ForceRecord{};
    fresh.engaged[f] = !history.normal.isZero();
  };
  merge_by_key(
      previous.key, fresh.key, [&](std::size_t p, std::size_t f) { carry(f, previous.history[p], previous.rolling[p]); },
      [&](std::size_t f) { carry(f, TangentialHistory{}, Vec3::Zero()); });
}

}  // namespace gfem
