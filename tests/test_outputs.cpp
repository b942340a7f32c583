// Outputs of a biaxial run (cases/outputs/biaxial_outputs.*): field files at the
// requested strains, the peak and the end; the dissipation map against the
// energy ledger; extra series columns; figures and `shearband render`.
// One small run (200 grains to 2% axial strain) is shared by the tests.
#include "biaxial_fixture.h"
#include "cases/input/case_common.h"
#include "cases/input/case_reader.h"
#include "cases/input/outputs_spec.h"
#include "cases/outputs/biaxial_outputs.h"
#include "cases/outputs/outputs_csv.h"
#include "cases/protocols/biaxial_run.h"

#ifdef SHEARBAND_HAVE_RENDER
#include "render/png_io.h"

#include "lsan_mesa.h"
#endif

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace sb;
using namespace sb::cases;

namespace {

// 200 grains, Iwashita-Oda rolling resistance (001 Table 2's eta = 1e-5 m),
// the energy ledger, and fields and figures at 0, 1% and the peak and end.
test::CaseText outputs_case() {
  return {.name = "outputs_test",
          .seed = 11,
          .law = "iwashita_oda",
          .contact = {"eta = 1e-5", "rolling_stiffness = \"bardet_huang\""},
          .membrane = {"eta = 0.0"},
          .ramp_strain = 0.002,
          .more = R"([fields]
strains = [0.0, 0.01]
peak = true
end = true
statistics = true
[figures]
width = 240
height = 360
supersample = 2
)"};
}

const std::string kCase = test::biaxial_text(outputs_case());

BiaxialCase load(const std::string& text, const std::vector<std::string>& sets = {}) {
  return test::load_case(text, sets);
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// The shared run: built once for all OutputsRun tests.
class OutputsRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("shearband_test_outputs_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    case_ = new BiaxialCase(load(kCase));
    BiaxialRun run(*case_, {dir_, true});
    run.run(nlohmann::json::object());
    for (Index g : run.grains()) grains_.insert(g);
    summary_ = read_json(dir_ / "summary.json");
  }
  static void TearDownTestSuite() {
    fs::remove_all(dir_);
    delete case_;
    case_ = nullptr;
  }
  static fs::path dir_;
  static BiaxialCase* case_;
  static std::set<Index> grains_;
  static nlohmann::json summary_;
};
fs::path OutputsRun::dir_;
BiaxialCase* OutputsRun::case_ = nullptr;
std::set<Index> OutputsRun::grains_;
nlohmann::json OutputsRun::summary_;

const std::vector<std::string> kTags = {"0.0000", "0.0100", "peak", "end"};

}  // namespace

// Every per-particle field at 0, 1%, the peak and the end: one row per
// grain (the grain ids exactly), finite values, positions inside the
// specimen, mostly defined.
TEST_F(OutputsRun, WritesEveryFieldAtTheRequestedStatesWithOneRowPerGrain) {
  ASSERT_EQ(grains_.size(), 200u);
  for (const auto& tag : kTags)
    for (const auto& f : particle_field_names()) {
      const fs::path p = dir_ / "fields" / (f + "_" + tag + ".csv");
      ASSERT_TRUE(fs::exists(p)) << p;
      const CsvTable t = read_csv(p);
      ASSERT_EQ(t.columns, (std::vector<std::string>{"id", "x", "y", "r", "value", "valid"})) << p;
      ASSERT_EQ(t.rows.size(), grains_.size()) << p;
      std::set<Index> ids;
      int valid = 0;
      for (const auto& row : t.rows) {
        ids.insert(static_cast<Index>(row[0]));
        for (double v : row) ASSERT_TRUE(std::isfinite(v)) << p;
        EXPECT_GT(row[3], 0.5 * 1.24e-3) << p;  // radius of a grain, m
        valid += row[5] != 0.0 ? 1 : 0;
      }
      EXPECT_EQ(ids, grains_) << p;
      EXPECT_GT(valid, 0.8 * static_cast<double>(grains_.size())) << p;
    }
  for (const auto& tag : kTags)
    for (const char* f : {"dissipation", "polar_dissipation", "contacts", "shapes", "walls"})
      EXPECT_TRUE(fs::exists(dir_ / "fields" / (std::string(f) + "_" + tag + ".csv"))) << f << " " << tag;
  EXPECT_TRUE(fs::exists(dir_ / "fields" / "energy_ratios.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "fields" / "shapes_start.csv"));
}

// The states are where they were asked: the 1% state at the first record
// past 1%, the peak state at the runner's peak of q, the end at the end.
TEST_F(OutputsRun, StatesAreWrittenAtTheirStrains) {
  const auto& st = summary_.at("outputs").at("states");
  EXPECT_DOUBLE_EQ(st.at("0.0000").at("axial_strain").get<double>(), 0.0);
  const double e1 = st.at("0.0100").at("axial_strain").get<double>();
  EXPECT_GE(e1, 0.01);
  EXPECT_LT(e1, 0.0115);  // a record is ~0.1% of strain apart here
  EXPECT_DOUBLE_EQ(st.at("peak").at("axial_strain").get<double>(),
                   summary_.at("peak").at("axial_strain_at_peak_q").get<double>());
  EXPECT_DOUBLE_EQ(st.at("peak").at("q").get<double>(), summary_.at("peak").at("q").get<double>());
  EXPECT_DOUBLE_EQ(st.at("end").at("axial_strain").get<double>(), summary_.at("final").at("axial_strain").get<double>());
}

// At the reference state nothing has moved: effective strain and rotation
// are exactly 0 for every grain.
TEST_F(OutputsRun, FieldsAtTheReferenceStateAreZero) {
  for (const char* f : {"effective_strain", "rotation"}) {
    const CsvTable t = read_csv(dir_ / "fields" / (std::string(f) + "_0.0000.csv"));
    for (const auto& row : t.rows) ASSERT_EQ(row[t.col("value")], 0.0) << f;
  }
  // ... while at the end the specimen has strained (2% axial).
  const CsvTable e = read_csv(dir_ / "fields" / "effective_strain_end.csv");
  double mean = 0.0;
  for (const auto& row : e.rows) mean += row[e.col("value")] / static_cast<double>(e.rows.size());
  EXPECT_GT(mean, 0.005);
}

// The field rows sit where the grains are: the field file's centre of a
// grain equals its shape's centre in shapes_<tag>.csv (discs: one shape).
TEST_F(OutputsRun, FieldPositionsMatchTheShapes) {
  const CsvTable f = read_csv(dir_ / "fields" / "rotation_end.csv");
  const CsvTable s = read_csv(dir_ / "fields" / "shapes_end.csv");
  std::map<Index, std::pair<double, double>> shape_of_body;
  for (const auto& row : s.rows) shape_of_body[static_cast<Index>(row[s.col("body")])] = {row[s.col("x")], row[s.col("y")]};
  for (const auto& row : f.rows) {
    const auto& xy = shape_of_body.at(static_cast<Index>(row[0]));
    EXPECT_EQ(row[1], xy.first);
    EXPECT_EQ(row[2], xy.second);
  }
  int grains = 0, others = 0;
  for (const auto& row : s.rows) (row[s.col("grain")] != 0.0 ? grains : others) += 1;
  EXPECT_EQ(grains, 200);
  EXPECT_GT(others, 0);  // membrane discs
}

// 001 §4.3 (issue 6): the map's pixels plus what fell outside the grid sum
// to the ledger's D_slip + D_roll over the same interval; so do the polar
// sectors (001 §4.4).
TEST_F(OutputsRun, DissipationMapSumsToTheLedger) {
  const double ledger = summary_.at("energy").at("D_slip").get<double>() + summary_.at("energy").at("D_roll").get<double>();
  ASSERT_GT(ledger, 0.0);
  const CsvTable m = read_csv(dir_ / "fields" / "dissipation_end.csv");
  double pixels = 0.0;
  for (double v : m.column("value")) pixels += v;
  const double outside = summary_.at("outputs").at("states").at("end").at("dissipation").at("outside").get<double>();
  EXPECT_NEAR((pixels + outside) / ledger, 1.0, 1e-9);
  EXPECT_LT(outside, 1e-3 * ledger);  // the grid covers the specimen
  const CsvTable p = read_csv(dir_ / "fields" / "polar_dissipation_end.csv");
  double sectors = 0.0, norm = 0.0;
  for (double v : p.column("work")) sectors += v;
  for (double v : p.column("normalised")) norm += v;
  EXPECT_NEAR(sectors / ledger, 1.0, 1e-9);
  EXPECT_NEAR(norm, static_cast<double>(p.rows.size()), 1e-9);  // normalised by the mean
  // At the reference state nothing has dissipated yet.
  for (double v : read_csv(dir_ / "fields" / "dissipation_0.0000.csv").column("value")) ASSERT_EQ(v, 0.0);
}

// series.csv carries the anisotropy and contact-statistics columns, finite
// and in their ranges.
TEST_F(OutputsRun, SeriesHasAnisotropyAndContactStatistics) {
  const CsvTable s = read_csv(dir_ / "series.csv");
  for (const char* c : {"a_c", "a_n", "a_t", "stress_ratio_sff", "z_mech", "sliding_fraction", "mobilisation_mean",
                        "n_rolling", "n_sliding", "rolling_sliding_ratio"})
    ASSERT_TRUE(s.has(c)) << c;
  ASSERT_GT(s.rows.size(), 5u);
  double diff = 0.0;
  int n = 0;
  for (const auto& row : s.rows) {
    const double ac = row[s.col("a_c")], z = row[s.col("coordination")], zm = row[s.col("z_mech")];
    EXPECT_GE(ac, 0.0);
    EXPECT_LT(ac, 1.0);
    if (z > 2.0) {
      EXPECT_GE(zm, z - 1e-12);  // rattlers removed
    }
    EXPECT_GE(row[s.col("sliding_fraction")], 0.0);
    EXPECT_LE(row[s.col("sliding_fraction")], 1.0);
    EXPECT_GE(row[s.col("mobilisation_mean")], 0.0);
    EXPECT_LE(row[s.col("mobilisation_mean")], 1.0 + 1e-9);
    const double nr = row[s.col("n_rolling")], ns = row[s.col("n_sliding")];
    EXPECT_DOUBLE_EQ(row[s.col("rolling_sliding_ratio")], ns > 0.0 ? nr / ns : 0.0);
    if (row[s.col("axial_strain")] > 0.005) {
      diff += row[s.col("stress_ratio_sff")] - row[s.col("stress_ratio")];
      ++n;
    }
  }
  // The first record has no previous one: no arcs yet.
  EXPECT_EQ(s.rows[0][s.col("n_rolling")] + s.rows[0][s.col("n_sliding")], 0.0);
  EXPECT_GT(s.rows.back()[s.col("n_rolling")] + s.rows.back()[s.col("n_sliding")], 0.0);
  // The stress-force-fabric estimate follows the measured ratio (004 Fig. 10
  // in 2D): within 0.1 on average once the specimen is loaded.
  ASSERT_GT(n, 0);
  EXPECT_LT(std::fabs(diff / n), 0.1);
  // Summary numbers at the peak.
  const auto& peak = summary_.at("outputs").at("states").at("peak");
  EXPECT_GT(peak.at("anisotropy").at("a_c").get<double>(), 0.0);
  EXPECT_GT(peak.at("contacts").at("mobilisation_mean").get<double>(), 0.0);
}

// Energy ratios per 0.3% (001 Fig. 5): their sum is about 1 past the
// first interval.
TEST_F(OutputsRun, EnergyRatiosSumToAboutOne) {
  const CsvTable t = read_csv(dir_ / "fields" / "energy_ratios.csv");
  ASSERT_GE(t.rows.size(), 4u);
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    EXPECT_NEAR(t.rows[i][t.col("strain_end")] - t.rows[i][t.col("strain_begin")], 0.003, 1e-12);
    EXPECT_NEAR(t.rows[i][t.col("sum")], 1.0, 0.05) << "interval " << i;
  }
}

#ifdef SHEARBAND_HAVE_RENDER
namespace {
std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

// `shearband render` on the finished run: every figure of figures.json is
// written again byte for byte, and carries its tEXt keys.
TEST_F(OutputsRun, RenderReproducesEveryFigureByteForByte) {
  const nlohmann::json manifest = read_json(dir_ / "figures.json");
  const auto& figs = manifest.at("figures");
  ASSERT_GE(figs.size(), 40u);  // 4 states x 10 figures (no rose at 0) + 4 curves
  std::map<std::string, std::string> before;
  for (const auto& e : figs) {
    const std::string f = e.at("file").get<std::string>();
    ASSERT_TRUE(fs::exists(dir_ / f)) << f;
    before[f] = bytes(dir_ / f);
  }
  for (const auto& [f, b] : before) fs::remove(dir_ / f);
  render_outputs(dir_);
  for (const auto& [f, b] : before) {
    ASSERT_TRUE(fs::exists(dir_ / f)) << f;
    EXPECT_TRUE(bytes(dir_ / f) == b) << f << " differs after shearband render";
    const render::PngFile png = render::read_png((dir_ / f).string());
    std::map<std::string, std::string> meta(png.metadata.begin(), png.metadata.end());
    EXPECT_EQ(meta["case"], "outputs_test") << f;
    EXPECT_EQ(meta["version"].rfind("shearband ", 0), 0u) << f;
    EXPECT_FALSE(meta["field"].empty()) << f;
    EXPECT_FALSE(meta["strain"].empty()) << f;
    EXPECT_EQ(meta.count("Creation Time"), 0u) << f;
  }
  EXPECT_TRUE(fs::exists(dir_ / "figures" / "effective_strain_peak.png"));
  EXPECT_TRUE(fs::exists(dir_ / "figures" / "rotation_end.png"));
  EXPECT_TRUE(fs::exists(dir_ / "figures" / "curve_q.png"));
}
#else
// Without render/ the run still writes its fields and the manifest, and says
// the figures were skipped; `shearband render` explains itself.
TEST_F(OutputsRun, WithoutRendererFiguresAreSkippedWithANote) {
  EXPECT_TRUE(summary_.at("outputs").contains("figures_skipped"));
  EXPECT_TRUE(fs::exists(dir_ / "figures.json"));
  EXPECT_FALSE(fs::exists(dir_ / "figures"));
  EXPECT_THROW(render_outputs(dir_), std::runtime_error);
}
#endif

// ---- case keys ---------------------------------------------------------------

TEST(OutputsSpec, DefaultsWithoutSections) {
  test::CaseText t = outputs_case();
  t.more.clear();
  const BiaxialCase c = load(test::biaxial_text(t));
  ASSERT_TRUE(c.outputs);
  EXPECT_TRUE(c.outputs->fields.empty());
  EXPECT_TRUE(c.outputs->figures.empty());
  EXPECT_TRUE(c.outputs->anisotropy);
  EXPECT_FALSE(c.outputs->statistics);
}

TEST(OutputsSpec, FieldsSectionAsksForEverythingAtPeakAndEnd) {
  const BiaxialCase c = load(kCase);
  EXPECT_EQ(c.outputs->fields, field_names());
  EXPECT_TRUE(c.outputs->peak);
  EXPECT_TRUE(c.outputs->end);
  EXPECT_EQ(c.outputs->figures, figure_names());
  EXPECT_EQ(strain_tag(0.021), "0.0210");
  // Without the ledger there are no energy ratios.
  const BiaxialCase e = load(kCase, {"output.energy=false"});
  EXPECT_FALSE(e.outputs->has_field("energy_ratios"));
  EXPECT_FALSE(e.outputs->has_figure("energy_ratios"));
}

TEST(OutputsSpec, BadKeysAreRejectedByName) {
  auto fails = [](const std::vector<std::string>& sets, const std::string& key) {
    try {
      load(kCase, sets);
    } catch (const CaseError& e) {
      return std::string(e.what()).find(key) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(fails({"fields.names=[\"effective\"]"}, "fields.names"));
  EXPECT_TRUE(fails({"fields.sectors=35"}, "fields.sectors"));
  EXPECT_TRUE(fails({"fields.strains=[0.6]"}, "fields.strains"));
  EXPECT_TRUE(fails({"fields.strains=[0.01, 0.01001]"}, "fields.strains"));
  EXPECT_TRUE(fails({"fields.neighbours=\"nearby\""}, "fields.neighbours"));
  EXPECT_TRUE(fails({"fields.names=[\"rotation\"]", "figures.names=[\"force_chains\"]"}, "figures.names"));
  EXPECT_TRUE(fails({"fields.names=[\"energy_ratios\"]", "output.energy=false"}, "fields.names"));
  EXPECT_TRUE(fails({"figures.range.rotation=[0.2, -0.2]"}, "figures.range.rotation"));
  EXPECT_TRUE(fails({"figures.colour=\"red\""}, "figures.colour"));  // unknown key
  EXPECT_NO_THROW(load(kCase, {"fields.neighbours=2.5e-3", "figures.range.rotation=[-0.2, 0.2]"}));
}
