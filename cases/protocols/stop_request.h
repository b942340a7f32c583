// SIGINT and SIGTERM during a run: the first asks the run to stop after
// the step it is in (it writes a checkpoint and what it has, then exits
// non-zero saying how to resume: cases/protocols/biaxial_checkpoint.cpp);
// a second of either kind ends the process at once (the handler puts both
// defaults back).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace sb::cases {

// Install the handlers (the front end, for `run` and `resume`).
void install_stop_handlers();
// A signal has asked the run to stop (and which: SIGINT or SIGTERM; 0 none),
// or, for tests, the world has reached the step set by stop_at_step().
bool stop_requested(std::int64_t step);
int stop_signal();
// For tests: stop as a signal would once the world reaches `step` (a cut
// at a chosen point of a chosen stage), or forget it and any signal.
void stop_at_step(std::int64_t step);
void clear_stop_request();

// What a run that stopped on request throws, once its checkpoint and
// outputs are written; the message says how to resume.
struct StopRequested : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace sb::cases
