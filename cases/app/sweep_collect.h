// `shearband sweep`: the runs' results gathered into <out>/sweep.csv, and
// handed to `shearband report` (<out>/report/) and `shearband csl`
// (<out>/csl.json).
//
// sweep.csv has one row per run, in the sweep's order: name, status (done,
// failed, stopped, partial, not run), the case file, one column per
// override key (the value as given; empty where the run does not set it),
// then summary.json's main scalars (kSummaryColumns in the .cpp: peak and
// residual q and stress ratio with their strains, initial and final p and
// void ratio, the band's onset and angle, quasi-static, steps, dt, wall
// time, state hash) and failure.json's error. Numbers are written with
// round-trip precision (format_double); a value the summary lacks is
// empty, one it holds as null (NaN) is "nan". Fields are quoted as RFC
// 4180 when they hold a comma, quote or line break.
//
// report and csl are called in this process (cases/app/report.h,
// csl.h): they only read finished runs' files, so a child process would
// add nothing but argument lists; the runs themselves are children
// because they are long, may crash and have their own logs and signals.
#pragma once

#include "cases/app/sweep_pool.h"
#include "cases/app/sweep_spec.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sb::cases {

// sweep.csv's text from the runs' folders under `out`.
std::string sweep_csv(const SweepSpec& spec, const std::filesystem::path& out);

struct CollectResult {
  std::size_t done = 0, failed = 0, other = 0;  // other: stopped, partial or not run
  bool ok = true;                               // report and csl went through (or were not asked for)
};

// Write <out>/sweep.csv, then the report over the done and failed runs and
// the critical-state line over the done ones (as the sweep file's [report]
// and [csl] say). A report or csl that cannot be made is said on stderr and
// makes ok false; the table is written first whatever happens after.
CollectResult collect_sweep(const SweepSpec& spec, const std::filesystem::path& out);

}  // namespace sb::cases
