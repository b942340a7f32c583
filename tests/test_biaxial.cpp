// The biaxial test (cases/protocols/biaxial_*): small versions of the cases, checked
// against the boundary conditions they promise.
#include "biaxial_fixture.h"
#include "cases/input/case_common.h"
#include "cases/input/case_reader.h"
#include "cases/protocols/biaxial_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace sb;
using namespace sb::cases;

namespace {

// A random specimen of ~300 discs of 001's grading, membranes, smooth
// platens (so the specimen carries no boundary shear).
const std::string kRandomCase = test::biaxial_text({.seed = 5,
                                                     .count = 300,
                                                     .width = 0.019,
                                                     .height = 0.038,
                                                     .expansion_steps = 1500,
                                                     .tolerance = 0.01,
                                                     .unbalanced = 0.01,
                                                     .axial_strain = 0.05,
                                                     .energy = false});

BiaxialCase load(const std::string& text, const std::vector<std::string>& sets = {}) {
  return test::load_case(text, sets);
}

fs::path out_dir(const std::string& name) { return test::fresh_dir("biaxial", name); }

// Read one column of series.csv.
std::vector<double> column(const fs::path& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  const auto idx = static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string v;
    for (std::size_t i = 0; i <= idx; ++i) std::getline(ls, v, ',');
    out.push_back(std::stod(v));
  }
  return out;
}

bool inside(const std::vector<Vec2>& poly, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
        p.x() < (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) + poly[i].x())
      in = !in;
  }
  return in;
}

}  // namespace

// At rest under p between smooth platens and membranes: the platen stress,
// the lateral stress carried by the grain-membrane contacts, and the
// average stress of the grains (Love-Weber with the boundary contacts)
// are all p within 2%; so is the particle-particle sum once corrected for
// nothing (it is reported, not asserted: it misses the boundary layer).
TEST(Biaxial, MembraneConfinedSampleAtRestShowsThePressure) {
  const BiaxialCase c = load(kRandomCase);
  BiaxialRun run(c, {out_dir("rest"), true});
  run.expand();
  run.consolidate("consolidation", 0);
  run.install_lateral();
  run.consolidate("lateral", 400);
  run.world().run(1000);
  run.step_recording();
  const BiaxialRun::State s = run.measure();
  const double p = c.pressure;
  EXPECT_NEAR(s.sigma_platen / p, 1.0, 0.02);
  EXPECT_NEAR(s.stress.sigma(0, 0) / p, 1.0, 0.02);
  EXPECT_NEAR(s.stress.sigma(1, 1) / p, 1.0, 0.02);
  // Lateral stress from the contacts between grains and the right chain.
  const World& w = run.world();
  std::vector<std::uint8_t> right(static_cast<std::size_t>(w.bodies().size()), 0);
  for (Index b : run.membrane(true).bodies) right[static_cast<std::size_t>(b)] = 1;
  double fx = 0.0;
  for (const ContactRecord& r : w.recorded_contacts()) {
    if (r.a < 0) continue;
    const auto ba = static_cast<std::size_t>(w.shapes().body[static_cast<std::size_t>(r.a)]);
    const auto bb = static_cast<std::size_t>(w.shapes().body[static_cast<std::size_t>(r.b)]);
    const Vec2 f = r.fn * r.normal + r.ft * perp(r.normal);  // on b
    if (right[bb] && !right[ba]) fx += f.x();                 // grain a pushes membrane b outward (+x)
    if (right[ba] && !right[bb]) fx -= f.x();
  }
  EXPECT_NEAR(fx / (s.height * w.settings().thickness) / p, 1.0, 0.02);
}

// Also: this dense specimen contracts, then dilates; the summary's
// characteristic state (002 §5.2, d eps_v = 0) is the largest contraction
// of the recorded series before it, and the specimen dilates beyond the
// noise tolerance after it.
TEST(Biaxial, NoGrainLeavesTheMembraneDuringShear) {
  const BiaxialCase c = load(kRandomCase, {"shear.axial_strain=0.06"});
  const fs::path dir = out_dir("leak");
  BiaxialRun run(c, {dir, true});
  run.expand();
  run.consolidate("consolidation", 0);
  run.install_lateral();
  run.consolidate("lateral", 400);
  run.world().update_law(c.law);
  const auto summary = run.shear();
  EXPECT_GT(summary["final"]["axial_strain"].get<double>(), 0.06);
  const std::vector<Vec2> poly = run.outline();
  int outside = 0;
  for (Index g : run.grains())
    if (!inside(poly, run.world().bodies().pos[static_cast<std::size_t>(g)])) ++outside;
  EXPECT_EQ(outside, 0);

  ASSERT_TRUE(summary.contains("characteristic_state"));
  ASSERT_FALSE(summary["characteristic_state"].is_null());
  const auto& cs = summary["characteristic_state"];
  const double tol = summary["characteristic_state_tolerance"].get<double>();
  const auto strain = column(dir / "series.csv", "axial_strain"), ev = column(dir / "series.csv", "volumetric_strain");
  double before = -1.0;
  for (std::size_t i = 0; i < ev.size() && strain[i] <= cs["axial_strain"].get<double>(); ++i)
    before = std::max(before, ev[i]);
  EXPECT_NEAR(cs["volumetric_strain"].get<double>(), before, tol);
  EXPECT_LT(ev.back(), cs["volumetric_strain"].get<double>() - tol);
  EXPECT_GT(cs["p"].get<double>(), 0.0);
}

// The membranes' end discs follow the platens: core/membrane.h holds their
// y, BiaxialRun::control gives them the platens' vertical velocity. Built
// touching the platens (centre one radius away; the platens may move one
// servo step, at most 1e-4 d50, before the end discs get their velocity),
// each end disc keeps its distance to its platen through a shear that
// moves the platens by 2% of the height.
TEST(Biaxial, MembraneEndDiscsFollowThePlatens) {
  const BiaxialCase c = load(test::biaxial_text(
      {.seed = 3, .count = 60, .width = 0.0085, .height = 0.017, .expansion_steps = 500, .energy = false}));
  BiaxialRun run(c, {out_dir("ends"), true});
  run.expand();
  run.consolidate("consolidation", 0);
  run.install_lateral();
  run.consolidate("lateral", 400);
  const World& w = run.world();
  // The box's walls are added bottom, top, left, right (cases/specimens/scene.h).
  auto platen_y = [&w](std::size_t i) { return w.walls().p0[i].y(); };
  auto gaps = [&](const Membrane& m) {
    return std::pair{w.bodies().pos[static_cast<std::size_t>(m.bodies.front())].y() - platen_y(0),
                     platen_y(1) - w.bodies().pos[static_cast<std::size_t>(m.bodies.back())].y()};
  };
  const auto left0 = gaps(run.membrane(false)), right0 = gaps(run.membrane(true));
  const double r = run.membrane(false).radius;
  for (double g : {left0.first, left0.second, right0.first, right0.second}) EXPECT_NEAR(g, r, 1e-4 * c.d50);
  const double top0 = platen_y(1);
  run.world().update_law(c.law);
  run.shear();
  EXPECT_LT(platen_y(1), top0 - 0.005 * (top0 - platen_y(0)));  // the platens did move
  const auto left1 = gaps(run.membrane(false)), right1 = gaps(run.membrane(true));
  EXPECT_NEAR(left1.first, left0.first, 1e-12);
  EXPECT_NEAR(left1.second, left0.second, 1e-12);
  EXPECT_NEAR(right1.first, right0.first, 1e-12);
  EXPECT_NEAR(right1.second, right0.second, 1e-12);
}

// The platen servo (relax 0.05 of the error per step, core/controller.h)
// after a 20% step of the target: it settles within 1% of the new target
// in fewer than 2,000 steps and overshoots by less than 1% (measured: 1,109
// steps, 0.07%).
TEST(Biaxial, PlatenServoSettlesAfterAStressStep) {
  const BiaxialCase c = load(kRandomCase, {"boundary.lateral=walls"});
  BiaxialRun run(c, {out_dir("servo"), true});
  run.expand();
  run.consolidate("consolidation", 0);
  const double target = 1.2 * c.pressure;
  run.set_target_stress(target);
  double overshoot = 0.0;
  std::int64_t settled = -1;
  for (int i = 0; i < 6000; ++i) {
    run.world().step();
    const double s = run.platen_stress();
    overshoot = std::max(overshoot, s / target - 1.0);
    if (std::fabs(s / target - 1.0) > 0.01)
      settled = -1;
    else if (settled < 0)
      settled = i;
  }
  RecordProperty("settle_steps", std::to_string(settled));
  RecordProperty("overshoot", std::to_string(overshoot));
  ASSERT_GE(settled, 0) << "never settled";
  EXPECT_LT(settled, 2000);
  EXPECT_LT(overshoot, 0.01);
}

// Constant volume with rigid side walls moved kinematically: the area stays
// within 0.1% of its initial value over the whole shear.
TEST(Biaxial, ConstantVolumeRunKeepsTheArea) {
  for (const char* lateral : {"walls", "membrane"}) {
    const fs::path dir = out_dir(std::string("cv_") + lateral);
    const BiaxialCase c =
        load(kRandomCase, {"shear.mode=constant_volume", std::string("boundary.lateral=") + lateral, "shear.axial_strain=0.03"});
    BiaxialRun run(c, {dir, true});
    run.run(nlohmann::json::object());
    const auto ev = column(dir / "series.csv", "volumetric_strain");
    ASSERT_GT(ev.size(), 10u);
    double worst = 0.0;
    for (double e : ev) worst = std::max(worst, std::fabs(e));
    RecordProperty(std::string("worst_area_change_") + lateral, std::to_string(worst));
    EXPECT_LT(worst, 1e-3) << lateral;
  }
}

// Every rolling model on the small random specimen: each run finishes and
// shows a peak (q falls after it), and the specimen whose rolling is most
// resisted (003's "no rolling" form of its law) peaks higher than the
// free-rolling one (003 Fig. 7; 001 Fig. 4a for eta). 003's own Table 2
// dashpots are left out here: on 1.6 mm discs they would need a step of
// ~1e-9 s (the time-step estimate counts them, core/world_time_step.cpp). One test
// per model, so that ctest runs them side by side.
struct RollingSetting {
  const char* name;
  std::vector<std::string> sets;
};

const RollingSetting kRollingSettings[] = {
    {"free", {}},
    {"iwashita_oda", {"contact.law=iwashita_oda", "contact.eta=1e-4", "contact.membrane.eta=0.0"}},
    {"rrlinear", {"contact.law=rrlinear", "contact.mu_r=0.3", "contact.membrane.mu_r=0.0"}},
    {"rolling_friction",
     {"contact.law=rolling_friction", "contact.k_r=8e6", "contact.mu_r=0.1", "contact.k_theta=1.0",
      "contact.mu_theta=0.1", "contact.membrane.mu_r=0.0", "contact.membrane.mu_theta=0.0"}},
    {"no_rolling",
     {"contact.law=rolling_friction", "contact.k_r=8e7", "contact.mu_r=1.0", "contact.k_theta=10.0",
      "contact.mu_theta=1.0", "contact.membrane.mu_r=0.0", "contact.membrane.mu_theta=0.0"}}};

// Runs one setting to 10% axial strain; returns the summary.
nlohmann::json run_rolling_setting(const RollingSetting& s) {
  std::vector<std::string> sets = s.sets;
  sets.insert(sets.end(), {"shear.axial_strain=0.10", "output.record_every=100"});
  const BiaxialCase c = load(kRandomCase, sets);
  BiaxialRun run(c, {out_dir(std::string("rolling_") + s.name), true});
  return run.run(nlohmann::json::object());
}

class RollingSettings : public ::testing::TestWithParam<int> {};

TEST_P(RollingSettings, ShowAPeak) {
  const RollingSetting& s = kRollingSettings[GetParam()];
  const auto r = run_rolling_setting(s);
  const double peak = r["peak"]["q"].get<double>();
  const double at = r["peak"]["axial_strain_at_peak_q"].get<double>();
  RecordProperty(std::string("peak_q_") + s.name, std::to_string(peak));
  RecordProperty(std::string("peak_strain_") + s.name, std::to_string(at));
  EXPECT_LT(at, 0.095) << s.name;  // before the last 0.5% of the run
  EXPECT_LT(r["final"]["q"].get<double>(), 0.95 * peak) << s.name;
  if (std::string(s.name) == "no_rolling") {
    // The free-rolling run of the same specimen, for the comparison.
    const auto free = run_rolling_setting(kRollingSettings[0]);
    EXPECT_GT(peak, free["peak"]["q"].get<double>());
  }
}

INSTANTIATE_TEST_SUITE_P(Biaxial, RollingSettings, ::testing::Range(0, 5),
                         [](const ::testing::TestParamInfo<int>& i) { return std::string(kRollingSettings[i.param].name); });

// cases/verification/hex_sliding_limit.toml: a regular hexagonal array of
// equal discs, long rows of n discs at the bottom alternating with rows of
// n - 1 (003 §3), R rows (R even), relative
// rotation locked (RRLCM, mu_r = 100) and frictionless platens and side
// walls. Under vertical compression the horizontal contacts open first
// (elastically T/N at the 60 deg contacts is then 0.577 k_s/k_n = 0.23 <
// mu) and the array fails by sliding at the +-60 deg contacts, where the
// contact force makes the angle psi = 60 deg + atan(mu) with the horizontal.
// Rigid discs, equal forces F: a horizontal cut crosses 2(n - 1) inclined
// contacts over the width W = 2 n r, so sigma1 = 2(n - 1) F sin(psi) / W;
// each side wall holds the end discs of the long rows, pressed on it by
// their inclined contacts, R - 1 in all (the bottom row has one), over the
// height h = (R - 1) sqrt(3) r + 2 r, so sigma3 = (R - 1) F cos(psi) / h:
//   sigma1 / sigma3 = tan(psi) (n - 1)/n (sqrt(3) + 2/(R - 1)),
// which tends to the infinite lattice's sqrt(3) tan(psi) (Rowe's
// stress-dilatancy for a regular array). Two shapes whose limits differ by
// 27% check the boundary terms; the elastic tilt of the contacts at 10 kPa
// (~3e-4 rad) moves the ratio by under 1%.
TEST(Biaxial, HexagonalArrayFailsAtTheRigidDiscSlidingLimit) {
  std::ifstream file(std::string(SHEARBAND_SOURCE_DIR) + "/cases/verification/hex_sliding_limit.toml");
  std::stringstream text;
  text << file.rdbuf();
  ASSERT_FALSE(text.str().empty());
  const double mu = 0.3;
  const double psi = kPi / 3.0 + std::atan(mu);
  for (const auto& [n, rows] : {std::pair{6, 12}, std::pair{20, 6}}) {
    const std::string name = "hex_" + std::to_string(n) + "x" + std::to_string(rows);
    const fs::path dir = out_dir(name);
    const BiaxialCase c =
        load(text.str(), {"specimen.long_row=" + std::to_string(n), "specimen.rows=" + std::to_string(rows)});
    BiaxialRun run(c, {dir, true});
    run.run(nlohmann::json::object());
    const auto s1 = column(dir / "series.csv", "sigma1"), s3 = column(dir / "series.csv", "sigma3");
    const auto unbalanced = column(dir / "series.csv", "unbalanced_ratio");
    ASSERT_GT(s1.size(), 50u);
    // The peak over quasi-static records (the collapse after it is dynamic).
    double peak = 0.0;
    for (std::size_t i = 0; i < s1.size(); ++i)
      if (unbalanced[i] < 0.01) peak = std::max(peak, s1[i] / s3[i]);
    const double expected = std::tan(psi) * (n - 1.0) / n * (std::sqrt(3.0) + 2.0 / (rows - 1.0));
    RecordProperty("peak_ratio_" + name, std::to_string(peak));
    EXPECT_NEAR(peak, expected, 0.015 * expected) << name;
  }
}

// The records' peak check (summary.json peak_between_records): the 6 x 12
// array's peak is sharp (it fails within 4e-5 of strain). Recording every
// step, the highest recorded platen force is the every-step peak itself;
// recording every 2000 steps, the records miss it, and the run says so.
TEST(Biaxial, ARunWhoseRecordsMissThePeakSaysSo) {
  std::ifstream file(std::string(SHEARBAND_SOURCE_DIR) + "/cases/verification/hex_sliding_limit.toml");
  std::stringstream text;
  text << file.rdbuf();
  for (const int every : {1, 2000}) {
    const BiaxialCase c = load(text.str(), {"output.record_every=" + std::to_string(every)});
    BiaxialRun run(c, {out_dir("peak_records_" + std::to_string(every)), true});
    testing::internal::CaptureStderr();
    const auto summary = run.run(nlohmann::json::object());
    const std::string err = testing::internal::GetCapturedStderr();
    const auto& p = summary["peak_between_records"];
    const double missed = p["missed_share"].get<double>();
    RecordProperty("missed_share_every_" + std::to_string(every), std::to_string(missed));
    if (every == 1) {
      EXPECT_EQ(p["platen_force_peak_recorded_n"].get<double>(), p["platen_force_peak_n"].get<double>());
      EXPECT_FALSE(p["missed"].get<bool>());
      EXPECT_EQ(err.find("between records"), std::string::npos) << err;
    } else {
      EXPECT_GT(missed, 0.01);
      EXPECT_TRUE(p["missed"].get<bool>());
      EXPECT_NE(err.find("between records the platens' axial force rose"), std::string::npos) << err;
    }
  }
}

// Quasi-static or not, said (summary.json "quasi_static", a line on
// stderr): sheared at an inertial number of 0.05 the records exceed 002's
// quasi-static limit I < 1e-3 and the run says where; at 3e-4 it does not.
TEST(Biaxial, ARunOutsideTheQuasiStaticRangeSaysSo) {
  for (const double inertial : {0.05, 3e-4}) {
    const BiaxialCase c = load(kRandomCase, {"shear.inertial_number=" + std::to_string(inertial)});
    BiaxialRun run(c, {out_dir("quasi_static_" + std::to_string(inertial)), true});
    testing::internal::CaptureStderr();
    const auto summary = run.run(nlohmann::json::object());
    const std::string err = testing::internal::GetCapturedStderr();
    const auto& qs = summary["quasi_static"];
    const auto& ranges = qs["inertial_number"]["axial_strain_ranges"];
    if (inertial > 1e-3) {
      EXPECT_FALSE(qs["ok"].get<bool>());
      ASSERT_FALSE(ranges.empty());
      EXPECT_GT(qs["inertial_number"]["max"].get<double>(), 1e-3);
      for (const auto& r : ranges) {
        EXPECT_LE(r[0].get<double>(), r[1].get<double>());
        EXPECT_GE(r[0].get<double>(), 0.0);
        EXPECT_LE(r[1].get<double>(), summary["final"]["axial_strain"].get<double>() + 1e-12);
      }
      EXPECT_NE(err.find("not quasi-static"), std::string::npos) << err;
      EXPECT_NE(err.find("inertial number above 0.001"), std::string::npos) << err;
    } else {
      EXPECT_TRUE(qs["ok"].get<bool>()) << qs.dump();
      EXPECT_LT(qs["inertial_number"]["max"].get<double>(), 1e-3);
      EXPECT_EQ(err.find("not quasi-static"), std::string::npos) << err;
    }
  }
}

// preparation.rolling = "free": the grains prepare without rolling
// resistance (the grain-grain rolling part at its defaults, which resist
// nothing), the shearing law untouched; other pairs keep theirs.
TEST(BiaxialPreparation, FreeRollingClearsOnlyTheGrainPairsRollingPart) {
  const std::string text =
      "[contact]\nlaw = \"rrlinear\"\nkn = 1e7\nks = 1e7\nfriction = 0.5\nmu_r = 0.5\nrolling_arm = 0.05\n";
  auto r = CaseReader::from_string(text, "t.toml");
  const AnyLawTable law = read_contact(r);
  const AnyLawTable prep = with_free_grain_rolling(law);
  const auto& a = std::get<LawTable<RRLinearLaw>>(law);
  const auto& b = std::get<LawTable<RRLinearLaw>>(prep);
  EXPECT_EQ(a.at(kGrain, kGrain).rolling.mu_r, 0.5);
  EXPECT_EQ(b.at(kGrain, kGrain).rolling.mu_r, 0.0);
  EXPECT_EQ(b.at(kGrain, kGrain).rolling.kr, 0.0);
  EXPECT_EQ(b.at(kGrain, kGrain).tangential.mu, 0.5);  // only the rolling part
  EXPECT_EQ(b.at(kGrain, kWall).rolling.mu_r, a.at(kGrain, kWall).rolling.mu_r);
}

TEST(BiaxialPreparation, RollingKeyIsReadAndChecked) {
  const std::string path = std::string(SHEARBAND_SOURCE_DIR) + "/cases/quick/biaxial_membrane.toml";
  {
    auto r = CaseReader::from_file(path);
    const BiaxialCase c = load_biaxial(r, read_case_info(r, {"biaxial"}));
    EXPECT_FALSE(c.prep.free_rolling);
  }
  {
    std::string text;
    {
      std::ifstream f(path);
      std::stringstream ss;
      ss << f.rdbuf();
      text = ss.str();
    }
    const std::size_t at = text.find("[preparation]\n");
    ASSERT_NE(at, std::string::npos);
    auto with = [&](const std::string& v) {
      std::string t = text;
      t.insert(at + 14, "rolling = " + v + "\n");
      return CaseReader::from_string(t, "quick.toml");
    };
    auto ok = with("\"free\"");
    EXPECT_TRUE(load_biaxial(ok, read_case_info(ok, {"biaxial"})).prep.free_rolling);
    auto bad = with("\"none\"");
    try {
      load_biaxial(bad, read_case_info(bad, {"biaxial"}));
      FAIL() << "expected a CaseError";
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find("preparation.rolling"), std::string::npos) << e.what();
    }
  }
}
