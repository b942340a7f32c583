// `shearband sweep`: the runs' folders and the local pool that runs them.
//
// Each run is a child process of the same shearband executable (`run`, or
// `resume` for a run that left a checkpoint) writing to <out>/runs/<name>/,
// its stderr and stdout appended to <name>/log.txt: a run that crashes or
// is killed takes only itself down, and its log and failure.json stay
// beside its results. At most `jobs` run at once.
//
// What a folder holds decides what a sweep does with it (status_of):
//   summary.json, no failure.json   done: skipped
//   failure.json                    failed: reported, skipped (--retry-failed runs it again)
//   checkpoint.bin                  stopped: resumed (`shearband resume`)
//   series.csv(.partial), no checkpoint   killed before its first checkpoint: run again
//   nothing                         run
//
// Signals: the children are in their own process group, so a Ctrl-C at
// the terminal reaches the sweep alone; the sweep stops launching and
// passes each SIGINT/SIGTERM on to its children once, which finish their
// step, write a checkpoint and exit 4 (cases/protocols/stop_request.h: a
// second signal ends a run at once, so a child must not get one from the
// terminal and another from us).
#pragma once

#include "cases/app/sweep_spec.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sb::cases {

enum class RunStatus { kTodo, kDone, kFailed, kStopped, kPartial };
const char* status_name(RunStatus s);  // "not run", "done", "failed", "stopped", "partial"

std::filesystem::path run_dir(const std::filesystem::path& out, const SweepRun& run);
RunStatus status_of(const std::filesystem::path& dir);
// The first line of a failed run's diagnosis (failure.json "error").
std::string failure_of(const std::filesystem::path& dir);

// A run folder records the run it holds (<run>/sweep_run.json: name, case
// file, overrides). CaseError, listing them, when folders of `out` hold
// another run (the sweep file was changed, or --out is another sweep's) or
// results not made by a sweep; nothing is written.
void check_run_dirs(const SweepSpec& spec, const std::filesystem::path& out);
// Write the record into the run's folder (created) if it is not there.
void claim_run_dir(const SweepRun& run, const std::filesystem::path& dir);

struct PoolOptions {
  std::filesystem::path out;      // the sweep's folder
  std::string exe;                // the shearband executable the runs are started with
  int jobs = 1;                   // runs at once
  bool retry_failed = false;      // run failed runs again
  std::string checkpoint_every;   // passed on to each run ("" none)
  bool quiet = false;             // no progress line
  std::string again;              // the command that continues the sweep (in the stop message)
};

// The arguments after the executable for a run in `status`: `run <case>
// --out <dir> --set ...` or `resume <dir>`.
std::vector<std::string> child_args(const SweepRun& run, const std::filesystem::path& dir, RunStatus status,
                                    const PoolOptions& o);

struct PoolResult {
  std::size_t done = 0, failed = 0, stopped = 0, not_run = 0;
  bool interrupted = false;  // a signal stopped the sweep
};

// Run every run that is not done (or failed, unless retry_failed) on the
// pool, with one progress line on stderr; returns the count of each end.
// CaseError if another sweep holds <out>.
PoolResult run_pool(const SweepSpec& spec, const PoolOptions& o);

// `--task <i>` (one Slurm array task): run run i in this process's place
// (exec, stderr and stdout to its log.txt), so that the signals Slurm sends
// at the time limit reach the run itself. Returns only when there is
// nothing to run (0: done already; 1: failed, and not retried).
int exec_task(const SweepSpec& spec, std::size_t index, const PoolOptions& o);

}  // namespace sb::cases
