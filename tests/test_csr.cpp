// The CSR builder and the merge by key of solver/core/: every row map of
// detection and the gather, and both history carries, rest on them, and on
// their keeping the input order within a row (docs/architecture.md rule 2).
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "solver/core/csr.hpp"
#include "solver/core/merge_by_key.hpp"

namespace {

struct Item {
  std::size_t row;
  std::uint32_t value;
};

// What build_csr must give: per row, its items' values in input order.
std::vector<std::vector<std::uint32_t>> naive_rows(const std::vector<Item>& items, std::size_t rows) {
  std::vector<std::vector<std::uint32_t>> out(rows);
  for (const Item& item : items) out[item.row].push_back(item.value);
  return out;
}

void build(std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& entry, const std::vector<Item>& items,
           std::size_t rows) {
  gfem::build_csr(start, entry, rows, [&](auto&& emit) {
    for (const Item& item : items) emit(item.row, item.value);
  });
}

// Items on rows drawn from the first `used` of `rows` (the rest stay empty),
// with repeated rows and values in no order.
std::vector<Item> random_items(unsigned seed, std::size_t count, std::size_t used) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> row(0, used - 1);
  std::uniform_int_distribution<std::uint32_t> value(0, 1000);
  std::vector<Item> items(count);
  for (Item& item : items) item = {row(rng), value(rng)};
  return items;
}

}  // namespace

TEST_CASE("build_csr gives each row its items as a naive grouping does", "[csr]") {
  const unsigned seed = GENERATE(1u, 2u, 3u);
  const std::size_t rows = GENERATE(std::size_t{1}, std::size_t{7}, std::size_t{300});
  const std::size_t count = GENERATE(std::size_t{0}, std::size_t{1}, std::size_t{50}, std::size_t{2000});
  CAPTURE(seed, rows, count);
  // Only some rows get items: empty rows at the start, middle and end.
  const std::vector<Item> items = random_items(seed, count, (rows + 1) / 2);
  std::vector<std::uint32_t> start{9, 9}, entry{7};  // stale content must not survive
  build(start, entry, items, rows);
  const auto expected = naive_rows(items, rows);
  REQUIRE(start.size() == rows + 1);
  CHECK(start.front() == 0);
  CHECK(start.back() == count);
  REQUIRE(entry.size() == count);
  for (std::size_t r = 0; r < rows; ++r) {
    CAPTURE(r);
    const std::vector<std::uint32_t> got(entry.begin() + start[r], entry.begin() + start[r + 1]);
    CHECK(got == expected[r]);
  }
}

TEST_CASE("build_csr keeps the input order within a row", "[csr]") {
  // Not sorted by value: the gather sums along rows in list order.
  const std::vector<Item> items{{2, 5}, {0, 8}, {2, 3}, {2, 9}, {0, 1}, {2, 3}};
  std::vector<std::uint32_t> start, entry;
  build(start, entry, items, 4);
  CHECK(start == std::vector<std::uint32_t>{0, 2, 2, 6, 6});
  CHECK(entry == std::vector<std::uint32_t>{8, 1, 5, 3, 9, 3});
}

TEST_CASE("build_csr of no items gives empty rows", "[csr]") {
  const std::size_t rows = GENERATE(std::size_t{0}, std::size_t{1}, std::size_t{5});
  CAPTURE(rows);
  std::vector<std::uint32_t> start{4, 4, 4}, entry{1, 2};
  build(start, entry, {}, rows);
  CHECK(start == std::vector<std::uint32_t>(rows + 1, 0));
  CHECK(entry.empty());
}

TEST_CASE("build_csr of one row keeps every item in order", "[csr]") {
  const std::vector<Item> items = random_items(4, 100, 1);
  std::vector<std::size_t> start;
  std::vector<std::uint32_t> entry;
  gfem::build_csr(start, entry, 1, [&](auto&& emit) {
    for (const Item& item : items) emit(item.row, item.value);
  });
  CHECK(start == std::vector<std::size_t>{0, 100});
  CHECK(entry == naive_rows(items, 1)[0]);
}

TEST_CASE("counts_to_offsets is the exclusive prefix sum with the total last", "[csr]") {
  const std::vector<std::uint32_t> counts = GENERATE(std::vector<std::uint32_t>{}, std::vector<std::uint32_t>{3},
                                                     std::vector<std::uint32_t>{0, 2, 0, 0, 5, 1});
  CAPTURE(counts);
  std::vector<std::size_t> offsets{42};
  gfem::counts_to_offsets(counts, offsets);
  REQUIRE(offsets.size() == counts.size() + 1);
  std::size_t sum = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    CHECK(offsets[r] == sum);
    sum += counts[r];
  }
  CHECK(offsets.back() == sum);
}

namespace {

// The calls merge_by_key made: (previous index or -1, fresh index), in order.
std::vector<std::pair<long, std::size_t>> merge_calls(const std::vector<std::uint64_t>& previous,
                                                      const std::vector<std::uint64_t>& fresh) {
  std::vector<std::pair<long, std::size_t>> calls;
  gfem::merge_by_key(
      previous, fresh, [&](std::size_t p, std::size_t f) { calls.emplace_back(static_cast<long>(p), f); },
      [&](std::size_t f) { calls.emplace_back(-1, f); });
  return calls;
}

using Calls = std::vector<std::pair<long, std::size_t>>;

}  // namespace

TEST_CASE("merge_by_key matches shared keys and passes over keys only in the old list", "[csr]") {
  const std::vector<std::uint64_t> previous{1, 4, 6, 9, 12}, fresh{0, 4, 5, 9, 10, 12, 20};
  CHECK(merge_calls(previous, fresh) == Calls{{-1, 0}, {1, 1}, {-1, 2}, {3, 3}, {-1, 4}, {4, 5}, {-1, 6}});
}

TEST_CASE("merge_by_key with every key shared matches each in order", "[csr]") {
  const std::vector<std::uint64_t> keys{2, 3, 7};
  CHECK(merge_calls(keys, keys) == Calls{{0, 0}, {1, 1}, {2, 2}});
}

TEST_CASE("merge_by_key with an empty side calls only fresh_only, or nothing", "[csr]") {
  const std::vector<std::uint64_t> keys{5, 8};
  CHECK(merge_calls({}, keys) == Calls{{-1, 0}, {-1, 1}});
  CHECK(merge_calls(keys, {}).empty());
  CHECK(merge_calls({}, {}).empty());
}

TEST_CASE("merge_by_key with no key shared calls fresh_only for each", "[csr]") {
  const std::vector<std::uint64_t> previous{1, 3, 100}, fresh{2, 4, 99, 101};
  CHECK(merge_calls(previous, fresh) == Calls{{-1, 0}, {-1, 1}, {-1, 2}, {-1, 3}});
}
