// A step's dissipating contacts (World's dissipation observer) binned into
// the dissipation map (001 §4.3, by contact point) and the polar
// histogram (001 §4.4, by tangential direction): each contact's sliding
// plus rolling work.
//
// With threads, the polar binning (the sector of each contact's tangent)
// is split: the list is cut in a fixed number of parts, each binned into
// a polar part of its own; the calling thread bins the map, every contact
// in list order, the others the parts (without a map, every thread
// shares them); the parts are added to the histogram in part order. The map is so the same at any thread count,
// the histogram at any count from two on (one thread sums it in list
// order: round-off) and run to run.
#pragma once

#include "analysis/dissipation_map.h"
#include "analysis/polar_histogram.h"
#include "core/world.h"

#include <exception>
#include <vector>

namespace sb {

class DissipationBinning {
 public:
  // Adds the work of each of `d` to `map` and `polar` (either may be
  // null), on up to `threads` threads (one for short lists).
  void add(const std::vector<ContactDissipation>& d, DissipationMap* map, PolarAccumulator* polar, int threads);

 private:
  std::vector<PolarAccumulator> parts_;    // per part of the list, kept from step to step
  std::vector<std::exception_ptr> failed_;  // per thread: an exception must not leave the parallel region
};

}  // namespace sb
