#include "cases/app/sweep.h"

#include "cases/app/sweep_collect.h"
#include "cases/app/sweep_pool.h"
#include "cases/app/sweep_slurm.h"
#include "cases/app/sweep_spec.h"

#include <cstdio>

namespace sb::cases {

namespace {

// The command line that continues this sweep (in the stop message).
std::string again_of(const SweepOptions& o) {
  std::string s = "shearband sweep " + o.file + " --out " + o.out.string();
  if (o.jobs != 1) s += " --jobs " + std::to_string(o.jobs);
  if (!o.checkpoint_every.empty()) s += " --checkpoint-every " + o.checkpoint_every;
  return s;
}

void list_runs(const SweepSpec& spec) {
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    const SweepRun& r = spec.runs[i];
    std::printf("%zu %s %s", i, r.name.c_str(), r.case_file.c_str());
    for (const auto& s : r.sets) std::printf(" --set %s", s.c_str());
    std::printf("\n");
  }
}

}  // namespace

int sweep_command(const SweepOptions& o) {
  SweepSpec spec = read_sweep(o.file);
  PoolOptions p{o.out, o.exe, o.jobs, o.retry_failed, o.checkpoint_every, o.quiet, again_of(o)};
  if (o.task) {
    // One array task checks only its own run (the submission checked all).
    SweepSpec one = spec;
    if (*o.task < spec.runs.size()) one.runs = {spec.runs[*o.task]};
    check_runs(one);
    return exec_task(spec, *o.task, p);
  }
  if (o.collect) {
    check_run_dirs(spec, o.out);
    const CollectResult c = collect_sweep(spec, o.out);
    return c.failed == 0 && c.other == 0 && c.ok ? 0 : 1;
  }
  check_runs(spec);
  if (o.check) {
    list_runs(spec);
    std::printf("%s: ok (%zu runs)\n", o.file.c_str(), spec.runs.size());
    return 0;
  }
  if (o.slurm) return submit_sweep(spec, p, {o.wait, o.poll_s});
  const PoolResult r = run_pool(spec, p);
  if (r.interrupted) return 4;
  const CollectResult c = collect_sweep(spec, o.out);
  return r.failed == 0 && c.failed == 0 && c.other == 0 && c.ok ? 0 : 1;
}

}  // namespace sb::cases
