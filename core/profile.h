// Time spent in each phase of World::step(); field names are the phase
// names (README.md "Design"). Accumulated over steps; reset with reset().
#pragma once

#include <cstdint>

namespace sb {

struct StepProfile {
  double initialize = 0.0;         // s
  double update_shapes = 0.0;      // s, at a step's start (shapes changed between steps); after the motion it is integrate's
  double update_broadphase = 0.0;  // s
  double contact_forces = 0.0;     // s
  double bond_forces = 0.0;        // s
  double apply_loads = 0.0;        // s
  double implicit_dashpots = 0.0;  // s
  double wall_work = 0.0;          // s
  double integrate = 0.0;          // s
  double observe = 0.0;            // s
  double boundary_control = 0.0;   // s
  double check_time_step = 0.0;    // s
  std::int64_t steps = 0;
  std::int64_t proxies_moved = 0;  // broadphase re-insertions
  std::int64_t pairs_added = 0;
  std::int64_t compactions = 0;
  std::int64_t dashpot_iterations = 0;  // conjugate-gradient iterations of implicit_dashpots
  std::int64_t dashpot_rows = 0;        // implicit moment dashpots, summed over steps
  std::int64_t dashpot_rows_held = 0;   // ... of them held at their cap
  std::int64_t dashpot_passes = 0;      // solves (more than one a step: rows reached the cap)

  double total() const {
    return initialize + update_shapes + update_broadphase + contact_forces + bond_forces + apply_loads + implicit_dashpots + wall_work +
           integrate + observe + boundary_control + check_time_step;
  }
  void reset() { *this = StepProfile{}; }
};

}  // namespace sb
