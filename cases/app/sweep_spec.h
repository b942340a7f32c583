// `shearband sweep`: the sweep file and its expansion into named runs.
//
// A sweep file is TOML read by CaseReader (cases/input/case_reader.h), so
// its keys are validated like a case file's (file:line: key = value: why;
// unknown keys rejected):
//
//   [sweep]                             # required (what makes it a sweep file); may be empty
//   base = "../seed002/mu_r_0.3_drained_dense_p100.toml"  # relative to this file
//   name = "mu_r_{mu_r}_p_{pressure}"   # template: {run}, {<key>} or {<last part of key>}
//   set = ["shear.axial_strain=0.1"]    # applied to every run
//   [grid]                              # cartesian product, first key slowest
//   contact.mu_r = [0.0, 0.3]
//   boundary.pressure = [100e3, 350e3]
//   [[run]]                             # explicit runs (each crossed with the grid)
//   name = "dense"  case = "..."  set = ["..."]
//   [report]  enabled, title, strips    # `shearband report` over the runs
//   [csl]     form = "log" | "power" | "none", p_ref
//   [slurm]   partition, time, cpus, mem, account, qos, max_running, options
//
// Every run is the base (or its [[run]]'s case) with its overrides, given
// to the run as --set key=value; a grid value is passed as written in the
// sweep file (1e-5 stays 1e-5, in the --set and in the run's name).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sb::cases {

struct SweepRun {
  std::string name;               // its folder under <out>/runs/
  std::string case_file;          // the case file, as the run is given it
  std::vector<std::string> sets;  // key=value overrides, in order applied
};

struct SlurmSpec {
  std::string partition, time, mem, account, qos;  // empty: the cluster's default
  std::int64_t cpus = 1;                           // --cpus-per-task
  std::int64_t max_running = 0;                    // --array=...%N; 0: no limit
  std::vector<std::string> options;                // further sbatch options, verbatim
};

struct SweepSpec {
  std::string file;               // the sweep file as given
  std::vector<SweepRun> runs;     // in expansion order (their index is the Slurm array index)
  std::vector<std::string> keys;  // every override key, in first-use order (sweep.csv columns)
  bool report = true;             // [report] enabled
  std::string report_title;       // empty: "sweep <file stem>"
  std::vector<std::string> report_strips{"effective_strain"};
  std::string csl_form = "log";   // "none": no critical-state line
  double csl_p_ref = 0.0;         // Pa; 0: csl's default for the form
  SlurmSpec slurm;
};

// Read and expand a sweep file. CaseError naming the file, line and key on
// a bad key, a name template that does not resolve, a name that cannot be
// a folder or is given twice, or nothing to run.
SweepSpec read_sweep(const std::string& file);

// Every run's case with its overrides through the case check (`shearband
// check`) before anything runs. CaseError listing each invalid run (its
// name, overrides and the case's own message).
void check_runs(const SweepSpec& spec);

// The key of "key=value".
std::string override_key(const std::string& assignment);

}  // namespace sb::cases
