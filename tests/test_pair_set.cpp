// core/pair_set.h against std::set, the brute-force reference: the same
// answers for insert (new or duplicate), contains and size, over many
// random keys, through the set's growth and after reset().
#include "core/pair_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <tuple>
#include <vector>
#include <utility>

using namespace sb;

TEST(PairSet, KeyIsUnorderedAndPacksBothIndices) {
  EXPECT_EQ(pair_key(3, 7), pair_key(7, 3));
  EXPECT_NE(pair_key(3, 7), pair_key(3, 8));
  EXPECT_EQ(pair_key(3, 7), (std::uint64_t{7} << 32) | 3u);
  // The largest index stays apart from the empty-slot marker (all ones).
  const Index big = std::numeric_limits<Index>::max();
  EXPECT_NE(pair_key(big - 1, big), ~std::uint64_t{0});
  PairSet s;
  s.reset(0);
  EXPECT_TRUE(s.insert(pair_key(big - 1, big)));
  EXPECT_TRUE(s.contains(pair_key(big, big - 1)));
  EXPECT_TRUE(s.insert(pair_key(0, 0)));
  EXPECT_FALSE(s.insert(pair_key(0, 0)));
}

TEST(PairSet, AnEmptySetContainsNothing) {
  PairSet s;  // never reset: no slots at all
  EXPECT_FALSE(s.contains(pair_key(1, 2)));
  EXPECT_EQ(s.size(), 0u);
  EXPECT_TRUE(s.insert(pair_key(1, 2)));  // grows from nothing
  EXPECT_TRUE(s.contains(pair_key(2, 1)));
}

// Keys drawn from few indices repeat often (duplicates), from many rarely;
// the set starts small so that it grows many times.
TEST(PairSet, MatchesStdSetOverRandomKeys) {
  std::mt19937_64 rng(17);
  for (const int indices : {40, 3000, 1 << 30}) {
    std::uniform_int_distribution<Index> pick(0, indices - 1);
    PairSet s;
    s.reset(4);
    std::set<std::pair<Index, Index>> ref;
    int duplicates = 0;
    for (int round = 0; round < 2; ++round) {
      for (int i = 0; i < 60000; ++i) {
        const Index a = pick(rng), b = pick(rng);
        const bool fresh = ref.insert({std::min(a, b), std::max(a, b)}).second;
        ASSERT_EQ(s.insert(pair_key(a, b)), fresh) << a << ", " << b;
        duplicates += fresh ? 0 : 1;
        // A key drawn at random: present exactly when the reference has it.
        const Index c = pick(rng), d = pick(rng);
        ASSERT_EQ(s.contains(pair_key(c, d)), ref.count({std::min(c, d), std::max(c, d)}) == 1) << c << ", " << d;
      }
      ASSERT_EQ(s.size(), ref.size());
      for (const auto& [a, b] : ref) ASSERT_TRUE(s.contains(pair_key(b, a)));
      // reset() empties the set (and sizes it anew); the next round starts over.
      s.reset(ref.size() / 2);
      EXPECT_EQ(s.size(), 0u);
      for (const auto& [a, b] : ref) ASSERT_FALSE(s.contains(pair_key(a, b)));
      ref.clear();
    }
    if (indices == 40) {
      EXPECT_GT(duplicates, 100000);  // 820 distinct keys: nearly all repeats
    }
    if (indices == (1 << 30)) {
      EXPECT_LT(duplicates, 10);
    }
  }
}

// Insertions and erasures mixed at random, against std::set: every key
// still listed stays reachable after the moves that close a hole, and an
// erased one is gone. Few indices give long probe runs (many keys share a
// run, which wraps past the table's end in the small tables).
TEST(PairSet, EraseMatchesStdSet) {
  std::mt19937_64 rng(23);
  for (const int indices : {12, 200, 1 << 30}) {
    std::uniform_int_distribution<Index> pick(0, indices - 1);
    std::bernoulli_distribution do_erase(0.45);
    PairSet s;
    s.reset(2);
    std::set<std::pair<Index, Index>> ref;
    std::vector<std::pair<Index, Index>> listed;  // keys inserted, to erase some that are present
    std::size_t erased = 0;
    for (int i = 0; i < 200000; ++i) {
      Index a = pick(rng), b = pick(rng);
      if (do_erase(rng)) {
        if (!listed.empty() && i % 2 == 0) std::tie(a, b) = listed[rng() % listed.size()];
        const bool present = ref.erase({std::min(a, b), std::max(a, b)}) == 1;
        ASSERT_EQ(s.erase(pair_key(b, a)), present) << a << ", " << b;
        erased += present ? 1 : 0;
      } else {
        ASSERT_EQ(s.insert(pair_key(a, b)), ref.insert({std::min(a, b), std::max(a, b)}).second) << a << ", " << b;
        listed.emplace_back(a, b);
      }
      ASSERT_EQ(s.size(), ref.size());
      if (i % 1000 == 0) {
        for (const auto& [x, y] : ref) ASSERT_TRUE(s.contains(pair_key(x, y))) << x << ", " << y;
      }
    }
    for (const auto& [x, y] : ref) ASSERT_TRUE(s.contains(pair_key(x, y)));
    EXPECT_GT(erased, 1000u);
    // Erasing every key leaves a set that holds nothing.
    for (const auto& [x, y] : ref) ASSERT_TRUE(s.erase(pair_key(x, y)));
    EXPECT_EQ(s.size(), 0u);
    for (const auto& [x, y] : ref) ASSERT_FALSE(s.contains(pair_key(x, y)));
  }
  PairSet never_sized;
  EXPECT_FALSE(never_sized.erase(pair_key(1, 2)));
}
