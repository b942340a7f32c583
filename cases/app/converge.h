// `shearband converge`: a work-precision study of one case key (issue 14).
// The case is run once per value of the knob (a ladder, e.g.
// shear.inertial_number=1e-2,1e-3,1e-4), each run to <out>/runs/<value>/
// through the ordinary run machinery (run.h); each run's peak, residual and
// stress-ratio curve are compared with the ladder's most accurate run (the
// reference), and <out>/converge.csv, <out>/converge.png and a table on
// stdout say how far each setting is from it and what it cost.
//
// The reference: the end of the ladder known to be most accurate for the
// knob (kKnownDirections: the smallest inertial number, step safety factor,
// recording interval and local damping; the largest specimen), or the
// value given with --reference.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace sb::cases {

// "key=v1,v2,...": the case key and its values as written (each value is
// applied like --set key=value, and names its run's folder).
struct Knob {
  std::string key;
  std::vector<std::string> values;
};

// CaseError on a missing '=', an empty key or value, fewer than 2 values,
// a value repeated (as text, or as a number: "1e-3" and "0.001") or one
// that cannot name a folder.
Knob parse_knob(const std::string& text);

// Every value of the ladder through the case check (run.h check_case) with
// the --set overrides, before anything runs; the first failure throws a
// CaseError naming the knob, the value and the case's own message. Also
// rejects a knob that is one of the --set keys.
void check_ladder(const std::string& case_file, const std::vector<std::string>& sets, const Knob& knob);

struct ReferenceChoice {
  std::size_t index = 0;  // into Knob::values
  std::string why;        // e.g. "smallest shear.inertial_number (the most accurate end for this knob)"
};

// The reference run of the ladder: `reference` if given (one of the values,
// matched as text or as a number), otherwise the knob's known direction;
// CaseError when neither applies or the value is not in the ladder.
ReferenceChoice choose_reference(const Knob& knob, const std::string& reference);

// What converge reads back from a finished run (summary.json, series.csv).
struct RunMeasures {
  double wall_s = 0.0;                 // s
  std::int64_t steps = 0;              // -, all stages
  double dt = 0.0;                     // s, the step at the end
  bool quasi_static = false;           // summary.json quasi_static.ok
  double peak_stress_ratio = 0.0;      // -, peak of (sigma1 - sigma3)/(sigma1 + sigma3)
  double strain_at_peak = 0.0;         // -, axial strain at that peak
  double residual_stress_ratio = 0.0;  // -, summary.json residual.stress_ratio
  std::vector<double> axial_strain;    // -, series.csv
  std::vector<double> stress_ratio;    // -, series.csv
  // deg, the most significant band's angle to the minor principal stress
  // direction, folded into [0, 90] (summary.json shear_band.bands[0]
  // angle_deg); NaN when the run found none (or measured no band field).
  double band_angle_deg = std::numeric_limits<double>::quiet_NaN();
  // -, how far the highest recorded platen force fell below the every-step
  // peak (summary.json peak_between_records.missed_share; NaN if absent).
  double peak_missed_share = std::numeric_limits<double>::quiet_NaN();
};
// CaseError naming the file and key when something is missing.
RunMeasures read_run(const std::filesystem::path& dir);

// A run's errors against the reference (analysis/convergence.h): relative
// errors of the peak stress ratio, its axial strain and the residual stress
// ratio, and the normalised L2 difference of the stress-ratio curves over
// their common axial strain. All dimensionless.
struct RunErrors {
  double peak_stress_ratio = 0.0;
  double strain_at_peak = 0.0;
  double residual_stress_ratio = 0.0;
  double curve_l2 = 0.0;
  // deg, |band angle - the reference's|: an absolute difference (a band's
  // angle has no natural scale to divide by); NaN when either has no band.
  double band_angle_deg = std::numeric_limits<double>::quiet_NaN();
};
RunErrors errors_against(const RunMeasures& run, const RunMeasures& reference);

struct ConvergeOptions {
  std::string case_file;
  Knob knob;
  std::filesystem::path out;
  std::vector<std::string> sets;  // --set overrides applied to every run
  std::string reference;          // empty: the knob's known direction
  bool quiet = false;             // no progress on stderr
};

// One row of converge.csv.
struct ConvergeRow {
  std::string value;
  RunMeasures measures;
  RunErrors errors;
};

struct ConvergeResult {
  ReferenceChoice reference;
  std::vector<ConvergeRow> rows;  // in ladder order
};

// Check the whole ladder, run every value, write converge.csv and (with
// render/) converge.png to opts.out, and return the rows. Prints nothing.
ConvergeResult run_converge(const ConvergeOptions& opts);

// converge.csv's text (header and one line per row) and the stdout table.
std::string converge_csv(const std::string& key, const ConvergeResult& r);
std::string converge_table(const std::string& key, const ConvergeResult& r);

}  // namespace sb::cases
