// The orderings a paper states, checked on cases small enough for CI
// (issue 13, deliverable 6): 001's on the quick case, 003's on a small
// lattice, 000's and 004's on 300 grains. 001 §4.1, Fig. 4: "raising the eta value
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
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

namespace {

// 003's lattice at a size for CI: 16 discs in the long rows, 30 rows (465
// discs, 16 x 25.6 cm), free rolling, to 3% axial strain (past the full
// lattice's peak at 0.6%). The imperfect one has one region of porosity
// 0.25 at the centre, 3 cm in radius (about 33 sites), read the shipped
// way (shaken) or jammed.
double peak_q_small_003(const std::string& file, const std::string& imperfection,
                        const std::vector<std::string>& sets) {
  std::string text;
  {
    std::ifstream f(std::string(SHEARBAND_SOURCE_DIR) + "/cases/seed003/" + file);
    std::stringstream ss;
    ss << f.rdbuf();
    text = ss.str();
  }
  // The shipped regions are sized for the full lattice: replace them.
  const std::size_t a = text.find("[[specimen.imperfection]]");
  if (a != std::string::npos) {
    const std::size_t b = text.find("\n[", text.find("[[specimen.imperfection]]", a + 1) + 1);
    text = text.substr(0, a) + imperfection + text.substr(b);
  }
  const fs::path out = fs::temp_directory_path() /
                       ("shearband_test_orderings_003_" + std::to_string(::getpid()) + "_" + std::to_string(sets.size()));
  fs::remove_all(out);
  auto r = CaseReader::from_string(text, file);
  for (const std::string& s :
       {"specimen.long_row=16", "specimen.rows=30", "shear.axial_strain=0.03", "fields.strains=[0.01]",
        "figures.names=[\"curves\"]", "fields.names=[\"effective_strain\"]"})
    r.set(s);
  for (const std::string& s : sets) r.set(s);
  const nlohmann::json s = run_case(r, {out, true});
  fs::remove_all(out);
  return s.at("peak").at("q").get<double>();
}

}  // namespace

// 003 §4.1: "the strength of the imperfect specimen is affected by the
// imperfections; it declines to 5.1 MPa less than 5.7 MPa of the even
// specimen". Both readings of the imperfect region must weaken the lattice.
TEST(PaperOrderings, ImperfectionsWeakenTheHexagonalLattice_003) {
  const char* sanitized = std::getenv("SHEARBAND_SANITIZED");
  if (sanitized && std::string(sanitized) == "1")
    GTEST_SKIP() << "three small-lattice runs: checked in the release build";
  const std::string region = "[[specimen.imperfection]]\ncentre = [0.08, 0.1283]\nradius = 0.03\n";
  const double perfect = peak_q_small_003("perfect_free_rolling.toml", "", {});
  const double shaken = peak_q_small_003("imperfect_free_rolling.toml", region, {});
  const double jammed = peak_q_small_003("imperfect_free_rolling.toml", region,
                                         {"specimen.imperfection_packing=jammed",
                                          "specimen.imperfection_growth_friction=5"});
  RecordProperty("peak_q_perfect_Pa", std::to_string(perfect));
  RecordProperty("peak_q_shaken_Pa", std::to_string(shaken));
  RecordProperty("peak_q_jammed_Pa", std::to_string(jammed));
  EXPECT_GT(perfect, shaken);
  EXPECT_GT(perfect, jammed);
}

namespace {

struct Contacts000 {
  double peak_q = 0.0;                // Pa
  double rolling_per_sliding = 0.0;   // -, mean n_rolling / n_sliding over the records to 3%
};

// 000's 2D analogue at 300 grains (the shipped 2,000 in a box scaled by
// sqrt(300/2000)), to 3% axial strain.
Contacts000 run_small_000(const std::string& file) {
  const fs::path out = fs::temp_directory_path() / ("shearband_test_orderings_000_" + std::to_string(::getpid()));
  fs::remove_all(out);
  auto r = CaseReader::from_file(std::string(SHEARBAND_SOURCE_DIR) + "/cases/seed000/" + file);
  for (const std::string& s : {"specimen.count=300", "specimen.width=0.01906", "specimen.height=0.03811",
                               "shear.axial_strain=0.03", "fields.strains=[0.01]", "figures.names=[\"curves\"]"})
    r.set(s);
  const nlohmann::json s = run_case(r, {out, true});
  const CsvTable t = read_csv(out / "series.csv");
  fs::remove_all(out);
  Contacts000 c;
  c.peak_q = s.at("peak").at("q").get<double>();
  const auto nr = t.column("n_rolling"), ns = t.column("n_sliding");
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < nr.size(); ++i)
    if (ns[i] > 0.0) {
      sum += nr[i] / ns[i];
      ++n;
    }
  c.rolling_per_sliding = n > 0 ? sum / n : 0.0;
  return c;
}

}  // namespace

// 000 (abstract, conclusion): rolling "is likely responsible for reducing
// the strength"; the moment transfer law attenuates rotation and raises
// the strength (Fig. 4); rolling contacts outnumber sliding ones, the more
// so without the law (Fig. 6).
TEST(PaperOrderings, TheMomentTransferLawRaisesStrengthAndCutsRolling_000) {
  const char* sanitized = std::getenv("SHEARBAND_SANITIZED");
  if (sanitized && std::string(sanitized) == "1")
    GTEST_SKIP() << "two small runs: checked in the release build";
  const Contacts000 free = run_small_000("free_rolling.toml"), mtl = run_small_000("mtl_strong.toml");
  RecordProperty("peak_q_free_Pa", std::to_string(free.peak_q));
  RecordProperty("peak_q_mtl_Pa", std::to_string(mtl.peak_q));
  RecordProperty("rolling_per_sliding_free", std::to_string(free.rolling_per_sliding));
  RecordProperty("rolling_per_sliding_mtl", std::to_string(mtl.rolling_per_sliding));
  EXPECT_GT(mtl.peak_q, free.peak_q);
  EXPECT_GT(free.rolling_per_sliding, 1.0);
  EXPECT_GT(free.rolling_per_sliding, mtl.rolling_per_sliding);
}

namespace {

// 004's 2D analogue at 300 grains (the shipped 2,000 in a box scaled by
// sqrt(300/2000)), constant volume, to 5% axial strain.
double peak_q_small_004(const std::string& file) {
  const fs::path out = fs::temp_directory_path() / ("shearband_test_orderings_004_" + std::to_string(::getpid()));
  fs::remove_all(out);
  auto r = CaseReader::from_file(std::string(SHEARBAND_SOURCE_DIR) + "/cases/seed004/" + file);
  for (const std::string& s : {"specimen.count=300", "specimen.width=0.0141", "specimen.height=0.0141",
                               "shear.axial_strain=0.05", "fields.strains=[0.01]", "figures.names=[\"curves\"]"})
    r.set(s);
  const nlohmann::json s = run_case(r, {out, true});
  fs::remove_all(out);
  return s.at("peak").at("q").get<double>();
}

}  // namespace

// 004 Fig. 2: "The shear strength of a sample increases steadily with the
// increase of mu_r" (constant volume; the specimens prepared alike,
// preparation.rolling = "free").
TEST(PaperOrderings, RollingResistanceRaisesTheUndrainedStrength_004) {
  const char* sanitized = std::getenv("SHEARBAND_SANITIZED");
  if (sanitized && std::string(sanitized) == "1")
    GTEST_SKIP() << "two small runs: checked in the release build";
  const double ur0 = peak_q_small_004("UR0.toml"), ur5 = peak_q_small_004("UR5.toml");
  RecordProperty("peak_q_UR0_Pa", std::to_string(ur0));
  RecordProperty("peak_q_UR5_Pa", std::to_string(ur5));
  EXPECT_GT(ur5, ur0);
}
