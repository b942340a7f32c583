// `shearband sweep <sweep.toml> --out <dir>`: a parameter study as many
// independent runs (issue 15). The sweep file (sweep_spec.h) expands into
// named runs; every run is validated before any starts; the runs go to
// <dir>/runs/<name>/ on a local pool (sweep_pool.h) or as a Slurm job
// array (sweep_slurm.h); the results are gathered into <dir>/sweep.csv and
// handed to report and csl (sweep_collect.h).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace sb::cases {

struct SweepOptions {
  std::string file;                  // the sweep file
  std::filesystem::path out;         // the sweep's folder
  std::string exe;                   // the shearband executable the runs are started with
  int jobs = 1;                      // runs at once (local pool)
  bool check = false;                // validate and list the runs, run nothing
  bool slurm = false;                // submit a Slurm job array
  bool wait = true;                  // with slurm: follow the array, then collect
  double poll_s = 30.0;              // s between squeue calls
  bool collect = false;              // gather the results only
  std::optional<std::size_t> task;   // run this one run in place (a Slurm array task)
  bool retry_failed = false;         // run failed runs again
  std::string checkpoint_every;      // passed on to each run
  bool quiet = false;                // no progress line
};

// Returns the exit status: 0 every run done (and the report and csl made),
// 1 some run failed or is not finished, 4 stopped on request (resumable).
// CaseError on a bad sweep file or run, before anything runs.
int sweep_command(const SweepOptions& o);

}  // namespace sb::cases
