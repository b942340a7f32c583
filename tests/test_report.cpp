// `shearband report` (issue 13, deliverable 6; cases/app/report.h) on runs
// written by hand here: the differences from the paper, the orderings'
// verdicts and the variants table are checked against values worked out
// from the hand-made summaries, not against an earlier report.
#include "cases/app/report.h"
#include "cases/input/case_reader.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#ifdef SHEARBAND_HAVE_RENDER
#include "lsan_mesa.h"
#endif

namespace fs = std::filesystem;
using namespace sb::cases;
using nlohmann::json;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("shearband_report_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A finished run as the report reads it: summary.json (peak, case echo
// with [case.reference]) and series.csv with a volumetric strain whose
// smallest value is min_ev.
void write_run(const fs::path& dir, const std::string& name, double peak_q, double strain_at_peak, double min_ev,
               const json& reference, double friction = 0.5) {
  fs::create_directories(dir);
  json s;
  s["peak"] = {{"q", peak_q}, {"axial_strain_at_peak_q", strain_at_peak}, {"stress_ratio", 0.4}};
  s["residual"] = {{"q", 0.8 * peak_q}, {"stress_ratio", 0.3}};
  s["wall_s"] = 1.0;
  s["case"] = {{"case", {{"name", name}, {"reference", reference}}}, {"contact", {{"friction", friction}}}};
  std::ofstream(dir / "summary.json") << s.dump(2);
  std::ofstream csv(dir / "series.csv");
  csv << "axial_strain,q,stress_ratio,volumetric_strain\n";
  csv << "0,0,0,0\n";
  csv << strain_at_peak << "," << peak_q << ",0.4," << 0.5 * min_ev << "\n";
  csv << 2.0 * strain_at_peak << "," << 0.8 * peak_q << ",0.3," << min_ev << "\n";
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The report of the runs named (folders under root), written to root/report,
// as text.
std::string report_of(const fs::path& root, const std::vector<std::string>& runs) {
  ReportOptions o;
  for (const std::string& r : runs) o.runs.push_back((root / r).string());
  o.out = (root / "report").string();
  return slurp(write_report(o));
}

}  // namespace

TEST(Report, PaperDifferencesAndOrderingsFromTheSummaries) {
  const fs::path root = scratch("orderings");
  // a: 6 MPa against the paper's 5 MPa (+20%), at 2.2% against 2.5% (-12%);
  // it states that it peaks above b (6 > 4: yes) and dilates more than b
  // (its largest dilation 0.01 against b's 0.02: no), and that it peaks
  // above c, which was not run.
  const json ref_a = {{"source", "paper Fig. 1"},
                      {"peak_q", 5e6},
                      {"axial_strain_at_peak_q", 0.025},
                      {"peak_q_above", {"set_b", "set_c"}},
                      {"dilates_more_than", {"set_b"}}};
  write_run(root / "run_a", "set_a", 6e6, 0.022, -0.01, ref_a);
  write_run(root / "run_b", "set_b", 4e6, 0.03, -0.02, json::object());
  const std::string md = report_of(root, {"run_a", "run_b"});
  EXPECT_NE(md.find("## set"), std::string::npos);
  EXPECT_NE(md.find("| run_a | peak q | 5 MPa (paper Fig. 1) | 6 MPa | +20% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| run_a | axial strain at peak q | 2.5 % (paper Fig. 1) | 2.2 % | -12% |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("0 of 2 paper values are within 10% of ours; we differ most in the peak q of run_a (+20%)."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("1 of 2 reproduced"), std::string::npos) << md;
  EXPECT_NE(md.find("| set_a peaks higher (q) than set_b (run_a, run_b) | 6e+06 against 4e+06 | yes |"), std::string::npos) << md;
  EXPECT_NE(md.find("| set_a dilates more than set_b (run_a, run_b) | 0.01 against 0.02 | **no** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| set_a peaks higher (q) than set_c | not run |"), std::string::npos) << md;
  // No band was measured in these runs: the runs table says so.
  EXPECT_NE(md.find("not measured"), std::string::npos);
  fs::remove_all(root);
}

// Two cases each run at two frictions: each run of a is held against the
// run of b at its own friction, not against b's first run.
TEST(Report, OrderingsCompareRunsMadeAtTheSameSettings) {
  const fs::path root = scratch("pairs");
  const json ref = {{"peak_q_above", {"set_b"}}};
  write_run(root / "a05", "set_a", 5e6, 0.02, -0.01, ref, 0.5);
  write_run(root / "a03", "set_a", 3e6, 0.02, -0.01, ref, 0.3);
  write_run(root / "b05", "set_b", 4e6, 0.02, -0.01, json::object(), 0.5);
  write_run(root / "b03", "set_b", 3.5e6, 0.02, -0.01, json::object(), 0.3);
  const std::string md = report_of(root, {"a05", "a03", "b05", "b03"});
  // 5 > 4 at friction 0.5: yes; 3 < 3.5 at 0.3: no (against b05 it would be 3 < 4).
  EXPECT_NE(md.find("| set_a peaks higher (q) than set_b (a05, b05) | 5e+06 against 4e+06 | yes |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| set_a peaks higher (q) than set_b (a03, b03) | 3e+06 against 3.5e+06 | **no** |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("(a03, b05)"), std::string::npos);
  EXPECT_NE(md.find("1 of 2 reproduced"), std::string::npos);
  fs::remove_all(root);
}

// One run of each case, at different loading rates: not a pair.
TEST(Report, RunsAtDifferentRatesAreNotCompared) {
  const fs::path root = scratch("rates");
  const json ref = {{"peak_q_above", {"set_b"}}};
  write_run(root / "a", "set_a", 5e6, 0.02, -0.01, ref);
  write_run(root / "b", "set_b", 4e6, 0.02, -0.01, json::object());
  // b at a tenfold inertial number (write_run echoes none for a).
  json s;
  {
    std::ifstream f(root / "b" / "summary.json");
    s = json::parse(f);
  }
  s["case"]["shear"] = {{"inertial_number", 1e-2}};
  std::ofstream(root / "b" / "summary.json") << s.dump(2);
  const std::string md = report_of(root, {"a", "b"});
  EXPECT_EQ(md.find("peaks higher (q) than set_b (a, b)"), std::string::npos) << md;
  fs::remove_all(root);
}

TEST(Report, VariantsNameTheKeyThatDiffers) {
  const fs::path root = scratch("variants");
  write_run(root / "mu05", "set_x", 5e6, 0.02, -0.01, json::object(), 0.5);
  write_run(root / "mu03", "set_x", 3e6, 0.02, -0.01, json::object(), 0.3);
  const std::string md = report_of(root, {"mu05", "mu03"});
  EXPECT_NE(md.find("| set_x | mu05 | contact.friction = 0.5 | 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| set_x | mu03 | contact.friction = 0.3 | 3 |"), std::string::npos) << md;
  fs::remove_all(root);
}

// A run that stopped has failure.json and a partial series, no summary:
// it is listed with its diagnosis and the largest q it reached.
TEST(Report, AStoppedRunIsListedWithItsDiagnosis) {
  const fs::path root = scratch("stopped");
  write_run(root / "good", "set_s", 5e6, 0.02, -0.01, json::object());
  fs::create_directories(root / "bad");
  std::ofstream(root / "bad" / "failure.json") << json{{"error", "step 7: overlap 0.6 of the radius"}}.dump();
  {
    std::ofstream p(root / "bad" / "series.csv.partial");
    p << "axial_strain,q\n0,0\n0.01,3e6\n0.02,7e6\n0.03,2e6\n";
  }
  const std::string md = report_of(root, {"good", "bad"});
  EXPECT_NE(md.find("| bad | 3 | 7, 2 | step 7: overlap 0.6 of the radius |"), std::string::npos) << md;
  fs::remove_all(root);
}

TEST(Report, AMissingRunIsNamed) {
  const fs::path root = scratch("missing");
  ReportOptions o;
  o.runs = {(root / "nothing_here").string()};
  o.out = (root / "report").string();
  try {
    write_report(o);
    FAIL() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing_here/summary.json: not found"), std::string::npos) << e.what();
  }
  o.runs.clear();
  EXPECT_THROW(write_report(o), CaseError);
  fs::remove_all(root);
}
