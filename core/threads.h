// The threaded loops' two rules (OpenMP), for the step (World) and for
// whatever else splits a loop over the world's threads (the dissipation
// binning, analysis/dissipation_binning.h). Without OpenMP every loop runs
// on one thread.
#pragma once

#include <algorithm>
#include <cstddef>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace sb {

// Loops shorter than this run on one thread whatever the setting: a
// thread's share must pay for clearing and summing its own force buffers
// (two arrays over all bodies) and for waking the team, a few microseconds.
// The contact loop and the integrator cost ~15-50 ns per item (README.md "Design:
// Performance budget"), so a few thousand items is where a second thread
// starts to pay. The value is a round number, not a measured optimum.
inline constexpr std::size_t kMinItemsPerThreadedLoop = 4096;

// Threads for a loop of `items` iterations: `setting` (WorldSettings::threads),
// but one for small loops.
inline int threads_for(std::size_t items, int setting) {
#ifdef _OPENMP
  return items < kMinItemsPerThreadedLoop ? 1 : std::max(1, setting);
#else
  (void)items;
  (void)setting;
  return 1;
#endif
}

// In a parallel region: this thread's number (0 outside one).
inline std::size_t thread_index() {
#ifdef _OPENMP
  return static_cast<std::size_t>(omp_get_thread_num());
#else
  return 0;
#endif
}

}  // namespace sb
