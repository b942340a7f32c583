// The orderings a paper states, checked on cases small enough for CI
// (issue 13, deliverable 6): 001's on the quick case, 003's on a small
// lattice, 000's, 002's and 004's on 300 grains. 001 §4.1, Fig. 4: "raising the eta value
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

// These are physics checks, not memory checks: the sanitizer build, whose
// QuickCase runs the same code, skips them with a message.
bool sanitized() {
  const char* v = std::getenv("SHEARBAND_SANITIZED");
  return v && std::string(v) == "1";
}
#define SKIP_IF_SANITIZED() \
  if (sanitized()) GTEST_SKIP() << "small full runs: checked in the release build"

std::string case_text(const std::string& file) {
  std::ifstream f(std::string(SHEARBAND_SOURCE_DIR) + "/cases/" + file);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A finished run of `text` with the `sets` (curves only: the figures are
// not what is tested): its summary and series, its folder removed.
struct SmallRun {
  nlohmann::json summary;
  CsvTable series;
  double peak_q() const { return summary.at("peak").at("q").get<double>(); }
};

SmallRun run_small(const std::string& text, const std::string& name, const std::vector<std::string>& sets) {
  static int count = 0;
  const fs::path out = fs::temp_directory_path() /
                       ("shearband_test_orderings_" + std::to_string(::getpid()) + "_" + std::to_string(++count));
  fs::remove_all(out);
  auto r = CaseReader::from_string(text, name);
  for (const std::string& s : sets) r.set(s);
  r.set("figures.names=[\"curves\"]");
  SmallRun run;
  run.summary = run_case(r, {out, true});
  run.series = read_csv(out / "series.csv");
  fs::remove_all(out);
  return run;
}

SmallRun run_small(const std::string& file, const std::vector<std::string>& sets) {
  return run_small(case_text(file), file, sets);
}

}  // namespace

TEST(PaperOrderings, LargerRollingResistanceRaisesPeakStrainAtPeakAndDilatancy_001) {
  SKIP_IF_SANITIZED();
  struct Outcome {
    double peak_ratio, strain_at_peak, max_dilation;  // -, -, - (-min volumetric strain)
  };
  auto run = [](const std::string& eta) {
    const SmallRun r = run_small("quick/biaxial_membrane.toml", {"contact.eta=" + eta});
    const auto ev = r.series.column("volumetric_strain");
    return Outcome{r.summary.at("peak").at("stress_ratio").get<double>(),
                   r.summary.at("peak").at("axial_strain_at_peak_stress_ratio").get<double>(),
                   -*std::min_element(ev.begin(), ev.end())};
  };
  const Outcome low = run("1e-7"), high = run("1e-3");
  RecordProperty("peak_ratio_eta_1e-7", std::to_string(low.peak_ratio));
  RecordProperty("peak_ratio_eta_1e-3", std::to_string(high.peak_ratio));
  EXPECT_GT(high.peak_ratio, low.peak_ratio);
  EXPECT_GT(high.strain_at_peak, low.strain_at_peak);
  EXPECT_GT(high.max_dilation, low.max_dilation);
}

// 003 §4.1: "the strength of the imperfect specimen is affected by the
// imperfections; it declines to 5.1 MPa less than 5.7 MPa of the even
// specimen". Both readings of the imperfect region must weaken the lattice.
// 003's lattice at a size for CI: 16 discs in the long rows, 30 rows (465
// discs, 16 x 25.6 cm), free rolling, to 3% axial strain (past the full
// lattice's peak at 0.6%); the imperfect one has one region of porosity
// 0.25 at the centre, 3 cm in radius (about 33 sites), shaken (as shipped)
// or jammed.
TEST(PaperOrderings, ImperfectionsWeakenTheHexagonalLattice_003) {
  SKIP_IF_SANITIZED();
  const std::vector<std::string> small = {"specimen.long_row=16", "specimen.rows=30", "shear.axial_strain=0.03",
                                          "fields.strains=[0.01]", "fields.names=[\"effective_strain\"]"};
  // The shipped regions are sized for the full lattice: replaced by one.
  std::string imperfect = case_text("seed003/imperfect_free_rolling.toml");
  const std::size_t a = imperfect.find("[[specimen.imperfection]]");
  const std::size_t b = imperfect.find("\n[", imperfect.find("[[specimen.imperfection]]", a + 1) + 1);
  imperfect = imperfect.substr(0, a) + "[[specimen.imperfection]]\ncentre = [0.08, 0.1283]\nradius = 0.03\n" +
              imperfect.substr(b);
  std::vector<std::string> jam = small;
  jam.push_back("specimen.imperfection_packing=jammed");
  jam.push_back("specimen.imperfection_growth_friction=5");
  const double perfect = run_small("seed003/perfect_free_rolling.toml", small).peak_q();
  const double shaken = run_small(imperfect, "imperfect.toml", small).peak_q();
  const double jammed = run_small(imperfect, "imperfect.toml", jam).peak_q();
  RecordProperty("peak_q_perfect_Pa", std::to_string(perfect));
  RecordProperty("peak_q_shaken_Pa", std::to_string(shaken));
  RecordProperty("peak_q_jammed_Pa", std::to_string(jammed));
  EXPECT_GT(perfect, shaken);
  EXPECT_GT(perfect, jammed);
}

// 000 (abstract, conclusion): rolling "is likely responsible for reducing
// the strength"; the moment transfer law attenuates rotation and raises
// the strength (Fig. 4); rolling contacts outnumber sliding ones, the more
// so without the law (Fig. 6). 000's 2D analogue at 300 grains (the
// shipped 2,000 in a box scaled by sqrt(300/2000)), to 3% axial strain.
TEST(PaperOrderings, TheMomentTransferLawRaisesStrengthAndCutsRolling_000) {
  SKIP_IF_SANITIZED();
  struct Contacts {
    double peak_q, rolling_per_sliding;  // Pa; -, mean n_rolling / n_sliding over the records
  };
  auto run = [](const std::string& file) {
    const SmallRun r = run_small("seed000/" + file, {"specimen.count=300", "specimen.width=0.01906",
                                                     "specimen.height=0.03811", "shear.axial_strain=0.03",
                                                     "fields.strains=[0.01]"});
    const auto nr = r.series.column("n_rolling"), ns = r.series.column("n_sliding");
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < nr.size(); ++i)
      if (ns[i] > 0.0) {
        sum += nr[i] / ns[i];
        ++n;
      }
    return Contacts{r.peak_q(), n > 0 ? sum / n : 0.0};
  };
  const Contacts free = run("free_rolling.toml"), mtl = run("mtl_strong.toml");
  RecordProperty("peak_q_free_Pa", std::to_string(free.peak_q));
  RecordProperty("peak_q_mtl_Pa", std::to_string(mtl.peak_q));
  RecordProperty("rolling_per_sliding_free", std::to_string(free.rolling_per_sliding));
  RecordProperty("rolling_per_sliding_mtl", std::to_string(mtl.rolling_per_sliding));
  EXPECT_GT(mtl.peak_q, free.peak_q);
  EXPECT_GT(free.rolling_per_sliding, 1.0);
  EXPECT_GT(free.rolling_per_sliding, mtl.rolling_per_sliding);
}

// 004 Fig. 2: "The shear strength of a sample increases steadily with the
// increase of mu_r" (constant volume; the specimens prepared alike,
// preparation.rolling = "free"). 004's 2D analogue at 300 grains (a box
// scaled by sqrt(300/2000)), to 5% axial strain.
TEST(PaperOrderings, RollingResistanceRaisesTheUndrainedStrength_004) {
  SKIP_IF_SANITIZED();
  auto peak = [](const std::string& file) {
    return run_small("seed004/" + file, {"specimen.count=300", "specimen.width=0.0141", "specimen.height=0.0141",
                                         "shear.axial_strain=0.05", "fields.strains=[0.01]"})
        .peak_q();
  };
  const double ur0 = peak("UR0.toml"), ur5 = peak("UR5.toml");
  RecordProperty("peak_q_UR0_Pa", std::to_string(ur0));
  RecordProperty("peak_q_UR5_Pa", std::to_string(ur5));
  EXPECT_GT(ur5, ur0);
}

// 002 Figs. 5 and 10 (p0 = 100 kPa, dense, mu_r from 0 to 1): a larger
// mu_r is stronger, at constant volume in q and drained in the peak
// stress ratio. 002's 2D analogue at 300 grains (the shipped 2,000 in a
// square scaled by sqrt(300/2000)), to 5% axial strain, mu_r = 0 and 0.3.
TEST(PaperOrderings, RollingResistanceRaisesTheStrength_002) {
  SKIP_IF_SANITIZED();
  auto run = [](const std::string& file) {
    return run_small("seed002/" + file, {"specimen.count=300", "specimen.width=0.0048", "specimen.height=0.0048",
                                         "shear.axial_strain=0.05", "fields.strains=[0.01]"});
  };
  const SmallRun cv0 = run("mu_r_0.0_cv_dense_p100.toml"), cv3 = run("mu_r_0.3_cv_dense_p100.toml");
  const SmallRun dr0 = run("mu_r_0.0_drained_dense_p100.toml"), dr3 = run("mu_r_0.3_drained_dense_p100.toml");
  auto ratio = [](const SmallRun& r) { return r.summary.at("peak").at("stress_ratio").get<double>(); };
  RecordProperty("cv_peak_q_mu_r_0_Pa", std::to_string(cv0.peak_q()));
  RecordProperty("cv_peak_q_mu_r_0.3_Pa", std::to_string(cv3.peak_q()));
  RecordProperty("drained_peak_ratio_mu_r_0", std::to_string(ratio(dr0)));
  RecordProperty("drained_peak_ratio_mu_r_0.3", std::to_string(ratio(dr3)));
  EXPECT_GT(cv3.peak_q(), cv0.peak_q());
  EXPECT_GT(ratio(dr3), ratio(dr0));
}
