// The orderings a paper states, checked on a case small enough for CI
// (issue 13, deliverable 6). 001 §4.1, Fig. 4: "raising the eta value
// results in an obvious increase of the peak stress ratio of the disc
// samples", with "increasing dilatancy", and the axial strain at the peak
// "also increases with the increasing eta value for disc samples". The
// quick case (cases/quick/biaxial_membrane.toml: 400 discs of 001's kind
// between membranes, Iwashita-Oda rolling resistance) is run at 001's
// smallest and largest eta, 1e-7 m and 1e-3 m; the full 001 set
// (cases/seed001/) is what `shearband report` checks at the paper's size.
//
// The independent value here is the paper's statement, not an earlier run:
// each ordering fails if the rolling resistance stopped acting (both runs
// would then agree within the noise of a 400-disc specimen, 0.39 against
// 0.58 in peak t/s when this was written).
#include "cases/app/run.h"
#include "cases/input/case_reader.h"
#include "cases/outputs/outputs_csv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#ifdef SHEARBAND_HAVE_RENDER
#include "lsan_mesa.h"
#endif

namespace fs = std::filesystem;
using namespace sb::cases;

namespace {

struct Outcome {
  double peak_ratio = 0.0;      // -, peak t/s
  double strain_at_peak = 0.0;  // -, axial strain at the peak t/s
  double max_dilation = 0.0;    // -, -min volumetric strain (dilation positive)
};

Outcome run_quick(const std::string& eta) {
  const fs::path out =
      fs::temp_directory_path() / ("shearband_test_orderings_" + std::to_string(::getpid()) + "_" + eta);
  fs::remove_all(out);
  auto r = CaseReader::from_file(std::string(SHEARBAND_SOURCE_DIR) + "/cases/quick/biaxial_membrane.toml");
  r.set("contact.eta=" + eta);
  r.set("figures.names=[\"curves\"]");  // the run's figures are not what is tested
  const nlohmann::json s = run_case(r, {out, true});
  Outcome o;
  o.peak_ratio = s.at("peak").at("stress_ratio").get<double>();
  o.strain_at_peak = s.at("peak").at("axial_strain_at_peak_stress_ratio").get<double>();
  const auto ev = read_csv(out / "series.csv").column("volumetric_strain");
  o.max_dilation = -*std::min_element(ev.begin(), ev.end());
  fs::remove_all(out);
  return o;
}

}  // namespace

TEST(PaperOrderings, LargerRollingResistanceRaisesPeakStrainAtPeakAndDilatancy_001) {
  const char* sanitized = std::getenv("SHEARBAND_SANITIZED");
  if (sanitized && std::string(sanitized) == "1")
    GTEST_SKIP() << "two full quick-case runs: checked in the release build (QuickCase runs the same code here)";
  const Outcome low = run_quick("1e-7"), high = run_quick("1e-3");
  RecordProperty("peak_ratio_eta_1e-7", std::to_string(low.peak_ratio));
  RecordProperty("peak_ratio_eta_1e-3", std::to_string(high.peak_ratio));
  EXPECT_GT(high.peak_ratio, low.peak_ratio);
  EXPECT_GT(high.strain_at_peak, low.strain_at_peak);
  EXPECT_GT(high.max_dilation, low.max_dilation);
}
