// Energy ratios (001 §4.2) and critical-state measures (002 §5-6) on
// synthetic series with known answers.
#include "analysis/critical_state.h"
#include "analysis/energy_ratios.h"
#include "analysis/series.h"
#include "core/errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace sb;

namespace {

// Cumulative energy with slope s1 up to eps = 0.01 and s2 after (J per unit strain).
double kinked(double eps, double s1, double s2) {
  return eps < 0.01 ? s1 * eps : s1 * 0.01 + s2 * (eps - 0.01);
}

}  // namespace

TEST(AnalysisSeries, InterpolationIsPiecewiseLinear) {
  const std::vector<double> x{0.0, 1.0, 1.0, 3.0}, y{0.0, 2.0, 5.0, 9.0};
  EXPECT_DOUBLE_EQ(interpolate_at(x, y, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(interpolate_at(x, y, 1.0), 2.0);  // first sample at a repeated abscissa
  EXPECT_DOUBLE_EQ(interpolate_at(x, y, 2.0), 7.0);
  EXPECT_DOUBLE_EQ(interpolate_at(x, y, 3.0), 9.0);
  EXPECT_THROW(interpolate_at(x, y, 3.5), InputError);
  EXPECT_THROW(interpolate_at(std::vector<double>{0, 2, 1}, std::vector<double>{0, 0, 0}, 0.5), InputError);
}

// Slopes (J per unit axial strain) before / after eps = 0.01:
//   W 1000 / 500, E_strain 600 / -100, D_slip 300 / 400, D_damp 100 / 200.
// Over 0.3 % increments: [0, 0.003]: 0.6, 0.3, 0.1; [0.009, 0.012] straddles
// the kink: dW = 1 + 1 = 2, dE = 0.6 - 0.2, dDs = 0.3 + 0.8, dDd = 0.1 + 0.4,
// i.e. 0.2, 0.55, 0.25; [0.012, 0.015]: -0.2, 0.8, 0.4. Sums are 1.
// Samples are irregular but include the kink, so interpolation is exact.
TEST(AnalysisEnergyRatios, RatiosOverFixedStrainIncrementsMatchHandValues) {
  std::vector<double> eps{0.0};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> du(0.0001, 0.0009);
  while (eps.back() < 0.031) eps.push_back(std::min(0.031, eps.back() + du(rng)));
  eps.push_back(0.01);
  std::sort(eps.begin(), eps.end());
  std::vector<double> w, e, ds, dd;
  for (double x : eps) {
    w.push_back(kinked(x, 1000, 500));
    e.push_back(kinked(x, 600, -100));
    ds.push_back(kinked(x, 300, 400));
    dd.push_back(kinked(x, 100, 200));
  }
  const EnergyRatios r = energy_ratios(eps, w, {e, ds, dd}, 0.003, 0.0);
  ASSERT_EQ(r.dW.size(), 10u);  // [0, 0.003] ... [0.027, 0.030]; 0.031 ends the data
  EXPECT_NEAR(r.strain_begin[3], 0.009, 1e-15);
  EXPECT_NEAR(r.strain_end[9], 0.030, 1e-15);
  const double want[3][3] = {{0.6, 0.3, 0.1}, {0.2, 0.55, 0.25}, {-0.2, 0.8, 0.4}};
  const int at[3] = {0, 3, 4};
  for (int i = 0; i < 3; ++i)
    for (int t = 0; t < 3; ++t)
      EXPECT_NEAR(r.ratio[static_cast<std::size_t>(t)][static_cast<std::size_t>(at[i])], want[i][t], 1e-9)
          << "interval " << at[i] << " term " << t;
  EXPECT_NEAR(r.dW[3], 2.0, 1e-9);
  for (double s : r.sum) EXPECT_NEAR(s, 1.0, 1e-9);
}

TEST(AnalysisEnergyRatios, BadInputAndZeroWork) {
  const std::vector<double> eps{0.0, 0.01}, w{0.0, 0.0}, e{0.0, 1.0};
  const EnergyRatios r = energy_ratios(eps, w, {e}, 0.005, 0.0);
  ASSERT_EQ(r.dW.size(), 2u);
  EXPECT_TRUE(std::isnan(r.ratio[0][0]));  // no work: undefined, not infinite
  EXPECT_THROW(energy_ratios(eps, w, {e}, 0.0, 0.0), InputError);
  EXPECT_THROW(energy_ratios(eps, w, {std::vector<double>{1.0}}, 0.005, 0.0), InputError);
  EXPECT_THROW(energy_ratios(eps, w, {e}, 0.005, -1.0), InputError);
}

// e = 0.8 - 0.03 ln(p / 1 kPa), exactly.
TEST(AnalysisCriticalState, LogLineIsRecovered) {
  std::vector<double> p, e;
  for (double pk : {50e3, 100e3, 200e3, 400e3, 800e3}) {
    p.push_back(pk);
    e.push_back(0.8 - 0.03 * std::log(pk / 1e3));
  }
  const CriticalStateLine c = fit_csl_log(p, e);
  EXPECT_EQ(c.form, CslForm::kLog);
  EXPECT_NEAR(c.e_gamma, 0.8, 1e-12);
  EXPECT_NEAR(c.lambda, 0.03, 1e-12);
  EXPECT_NEAR(c.rms, 0.0, 1e-12);
  EXPECT_NEAR(state_parameter(c, c.void_ratio(300e3) + 0.05, 300e3), 0.05, 1e-12);
  EXPECT_THROW(fit_csl_log(std::vector<double>{1e5, 1e5}, std::vector<double>{0.7, 0.6}), InputError);
}

// 002 Eq. 8 with e_Gamma = 0.92, lambda = 0.06, xi = 0.55, p_a = 100 kPa,
// from 30 kPa to 3 MPa. With p_a = 101.325 kPa the same curve has
// lambda' = lambda (101.325/100)^xi and the same e_Gamma, xi.
TEST(AnalysisCriticalState, PowerLineIsRecovered) {
  std::vector<double> p, e;
  for (int k = 0; k < 10; ++k) {
    const double pk = 30e3 * std::pow(100.0, k / 9.0);
    p.push_back(pk);
    e.push_back(0.92 - 0.06 * std::pow(pk / 100e3, 0.55));
  }
  const CriticalStateLine c = fit_csl_power(p, e);
  EXPECT_NEAR(c.e_gamma, 0.92, 1e-8);
  EXPECT_NEAR(c.lambda, 0.06, 1e-8);
  EXPECT_NEAR(c.xi, 0.55, 1e-8);
  EXPECT_LT(c.rms, 1e-10);
  const CriticalStateLine c2 = fit_csl_power(p, e, 101.325e3);
  EXPECT_NEAR(c2.e_gamma, 0.92, 1e-8);
  EXPECT_NEAR(c2.xi, 0.55, 1e-8);
  EXPECT_NEAR(c2.lambda, 0.06 * std::pow(1.01325, 0.55), 1e-8);
  EXPECT_NEAR(c2.void_ratio(250e3), 0.92 - 0.06 * std::pow(2.5, 0.55), 1e-9);
  // psi < 0: denser than critical (dilative), 002 Fig. 1.
  EXPECT_NEAR(state_parameter(c, 0.80, 200e3), 0.80 - (0.92 - 0.06 * std::pow(2.0, 0.55)), 1e-9);
  EXPECT_THROW(fit_csl_power(std::vector<double>{1e5, 2e5}, std::vector<double>{0.7, 0.6}), InputError);
}

// Constant-volume path p = 100 - 2000 eps + 50000 eps^2 (kPa): falls to its
// minimum 80 kPa at eps = 0.02 and rises after (phase transformation,
// dp = 0). Samples are irregular; the parabola through the lowest sample
// and its neighbours is this quadratic, so the vertex is exact.
TEST(AnalysisCriticalState, PhaseTransformationAtTheMinimumOfP) {
  std::vector<double> eps, p;
  for (double x = 0.0; x < 0.06; x += 0.0013 + 0.0004 * std::sin(1e3 * x)) {
    eps.push_back(x);
    p.push_back(100.0 - 2000.0 * x + 50000.0 * x * x);
  }
  const auto pt = phase_transformation(eps, p);
  ASSERT_TRUE(pt.has_value());
  EXPECT_NEAR(pt->x, 0.02, 1e-12);
  EXPECT_NEAR(pt->y, 80.0, 1e-9);
  // Noise of +-0.01 kPa on every sample: with tol = 0.05 kPa the first turn
  // found is within two sample spacings (<= 0.0017 each) of the true one.
  std::vector<double> noisy = p;
  for (std::size_t k = 0; k < noisy.size(); ++k) noisy[k] += (k % 2 ? 0.01 : -0.01);
  const auto pn = phase_transformation(eps, noisy, 0.05);
  ASSERT_TRUE(pn.has_value());
  EXPECT_NEAR(pn->x, 0.02, 0.0035);
  // A rise before the descent does not count as a turn: p = 100 + 5000 eps
  // up to eps = 0.004, then a fall and rise with minimum at eps = 0.024.
  std::vector<double> q;
  for (double x : eps)
    q.push_back(x < 0.004 ? 100 + 5000 * x : 120 - 2000 * (x - 0.004) + 50000 * std::pow(x - 0.004, 2));
  const auto pq = phase_transformation(eps, q);
  ASSERT_TRUE(pq.has_value());
  EXPECT_NEAR(pq->x, 0.024, 1e-9);
  // Monotone paths have no phase transformation.
  std::vector<double> up, down;
  for (double x : eps) {
    up.push_back(100 + x);
    down.push_back(100 - x);
  }
  EXPECT_FALSE(phase_transformation(eps, up).has_value());
  EXPECT_FALSE(phase_transformation(eps, down).has_value());
}

// Drained path eps_v = 0.5 eps - 10 eps^2 (contraction positive): the
// characteristic state (d eps_v = 0) is at eps = 0.025, eps_v = 0.00625.
TEST(AnalysisCriticalState, CharacteristicStateWhereContractionTurnsToDilation) {
  std::vector<double> eps, ev;
  for (int k = 0; k <= 80; ++k) {
    const double x = 0.1 * k / 80.0;
    eps.push_back(x);
    ev.push_back(0.5 * x - 10.0 * x * x);
  }
  const auto cs = characteristic_state(eps, ev);
  ASSERT_TRUE(cs.has_value());
  EXPECT_NEAR(cs->x, 0.025, 1e-12);
  EXPECT_NEAR(cs->y, 0.00625, 1e-12);
  EXPECT_EQ(cs->index, 20);
}

// 2D void ratio; 003's regular hexagonal packing has porosity
// n = 1 - pi/(2 sqrt 3) = 0.0931, so e = n/(1 - n).
TEST(AnalysisCriticalState, VoidRatio) {
  EXPECT_DOUBLE_EQ(void_ratio(1.0, 0.8), 0.25);
  const double solid = kPi / (2 * std::sqrt(3.0));
  EXPECT_NEAR(void_ratio(1.0, solid), (1 - solid) / solid, 1e-15);
  EXPECT_NEAR(1 - solid, 0.0931, 5e-5);
  EXPECT_THROW(void_ratio(0.5, 0.8), InputError);
}

// White noise of sigma = 0.3 on a slow parabola: the second-difference
// estimate returns sigma within 5% (10,000 samples: its own sampling error
// is about 1%); a smooth series has next to none.
TEST(AnalysisSeries, NoiseLevelOfWhiteNoiseOnATrend) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<double> y, smooth;
  for (int k = 0; k < 10000; ++k) {
    const double x = 1e-4 * k;
    smooth.push_back(100.0 - 20.0 * x + 50.0 * x * x);
    y.push_back(smooth.back() + noise(rng));
  }
  EXPECT_NEAR(noise_level(y), 0.3, 0.015);
  EXPECT_LT(noise_level(smooth), 1e-6);
  EXPECT_EQ(noise_level(std::vector<double>{1.0, 2.0}), 0.0);
}
