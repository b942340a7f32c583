// `shearband converge` (issue 14, work-precision): the error measures of
// analysis/convergence.h against hand values and closed forms, the knob and
// reference rules of cases/app/converge.h, the integrator's observed order
// on the analytic scenes (cases/app/converge_scenes.h), and one small
// ladder of the quick case end to end.
#include "analysis/convergence.h"
#include "cases/app/converge.h"
#include "cases/app/converge_scenes.h"
#include "cases/input/case_reader.h"
#include "core/errors.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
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
using namespace sb;
using namespace sb::cases;

namespace {

const std::string kQuickCase = std::string(SHEARBAND_SOURCE_DIR) + "/cases/quick/biaxial_membrane.toml";

// The message of the InputError f throws ("" if it throws none).
template <class F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::vector<std::string>> read_csv_text(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

// --- analysis/convergence.h ---------------------------------------------------

TEST(Convergence, RelativeErrorOfHandValues) {
  EXPECT_NEAR(relative_error(1.1, 1.0), 0.1, 1e-15);
  EXPECT_NEAR(relative_error(-3.0, -4.0), 0.25, 1e-15);  // |(-3) - (-4)| / |-4|
  EXPECT_NEAR(relative_error(0.0, 2.0), 1.0, 1e-15);
  EXPECT_EQ(relative_error(7.0, 7.0), 0.0);
  EXPECT_TRUE(std::isnan(relative_error(1.0, 0.0)));
  EXPECT_TRUE(std::isnan(relative_error(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(relative_error(1.0, INFINITY)));
}

// y = x against y_ref = 2x on [0, 1]: sqrt(int x^2 / int 4x^2) = 1/2.
TEST(Convergence, CurveL2OfXAgainstTwoXIsOneHalf) {
  const std::vector<double> x{0.0, 0.25, 0.5, 0.75, 1.0};
  std::vector<double> y, y2;
  for (double v : x) y.push_back(v), y2.push_back(2.0 * v);
  EXPECT_NEAR(curve_l2_difference(x, y, x, y2), 0.5, 1e-12);
  // And the other way round: sqrt(int x^2 / int x^2) = 1.
  EXPECT_NEAR(curve_l2_difference(x, y2, x, y), 1.0, 1e-12);
  EXPECT_EQ(curve_l2_difference(x, y2, x, y2), 0.0);
}

// Curves sampled at different abscissae and over different ranges compare
// over the common interval only, point for point after interpolation.
TEST(Convergence, CurveL2OfCurvesSampledAtDifferentPoints) {
  // The same line y = x, sampled at other points: no difference.
  const std::vector<double> xa{0.0, 0.3, 0.7, 1.0}, ya{0.0, 0.3, 0.7, 1.0};
  const std::vector<double> xb{0.0, 0.5, 1.0}, yb{0.0, 1.0, 2.0};  // 2x
  EXPECT_NEAR(curve_l2_difference(xa, ya, xb, yb), 0.5, 1e-12);
  // y = x + 1 on [0.2, 1.5] against y_ref = 1 on [0, 1]: over [0.2, 1],
  // sqrt(int_0.2^1 x^2 dx / int_0.2^1 1 dx) = sqrt((1 - 0.008) / 3 / 0.8).
  const std::vector<double> xr{0.2, 0.9, 1.5}, yr{1.2, 1.9, 2.5};
  const std::vector<double> xref{0.0, 0.4, 1.0}, yref{1.0, 1.0, 1.0};
  const double exact = std::sqrt((1.0 - 0.008) / 3.0 / 0.8);  // 0.64291...
  // The trapezoidal rule on 1001 points: relative error ~ h^2 / 12 of x^2's integral.
  EXPECT_NEAR(curve_l2_difference(xr, yr, xref, yref), exact, 1e-6);
}

TEST(Convergence, CurveL2RejectsBadInputWithAnInputError) {
  const std::vector<double> x{0.0, 0.5, 1.0}, y{1.0, 2.0, 3.0};
  const std::vector<double> two{0.0, 1.0}, one{0.0}, one_y{1.0};
  // mismatched sizes
  EXPECT_NE(input_error_of([&] { curve_l2_difference(x, two, x, y); }), "");
  EXPECT_NE(input_error_of([&] { curve_l2_difference(x, y, two, y); }), "");
  // fewer than 2 samples
  EXPECT_NE(input_error_of([&] { curve_l2_difference(one, one_y, x, y); }), "");
  EXPECT_NE(input_error_of([&] { curve_l2_difference(x, y, one, one_y); }), "");
  // decreasing abscissae, the run's or the reference's: named as such
  const std::vector<double> down{0.0, 0.6, 0.4};
  const std::string run_down = input_error_of([&] { curve_l2_difference(down, y, x, y); });
  EXPECT_NE(run_down.find("decreases"), std::string::npos) << run_down;
  const std::string ref_down = input_error_of([&] { curve_l2_difference(x, y, down, y); });
  EXPECT_NE(ref_down.find("reference's abscissa decreases"), std::string::npos) << ref_down;
  // wholly decreasing (its ends alone would look like no common interval)
  const std::vector<double> reversed{1.0, 0.5, 0.0};
  EXPECT_NE(input_error_of([&] { curve_l2_difference(reversed, y, x, y); }).find("decreases"), std::string::npos);
  const std::vector<double> with_nan{0.0, std::nan(""), 1.0};
  EXPECT_NE(input_error_of([&] { curve_l2_difference(with_nan, y, x, y); }), "");
  // a repeated abscissa is allowed (non-decreasing)
  const std::vector<double> flat{0.0, 0.5, 0.5, 1.0}, flat_y{1.0, 2.0, 2.0, 3.0};
  EXPECT_NEAR(curve_l2_difference(flat, flat_y, x, y), 0.0, 1e-15);
  // no common interval (touching at one point is none)
  const std::vector<double> later{1.0, 2.0};
  EXPECT_NE(input_error_of([&] { curve_l2_difference(later, two, x, y); }), "");
  const std::vector<double> far{2.0, 3.0};
  EXPECT_NE(input_error_of([&] { curve_l2_difference(far, two, x, y); }), "");
  // a reference that is zero over the common interval
  const std::vector<double> zeros{0.0, 0.0, 0.0};
  EXPECT_NE(input_error_of([&] { curve_l2_difference(x, y, x, zeros); }), "");
  // grid below 2
  EXPECT_NE(input_error_of([&] { curve_l2_difference(x, y, x, y, 1); }), "");
}

TEST(Convergence, ObservedOrderOfAQuadraticErrorIsTwo) {
  const double c = 3.7;
  EXPECT_NEAR(observed_order(c * 0.1 * 0.1, 0.1, c * 0.05 * 0.05, 0.05), 2.0, 1e-12);
  EXPECT_NEAR(observed_order(c * 1e-3 * 1e-3, 1e-3, c * 0.3e-3 * 0.3e-3, 0.3e-3), 2.0, 1e-12);
  EXPECT_NEAR(observed_order(c * 0.2, 0.2, c * 0.1, 0.1), 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(observed_order(1.0, 0.1, 0.5, 0.1)));  // h1 == h2
  EXPECT_TRUE(std::isnan(observed_order(0.0, 0.1, 0.5, 0.05)));
  EXPECT_TRUE(std::isnan(observed_order(1.0, -0.1, 0.5, 0.05)));
}

// --- cases/app/converge.h: the knob and the reference -------------------------

TEST(Converge, ParseKnobReadsKeyAndValues) {
  const Knob k = parse_knob("shear.inertial_number=1e-2,3e-3,1e-3");
  EXPECT_EQ(k.key, "shear.inertial_number");
  EXPECT_EQ(k.values, (std::vector<std::string>{"1e-2", "3e-3", "1e-3"}));
}

TEST(Converge, ParseKnobRejectsBadLaddersWithACaseError) {
  for (const char* bad : {"shear.inertial_number",      // no '='
                          "=1e-3,1e-4",                 // no key
                          "shear.inertial_number=",     // no values
                          "shear.inertial_number=1e-3", // one value
                          "shear.inertial_number=1e-3,1e-3",    // repeated
                          "shear.inertial_number=1e-3,0.001",   // the same number
                          "shear.inertial_number=1e-3,,1e-4",   // empty value
                          "shear.inertial_number=,1e-3,1e-4",   // empty first value
                          "shear.inertial_number=1e-3,1e-4,",   // empty last value
                          "shear.inertial_number=1e-3,a/b",     // cannot name a folder
                          "shear.inertial_number=1e-3,a\\b",
                          "shear.inertial_number=1e-3,.."})
    EXPECT_THROW(parse_knob(bad), CaseError) << bad;
}

TEST(Converge, ChooseReferenceTakesTheKnownMostAccurateEnd) {
  // Smallest inertial number, wherever it is in the ladder.
  EXPECT_EQ(choose_reference(parse_knob("shear.inertial_number=1e-2,1e-4,1e-3"), "").index, 1u);
  EXPECT_EQ(choose_reference(parse_knob("world.local_damping=0.7,0.5,0"), "").index, 2u);
  EXPECT_EQ(choose_reference(parse_knob("world.dt_safety=0.1,0.05,0.2"), "").index, 1u);
  // Largest specimen.
  EXPECT_EQ(choose_reference(parse_knob("specimen.count=100,400,200"), "").index, 1u);
  // A known key whose values are not numbers.
  EXPECT_THROW(choose_reference(parse_knob("shear.inertial_number=small,large"), ""), CaseError);
}

TEST(Converge, ChooseReferenceMatchesReferenceAsTextOrNumber) {
  const Knob k = parse_knob("shear.inertial_number=0.01,0.001");
  EXPECT_EQ(choose_reference(k, "1e-3").index, 1u);    // the same number, written otherwise
  EXPECT_EQ(choose_reference(k, "0.01").index, 0u);    // overrides the known direction
  EXPECT_EQ(choose_reference(k, "1.0e-2").index, 0u);
  EXPECT_THROW(choose_reference(k, "1e-4"), CaseError);  // not in the ladder
  // A key with no known direction needs --reference.
  const Knob law = parse_knob("contact.law=linear,iwashita_oda");
  EXPECT_THROW(choose_reference(law, ""), CaseError);
  EXPECT_EQ(choose_reference(law, "iwashita_oda").index, 1u);
}

TEST(Converge, CheckLadderRejectsABadValueAndAKnobThatIsAlsoSet) {
  EXPECT_NO_THROW(check_ladder(kQuickCase, {}, parse_knob("shear.inertial_number=1e-3,1e-4")));
  try {
    check_ladder(kQuickCase, {}, parse_knob("shear.inertial_number=1e-3,-1"));
    ADD_FAILURE() << "a negative inertial number passed the check";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("value '-1'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_ladder(kQuickCase, {"shear.inertial_number=1e-3"}, parse_knob("shear.inertial_number=1e-3,1e-4")),
               CaseError);
}

// Hand-built runs: errors of the peak, its strain, the residual and the curve.
TEST(Converge, ErrorsAgainstAReferenceRun) {
  RunMeasures ref, run;
  ref.peak_stress_ratio = 0.5, ref.strain_at_peak = 0.02, ref.residual_stress_ratio = 0.4;
  run.peak_stress_ratio = 0.55, run.strain_at_peak = 0.03, run.residual_stress_ratio = 0.3;
  ref.axial_strain = {0.0, 0.5, 1.0}, ref.stress_ratio = {0.0, 1.0, 2.0};  // 2x
  run.axial_strain = {0.0, 1.0}, run.stress_ratio = {0.0, 1.0};            // x
  const RunErrors e = errors_against(run, ref);
  EXPECT_NEAR(e.peak_stress_ratio, 0.1, 1e-12);
  EXPECT_NEAR(e.strain_at_peak, 0.5, 1e-12);
  EXPECT_NEAR(e.residual_stress_ratio, 0.25, 1e-12);
  EXPECT_NEAR(e.curve_l2, 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(e.band_angle_deg)) << "neither found a band";
  run.band_angle_deg = 62.5, ref.band_angle_deg = 60.0;  // deg
  EXPECT_NEAR(errors_against(run, ref).band_angle_deg, 2.5, 1e-12);
  ref.band_angle_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(errors_against(run, ref).band_angle_deg)) << "the reference found none";
}

// --- the analytic scenes -------------------------------------------------------

// At the small-dt end of the ladder (dt = t_c/256 to t_c/512 and T/256 to
// T/512) the observed orders are the leapfrog's: 2 where it is second
// order, within 0.05; the orders the scene documents as not 2 are pinned
// too, so that a change of the integrator shows here.
TEST(Converge, SceneOrdersAtTheSmallStepEnd) {
  const double tol = 0.05;
  const SceneLadder impact = run_scene_ladder("two_disc_impact");
  ASSERT_EQ(impact.quantities.size(), 4u);
  ASSERT_EQ(impact.dt.size(), 6u);
  auto last = [](const SceneLadder& l, std::size_t q) { return l.order[q].back(); };
  for (std::size_t q = 0; q < impact.quantities.size(); ++q)
    RecordProperty("impact_order_" + std::to_string(q), std::to_string(last(impact, q)));
  EXPECT_NEAR(last(impact, 1), 2.0, tol) << impact.quantities[1];  // duration, undamped
  EXPECT_NEAR(last(impact, 0), 3.0, tol) << impact.quantities[0];  // restitution, undamped: dt = t_c / n
  EXPECT_NEAR(last(impact, 3), 1.0, tol) << impact.quantities[3];  // duration, damped: lagging dashpot velocity
  // The damped restitution's order is not meaningful (it depends on where
  // the separation falls within a step), but its error is O(dt): below
  // 2 dt / t_c at every rung (measured: at most 1.22 dt / t_c, at n = 256).
  for (std::size_t i = 0; i < impact.dt.size(); ++i)
    EXPECT_LT(impact.error[2][i], 2.0 * impact.dt[i] / impact.time_scale_s) << "n = " << impact.time_scale_s / impact.dt[i];
  // The undamped errors are small in absolute terms too.
  EXPECT_LT(impact.error[1].back(), 1e-5);

  const SceneLadder roll = run_scene_ladder("rolling_disc");
  ASSERT_EQ(roll.quantities.size(), 2u);
  RecordProperty("rolling_order_from_rest", std::to_string(last(roll, 0)));
  RecordProperty("rolling_order_staggered", std::to_string(last(roll, 1)));
  EXPECT_NEAR(last(roll, 1), 2.0, tol) << roll.quantities[1];  // started at the exact v(-dt/2)
  EXPECT_NEAR(roll.order[1][roll.dt.size() - 2], 2.0, tol);
  EXPECT_NEAR(last(roll, 0), 1.0, tol) << roll.quantities[0];  // released at rest
  EXPECT_LT(roll.error[1].back(), 1e-6);

  EXPECT_THROW(run_scene_ladder("no_such_scene"), CaseError);
}

// --- end to end ------------------------------------------------------------------

// A three-value ladder of the quick case, cut down (100 discs, sheared to
// 1%, no fields or figures) so that each run takes a fraction of a second:
// a row per value in ladder order, the reference row (the smallest value,
// first here) with zero errors, the other rows' errors as recomputed from
// their own summary.json, and the files.
TEST(Converge, QuickCaseLadderEndToEnd) {
  const fs::path out = fs::temp_directory_path() / ("shearband_test_converge_" + std::to_string(::getpid()));
  fs::remove_all(out);
  ConvergeOptions o;
  o.case_file = kQuickCase;
  o.knob = parse_knob("shear.inertial_number=3e-3,1e-2,5e-3");
  o.out = out;
  o.sets = {"specimen.count=100", "shear.axial_strain=0.01", "fields.peak=false", "fields.end=false",
            "figures.names=[]", "output.record_every=200"};
  o.quiet = true;
  const ConvergeResult r = run_converge(o);
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.reference.index, 0u);
  EXPECT_TRUE(fs::is_regular_file(out / "converge.csv"));
#ifdef SHEARBAND_HAVE_RENDER
  EXPECT_TRUE(fs::is_regular_file(out / "converge.png"));
#endif
  const auto csv = read_csv_text(out / "converge.csv");
  ASSERT_EQ(csv.size(), 4u);  // header and a row per value
  const auto& head = csv[0];
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const std::size_t value = col("value"), reference = col("reference"), e_peak = col("err_peak_stress_ratio");
  const std::vector<std::string> errs{"err_peak_stress_ratio", "err_strain_at_peak", "err_residual_stress_ratio",
                                      "err_curve_l2"};
  nlohmann::json ref_summary;
  {
    std::ifstream in(out / "runs" / "3e-3" / "summary.json");
    ref_summary = nlohmann::json::parse(in);
  }
  const double ref_peak = ref_summary.at("peak").at("stress_ratio").get<double>();
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& row = csv[i + 1];
    ASSERT_EQ(row.size(), head.size());
    EXPECT_EQ(row[value], o.knob.values[i]);
    EXPECT_EQ(row[col("knob")], "shear.inertial_number");
    EXPECT_TRUE(fs::is_regular_file(out / "runs" / o.knob.values[i] / "series.csv"));
    std::ifstream in(out / "runs" / o.knob.values[i] / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(in);
    const double peak = s.at("peak").at("stress_ratio").get<double>();
    if (i == 0) {
      EXPECT_EQ(row[reference], "1");
      for (const auto& e : errs) EXPECT_EQ(std::stod(row[col(e)]), 0.0) << e;
    } else {
      EXPECT_EQ(row[reference], "0");
      EXPECT_NEAR(std::stod(row[e_peak]), std::fabs(peak - ref_peak) / ref_peak, 1e-12);
      for (const auto& e : errs) {
        const double v = std::stod(row[col(e)]);
        EXPECT_TRUE(std::isfinite(v) && v >= 0.0) << e << " = " << row[col(e)];
      }
      EXPECT_GT(std::stod(row[col("err_curve_l2")]), 0.0);  // a different rate gives a different curve
    }
    EXPECT_EQ(r.rows[i].measures.steps, s.at("steps").get<std::int64_t>());
  }
  RecordProperty("err_peak_1e-2", csv[2][e_peak]);
  RecordProperty("err_peak_5e-3", csv[3][e_peak]);
  // The records are as far apart in strain at every rate: record_every
  // scaled by I_case / I, so the three series have about as many rows
  // (with one fixed interval the fastest would have 1/3.3 of the slowest's).
  const double rows_slow = static_cast<double>(read_csv_text(out / "runs" / "3e-3" / "series.csv").size());
  const double rows_fast = static_cast<double>(read_csv_text(out / "runs" / "1e-2" / "series.csv").size());
  RecordProperty("series_rows_3e-3", std::to_string(rows_slow));
  RecordProperty("series_rows_1e-2", std::to_string(rows_fast));
  EXPECT_NEAR(rows_fast / rows_slow, 1.0, 0.15);
  fs::remove_all(out);
}
