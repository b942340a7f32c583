// `shearband sweep --slurm`: the sweep as a Slurm job array, one array
// task per run that is not done (the task id is the run's index in the
// sweep; <out>/slurm/runs.txt lists them).
//
// <out>/slurm/array.sh holds the resources from the sweep file's [slurm]
// and one line, `exec shearband sweep <file> --out <out> --task
// $SLURM_ARRAY_TASK_ID`, which runs that one run in the task's place
// (sweep_pool.h exec_task: resumed if it left a checkpoint). It is
// submitted with `sbatch --parsable` (the job id kept in <out>/slurm/job_id)
// and followed with `squeue` until no task is left, then `sacct` (where
// accounting is on) says how the tasks that left no result ended, and the
// results are collected (sweep_collect.h). Every path in the script is
// absolute: the executable, the sweep file and <out> must be on a file
// system the nodes share.
#pragma once

#include "cases/app/sweep_pool.h"
#include "cases/app/sweep_spec.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sb::cases {

struct SlurmOptions {
  bool wait = true;     // follow the array until it ends (--no-wait: return once submitted)
  double poll_s = 30.0;  // s between squeue calls
};

// The array indices as Slurm's list: 0-3,7,9-10.
std::string array_list(const std::vector<std::size_t>& indices);

// array.sh's text for these runs (indices into spec.runs).
std::string array_script(const SweepSpec& spec, const std::vector<std::size_t>& indices, const PoolOptions& o);

// Write array.sh, submit it and (with wait) follow it and collect.
// CaseError when sbatch is missing or refuses the script, or an earlier
// array of this sweep is still queued. Returns the sweep's exit status.
int submit_sweep(const SweepSpec& spec, const PoolOptions& o, const SlurmOptions& s);

// How the tasks of an array ended, by sacct: "<index> <state> <exit code>"
// lines; empty where accounting is off (sacct absent or disabled).
std::vector<std::string> sacct_states(const std::string& job_id);

}  // namespace sb::cases
