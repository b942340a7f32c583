// ChunkQueue (core/chunk_queue.h): every chunk goes to exactly one take(),
// a thread takes its own share first and in order, then the others' from
// their back ends.
#include "core/chunk_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

using namespace sb;

// One thread alone, the other never coming: it takes its own share
// [0, 5) in order, then the absent thread's [5, 10) from the back.
TEST(ChunkQueue, AThreadAloneTakesItsShareThenTheOthersFromTheBack) {
  ChunkQueue q;
  q.reset(10, 2);
  std::vector<std::ptrdiff_t> got;
  for (std::ptrdiff_t c = q.take(0); c >= 0; c = q.take(0)) got.push_back(c);
  EXPECT_EQ(got, (std::vector<std::ptrdiff_t>{0, 1, 2, 3, 4, 9, 8, 7, 6, 5}));
  EXPECT_EQ(q.take(1), -1);  // the late thread finds nothing left
}

// Three threads, seven chunks: shares [0, 2), [2, 4), [4, 7). Thread 2
// takes one of its own; thread 0 then empties its share and takes the
// back of thread 1's (the next thread's) before thread 2's.
TEST(ChunkQueue, AThiefTakesTheNextThreadsShareFirst) {
  ChunkQueue q;
  q.reset(7, 3);
  EXPECT_EQ(q.take(2), 4);
  EXPECT_EQ(q.take(0), 0);
  EXPECT_EQ(q.take(0), 1);
  EXPECT_EQ(q.take(0), 3);
  EXPECT_EQ(q.take(0), 2);
  EXPECT_EQ(q.take(0), 6);
  EXPECT_EQ(q.take(2), 5);
  EXPECT_EQ(q.take(1), -1);
  // Reset for another loop: the shares are whole again.
  q.reset(4, 2);
  EXPECT_EQ(q.take(1), 2);
  EXPECT_EQ(q.take(0), 0);
}

// Four real threads racing for 1,000 chunks, many times over: each chunk
// is taken exactly once, whatever the interleaving.
TEST(ChunkQueue, RacingThreadsTakeEveryChunkExactlyOnce) {
  constexpr std::size_t kThreads = 4, kChunks = 1000;
  ChunkQueue q;
  for (int round = 0; round < 50; ++round) {
    q.reset(kChunks, kThreads);
    std::vector<std::atomic<int>> taken(kChunks);
    std::vector<std::thread> team;
    for (std::size_t t = 0; t < kThreads; ++t)
      team.emplace_back([&, t] {
        for (std::ptrdiff_t c = q.take(t); c >= 0; c = q.take(t)) taken[static_cast<std::size_t>(c)].fetch_add(1);
      });
    for (std::thread& th : team) th.join();
    for (std::size_t c = 0; c < kChunks; ++c) ASSERT_EQ(taken[c].load(), 1) << "chunk " << c << ", round " << round;
  }
}
