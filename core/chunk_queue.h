// The chunks of a threaded loop, handed to the threads as they come free.
//
// Why not a fixed share per thread: on this project's 2-vCPU machine the
// two vCPUs often run at unequal speeds (two one-thread runs at once,
// doing the same work, differed by 18-44% in 6 of 12 rounds; README.md
// "Threads"), and a loop split in fixed halves waits each step for the
// slower one. Here each thread takes its own share of the chunks from the
// front, in order, and when that is done takes the last untaken chunk of
// another thread's share. The chunks a thread owns stay the same from
// step to step but for the few a faster thread takes over, so its data
// stay in its core's cache (an OpenMP schedule(dynamic) deals the chunks
// anew each step).
//
// Which thread runs a chunk changes from run to run; a loop whose results
// must repeat keeps them per chunk and combines them in chunk order.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace sb {

class ChunkQueue {
 public:
  // Outside a parallel region: `chunks` chunks for `threads` threads,
  // thread t's share [chunks t / threads, chunks (t + 1) / threads).
  void reset(std::size_t chunks, std::size_t threads) {
    if (threads > capacity_) {
      shares_ = std::make_unique<Share[]>(threads);
      capacity_ = threads;
    }
    threads_ = threads;
    for (std::size_t t = 0; t < threads; ++t)
      shares_[t].range.store(pack(chunks * t / threads, chunks * (t + 1) / threads), std::memory_order_relaxed);
  }

  // In the region, on thread t: the next chunk for it, or -1 once every
  // chunk is taken. Each chunk goes to exactly one call.
  std::ptrdiff_t take(std::size_t t) {
    std::atomic<std::uint64_t>& own = shares_[t].range;
    std::uint64_t r = own.load(std::memory_order_relaxed);
    while (lo(r) < hi(r))
      if (own.compare_exchange_weak(r, pack(lo(r) + 1, hi(r)), std::memory_order_acq_rel))
        return static_cast<std::ptrdiff_t>(lo(r));
    for (std::size_t k = 1; k < threads_; ++k) {
      std::atomic<std::uint64_t>& other = shares_[(t + k) % threads_].range;
      r = other.load(std::memory_order_relaxed);
      while (lo(r) < hi(r))
        if (other.compare_exchange_weak(r, pack(lo(r), hi(r) - 1), std::memory_order_acq_rel))
          return static_cast<std::ptrdiff_t>(hi(r) - 1);
    }
    return -1;
  }

 private:
  // A thread's untaken chunks [lo, hi), in one word so that the owner
  // (from the front) and a thief (from the back) cannot take the same one.
  struct alignas(64) Share {  // a cache line each: the owners' updates do not collide
    std::atomic<std::uint64_t> range{0};
  };
  static std::uint64_t pack(std::size_t lo, std::size_t hi) {
    return static_cast<std::uint64_t>(lo) | (static_cast<std::uint64_t>(hi) << 32);
  }
  static std::size_t lo(std::uint64_t r) { return static_cast<std::size_t>(r & 0xffffffffu); }
  static std::size_t hi(std::uint64_t r) { return static_cast<std::size_t>(r >> 32); }

  std::unique_ptr<Share[]> shares_;
  std::size_t capacity_ = 0, threads_ = 0;
};

}  // namespace sb
