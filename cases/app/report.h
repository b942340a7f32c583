// `shearband report <run-dir>... --out <dir>`: what finished runs reproduce
// of their papers, as Markdown with the figures linked (<dir>/report.md).
//
// Runs are grouped into sets by the case name's prefix before the first
// "_" (seed003_perfect_free_rolling -> seed003). Per set:
//   runs       inertial number, wall time, peak q and its strain, peak and
//              residual stress ratio, the band measured (summary.json
//              "shear_band": angle to the minor principal direction, width
//              in grain diameters, onset), quasi-static or not
//   paper      each number the case file's [case.reference] gives, ours,
//              the difference (below)
//   orderings  each ordering the case files state, ours, reproduced or not
//   variants   runs of one case with different settings (--set): the keys
//              that differ and what they did to the peak, its strain and the band
//   figures    q, stress ratio and volumetric strain of the set's runs on
//              shared axes (<set>_<column>.png), and each run's strips
//              (ReportOptions::strip_fields, copied beside report.md)
// Peaks are given twice: from the grains' average stress (summary.json)
// and on the platens (series.csv: sigma_axial_platen -
// sigma_lateral_boundary). A directory holding failure.json and no
// summary.json is a run that stopped: listed at the end with its diagnosis
// and the largest q of its partial series.
//
// [case.reference] keys the report reads (all optional; source is the
// paper's figure or table, e.g. "003 Fig. 7"):
//   peak_q (Pa), axial_strain_at_peak_q (-), peak_stress_ratio (-),
//   residual_q (Pa), residual_stress_ratio (-), band_angle_deg (deg, to
//   the minor principal direction, folded into [0, 90]), band_width_diameters (-)
//   orderings, each a list of case names this case is compared with:
//   peak_q_above, peak_stress_ratio_above, axial_strain_at_peak_above
//   (this case's peak comes later), dilates_more_than (its largest
//   dilation, -min volumetric strain, is larger), band_onset_before (its
//   localisation onset comes at a smaller axial strain)
#pragma once

#include <string>
#include <vector>

namespace sb::cases {

struct ReportOptions {
  std::vector<std::string> runs;  // output directories of finished runs
  std::string out;                // directory for report.md and the set figures
  std::string title = "shearband: the papers' biaxial studies reproduced";
  // Fields whose strip figure (<run>/figures/<field>_strip.png) is copied
  // beside report.md ("none": no field); the other figures are linked
  // where they are.
  std::vector<std::string> strip_fields = {"effective_strain"};
};

// Throws CaseError naming the run when its summary.json is missing or not a
// biaxial run's. Returns the path of report.md.
std::string write_report(const ReportOptions& o);

}  // namespace sb::cases
