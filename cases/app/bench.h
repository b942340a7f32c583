// `shearband bench`: the throughput benchmark of the engine.
//
// A dense packing of polydisperse discs (diameters uniform in 1.24-1.96 mm,
// density 2600, k_n = k_s = 8e7 N/m, friction 0.5, no gravity; 001 Table 2
// grains) between four rigid walls, sheared biaxially: the platens close at
// 0.2% axial strain per 20,000 steps while the side walls are servo-held
// at the confining stress. Preparation (not timed): random generation at
// 70% of the radii, radius expansion to a solid fraction of 0.85 and
// servo compression to the confining stress, frictionless (so the packing
// is dense and has at least 4 contacts per disc), then friction 0.5.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace sb::cases {

struct BenchOptions {
  int n = 10000;                // discs
  std::int64_t steps = 20000;   // timed steps
  int threads = 1;
  double pressure = 1e6;        // Pa, confining stress
  std::uint64_t seed = 1;
  bool quiet = false;
  std::string law = "none";     // none (= linear) or a contact.law name (core/laws.h, Laws)
  std::string clumps = "none";  // none | triangle | square: n clumps of the template (001 Table 1)
  // Per-step accumulators attached during the timed steps: none | ledger
  // (World::track_work, the stored energy measured every 100 steps as a
  // biaxial run records it) | all (the ledger, a 0.8 mm dissipation map as
  // 001 §4.3 and a 36-sector polar accumulator as 001 §4.4).
  std::string accumulators = "none";
  // Contacts recorded every this many timed steps, each record analysed as
  // a biaxial run analyses its records (average stress, coordination,
  // mobilisation histogram, sliding fraction, fabric anisotropy); 0: none.
  // -1 (the default): 500 steps with accumulators "all", none otherwise.
  std::int64_t record_every = -1;  // steps
};

// Runs the benchmark; the returned JSON is printed as the last line.
nlohmann::json run_bench(const BenchOptions& o);

}  // namespace sb::cases
