// A set of unordered index pairs (open addressing, linear probing), used
// to de-duplicate broadphase pairs (the Box2D way: "de-duplicate pairs with a key
// set"). Keys are (min, max) packed in 64 bits. World::compact_pairs
// erases the keys of the pairs it drops (erase: backward-shift deletion,
// so no tombstones slow the probes later).
#pragma once

#include "core/types.h"

#include <cstdint>
#include <vector>

namespace sb {

inline std::uint64_t pair_key(Index a, Index b) {
  const auto lo = static_cast<std::uint32_t>(a < b ? a : b);
  const auto hi = static_cast<std::uint32_t>(a < b ? b : a);
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

class PairSet {
 public:
  // Remove all keys and make room for `expected` keys at a load <= 1/2.
  void reset(std::size_t expected) {
    std::size_t cap = 64;
    while (cap < 2 * expected) cap <<= 1;
    slots_.assign(cap, kEmpty);
    size_ = 0;
  }
  // Insert; returns false if the key was present.
  bool insert(std::uint64_t key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    return insert_unchecked(key);
  }
  bool contains(std::uint64_t key) const {
    if (slots_.empty()) return false;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == key) return true;
      if (slots_[i] == kEmpty) return false;
    }
  }
  // Remove a key; returns false if it was absent. The keys after it in
  // its probe run are moved back over the hole (Knuth, TAOCP vol. 3,
  // 6.4, Algorithm R): every key stays reachable from its home slot
  // without passing an empty one.
  bool erase(std::uint64_t key) {
    if (slots_.empty()) return false;
    const std::size_t mask = slots_.size() - 1;
    std::size_t hole = hash(key) & mask;
    for (;; hole = (hole + 1) & mask) {
      if (slots_[hole] == key) break;
      if (slots_[hole] == kEmpty) return false;
    }
    for (std::size_t j = (hole + 1) & mask; slots_[j] != kEmpty; j = (j + 1) & mask) {
      // The key at j may fill the hole when the hole lies on its probe
      // path, from its home slot to j (cyclically).
      const std::size_t home = hash(slots_[j]) & mask;
      if (((j - home) & mask) >= ((j - hole) & mask)) {
        slots_[hole] = slots_[j];
        hole = j;
      }
    }
    slots_[hole] = kEmpty;
    --size_;
    return true;
  }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;  // murmur3 finaliser
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  bool insert_unchecked(std::uint64_t key) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == key) return false;
      if (slots_[i] == kEmpty) {
        slots_[i] = key;
        ++size_;
        return true;
      }
    }
  }
  void grow() {
    std::vector<std::uint64_t> old;
    old.swap(slots_);
    slots_.assign(old.empty() ? 64 : 2 * old.size(), kEmpty);
    size_ = 0;
    for (std::uint64_t k : old)
      if (k != kEmpty) insert_unchecked(k);
  }
  std::vector<std::uint64_t> slots_;
  std::size_t size_ = 0;
};

}  // namespace sb
