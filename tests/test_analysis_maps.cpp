// Friction-dissipation map and polar accumulator (001 §4.3-4.4).
#include "analysis/dissipation_binning.h"
#include "analysis/dissipation_map.h"
#include "analysis/polar_histogram.h"
#include "core/errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace sb;

namespace {
double deg(double d) {
  return d * kPi / 180.0;
}
}  // namespace

// 001 §4.3: a 100 x 200 mm specimen in 0.8 mm pixels is 125 x 250 = 31,250 pixels.
TEST(AnalysisDissipationMap, PaperGridHas31250Pixels) {
  const DissipationMap m(Vec2(0, 0), 0.8e-3, 125, 250);
  EXPECT_EQ(m.values().size(), 31250u);
  EXPECT_NEAR(m.nx() * m.pixel(), 0.1, 1e-12);
  EXPECT_NEAR(m.ny() * m.pixel(), 0.2, 1e-12);
}

TEST(AnalysisDissipationMap, IncrementsLandInThePixelHoldingThePoint) {
  const double h = 0.8e-3;
  DissipationMap m(Vec2(-0.01, 0.02), h, 5, 4);
  m.add(m.pixel_centre(2, 3), 1.5);
  m.add(m.pixel_centre(2, 3) + Vec2(0.49 * h, -0.49 * h), 0.5);      // still pixel (2, 3)
  m.add(Vec2(-0.01, 0.02), 2.0);                                     // the lower-left corner belongs to (0, 0)
  m.add(Vec2(-0.01 + 5 * h, 0.021), 4.0);                            // right edge x0 + nx h: outside (half-open)
  m.add(Vec2(-0.0101, 0.021), 8.0);                                  // left of the grid
  m.add(Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0), 16.0);  // not finite: outside, not lost
  EXPECT_DOUBLE_EQ(m.value(2, 3), 2.0);
  EXPECT_DOUBLE_EQ(m.value(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(m.outside(), 28.0);
  EXPECT_DOUBLE_EQ(m.pixel_sum(), 4.0);
  EXPECT_DOUBLE_EQ(m.total(), 32.0);
  EXPECT_EQ(m.pixel_of(m.pixel_centre(4, 1)), 1 * 5 + 4);  // row-major from the bottom
  m.clear();
  EXPECT_EQ(m.total(), 0.0);
  EXPECT_THROW(DissipationMap(Vec2(0, 0), 0.0, 5, 5), InputError);
  EXPECT_THROW(DissipationMap(Vec2(0, 0), 1e-3, 0, 5), InputError);
}

// Conservation: pixels + outside = sum of all increments, for points
// scattered over a region larger than the grid.
TEST(AnalysisDissipationMap, PixelsPlusOutsideEqualTheSumOfIncrements) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-0.02, 0.12), uy(-0.02, 0.22), uw(0.0, 1e-3);
  DissipationMap m(Vec2(0, 0), 0.8e-3, 125, 250);
  double sum = 0.0, inside = 0.0;
  for (int k = 0; k < 100000; ++k) {
    const Vec2 p(ux(rng), uy(rng));
    const double w = uw(rng);
    m.add(p, w);
    sum += w;
    if (p.x() >= 0 && p.x() < 0.1 && p.y() >= 0 && p.y() < 0.2) inside += w;
  }
  EXPECT_NEAR(m.total(), sum, 1e-12 * sum);
  EXPECT_NEAR(m.pixel_sum(), inside, 1e-9 * sum);  // boundary points would need < 1e-16 m to tip over
  EXPECT_GT(m.outside(), 0.0);
}

// An increment w along the line at theta adds w/2 to the sector of theta
// and w/2 to the opposite sector (axial directions, 0-360 filled symmetrically).
TEST(AnalysisPolar, AxialDirectionFillsOppositeSectorsEqually) {
  PolarAccumulator p;  // 36 sectors of 10 deg
  EXPECT_EQ(p.sectors(), 36);
  EXPECT_NEAR(p.sector_width(), deg(10), 1e-15);
  p.add_angle(deg(5), 1.0);
  EXPECT_DOUBLE_EQ(p.sums()[0], 0.5);
  EXPECT_DOUBLE_EQ(p.sums()[18], 0.5);
  p.add(Vec2(std::cos(deg(185)), std::sin(deg(185))), 1.0);  // the same line as 5 deg
  EXPECT_DOUBLE_EQ(p.sums()[0], 1.0);
  EXPECT_DOUBLE_EQ(p.sums()[18], 1.0);
  // A contact with normal +x has tangent perp(n) = +y: 90 deg, sectors 9 and 27.
  p.add(perp(Vec2(1, 0)), 2.0);
  EXPECT_DOUBLE_EQ(p.sums()[9], 1.0);
  EXPECT_DOUBLE_EQ(p.sums()[27], 1.0);
  EXPECT_EQ(p.line_sector(deg(10) + 1e-12), 1);  // sectors are [k w, (k+1) w)
  EXPECT_EQ(p.line_sector(deg(10) - 1e-12), 0);
  EXPECT_EQ(p.line_sector(0.0), 0);
  EXPECT_EQ(p.line_sector(kPi), 0);  // the line at 180 deg is the line at 0
  EXPECT_EQ(p.line_sector(2 * kPi), 0);
  EXPECT_EQ(p.line_sector(deg(-5)), 17);  // the line at 175 deg
  EXPECT_EQ(p.line_sector(deg(-725)), 17);
  EXPECT_DOUBLE_EQ(p.total(), 4.0);
}

// Normalised by the mean over sectors (001 §4.4): 3 J at 45 deg and 1 J at
// 135 deg give sectors 4 and 22 1.5 J each, 13 and 31 0.5 J each, mean 4/36 J.
TEST(AnalysisPolar, NormalisedByTheMeanOverSectors) {
  PolarAccumulator p;
  EXPECT_TRUE(std::isnan(p.normalised()[0]));  // nothing yet: 0/0
  p.add_angle(deg(45), 3.0);
  p.add_angle(deg(135), 1.0);
  const auto n = p.normalised();
  EXPECT_NEAR(n[4], 13.5, 1e-12);
  EXPECT_NEAR(n[22], 13.5, 1e-12);
  EXPECT_NEAR(n[13], 4.5, 1e-12);
  EXPECT_NEAR(n[31], 4.5, 1e-12);
  EXPECT_EQ(n[0], 0.0);
  double s = 0.0;
  for (double v : n) s += v;
  EXPECT_NEAR(s, 36.0, 1e-12);  // the mean of a normalised rose is 1
  PolarAccumulator iso;
  for (int k = 0; k < 18; ++k) iso.add_angle(deg(10 * k + 3), 1.0);
  for (double v : iso.normalised()) EXPECT_NEAR(v, 1.0, 1e-12);
  EXPECT_THROW(PolarAccumulator(35), InputError);
  EXPECT_THROW(iso.add(Vec2(0, 0), 1.0), InputError);
}

// The sector of a line, against its definition written out here: the
// angle modulo pi by fmod, shifted into [0, pi), over the sector width
// 2 pi / sectors, floored. line_sector skips the fmod for the angles atan2
// returns; every angle must still land where the definition puts it: the
// sector edges and their neighbours one ulp either side, +-pi, +-0,
// angles out of [-pi, pi], and atan2 of random directions.
TEST(AnalysisPolar, LineSectorFollowsItsDefinitionAtEveryEdge) {
  for (const int sectors : {36, 2, 72}) {
    const PolarAccumulator p(sectors);
    const double w = 2.0 * kPi / sectors;  // rad
    auto defined = [&](double theta) {
      double t = std::fmod(theta, kPi);
      if (t < 0.0) t += kPi;
      if (t >= kPi) t -= kPi;
      return std::clamp(static_cast<int>(std::floor(t / w)), 0, sectors / 2 - 1);
    };
    std::vector<double> angles{kPi, -kPi, 0.0, -0.0, 7.0, -10.0, 3.0 * kPi, -2.5 * kPi};
    for (int k = -sectors; k <= sectors; ++k) {
      const double edge = k * w;
      angles.insert(angles.end(), {edge, std::nextafter(edge, 10.0), std::nextafter(edge, -10.0)});
    }
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int k = 0; k < 100000; ++k) angles.push_back(std::atan2(g(rng), g(rng)));
    for (const double theta : angles) ASSERT_EQ(p.line_sector(theta), defined(theta)) << sectors << " sectors, theta " << theta;
  }
}

// add(direction) finds the sector without atan2 (polar_histogram.cpp);
// it must put every direction where add_angle(atan2(y, x)) does: random
// directions of any length, the sector edges' directions and their
// neighbours a few ulps and 1e-13 to 1e-9 rad either way (where add
// falls back to atan2, and just outside that margin), the axes and their
// neighbours with +-0, in 2, 36, 72 and 360 sectors. The reference is the
// angle's own binning, one direction at a time.
TEST(AnalysisPolar, AddPutsEveryDirectionWhereItsAtan2AngleGoes) {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> scale(-150.0, 150.0);
  for (const int sectors : {36, 2, 72, 360}) {
    const double w = 2.0 * kPi / sectors;  // rad
    std::vector<Vec2> dirs{{1, 0}, {-1, 0}, {1, -0.0}, {-1, -0.0}, {0, 1}, {0, -1}, {-0.0, 1}, {-0.0, -1},
                           {1, 1e-300}, {1, -1e-300}, {-1, 1e-300}, {-1, -1e-300}, {1e-300, 1}, {3e200, -4e200}};
    for (int k = -sectors; k <= sectors; ++k) {
      for (const double off : {0.0, 1e-16, -1e-16, 4e-16, -4e-16, 1e-13, -1e-13, 2e-12, -2e-12, 1e-9, -1e-9}) {
        const double a = k * w + off;
        dirs.emplace_back(std::cos(a), std::sin(a));
        dirs.emplace_back(std::nextafter(std::cos(a), 2.0), std::nextafter(std::sin(a), -2.0));
        dirs.emplace_back(1e-7 * std::cos(a), 1e-7 * std::sin(a));
      }
    }
    const int random = sectors == 36 ? 300000 : 30000;
    for (int k = 0; k < random; ++k) dirs.emplace_back(Vec2(g(rng), g(rng)) * std::pow(10.0, scale(rng)));
    PolarAccumulator by_add(sectors), by_angle(sectors);
    for (const Vec2& d : dirs) {
      by_add.clear();
      by_angle.clear();
      by_add.add(d, 1.0);
      by_angle.add_angle(std::atan2(d.y(), d.x()), 1.0);
      ASSERT_TRUE(std::equal(by_add.sums().begin(), by_add.sums().end(), by_angle.sums().begin()))
          << sectors << " sectors, direction (" << d.x() << ", " << d.y() << "), angle " << std::atan2(d.y(), d.x());
    }
  }
}

TEST(AnalysisPolar, SectorsSumToTheTotalWorkAndArePointSymmetric) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ua(-10.0, 10.0), uw(0.0, 1.0);
  PolarAccumulator p(36);
  double sum = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double w = uw(rng);
    p.add_angle(ua(rng), w);
    sum += w;
  }
  EXPECT_NEAR(p.total(), sum, 1e-10 * sum);
  for (int k = 0; k < 18; ++k) EXPECT_DOUBLE_EQ(p.sums()[k], p.sums()[k + 18]);
}

// The binning of a step's dissipating contacts (analysis/dissipation_binning.h)
// against the plain loop it replaces: 20,000 contacts at random, some
// outside the map. On one thread the map and the histogram are the
// loop's, bit for bit; on two the map still is (one thread bins all of
// it, in list order) and the histogram's sectors agree to round-off, the
// same again when repeated, and the same at three and four threads; an
// error in the second thread's share (a tangent that is NaN) reaches the
// caller as the histogram's InputError.
TEST(AnalysisDissipationBinning, TwoThreadsGiveTheLoopsMapAndItsHistogramToRoundOff) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<ContactDissipation> d(20000);
  for (ContactDissipation& c : d) {
    c.point = Vec2(u(rng) * 0.11 - 0.005, u(rng) * 0.11 - 0.005);  // m, the map covers [0, 0.1]^2
    const double a = 2.0 * kPi * u(rng);
    c.tangent = Vec2(std::cos(a), std::sin(a));
    c.slip = u(rng) * 1e-6;                        // J
    c.roll = u(rng) < 0.5 ? 0.0 : u(rng) * 1e-7;  // J
  }
  auto fresh_map = [] { return DissipationMap(Vec2(0.0, 0.0), 1e-3, 100, 100); };
  DissipationMap map_loop = fresh_map();
  PolarAccumulator polar_loop(36);
  for (const ContactDissipation& c : d) {
    map_loop.add(c.point, c.slip + c.roll);
    polar_loop.add(c.tangent, c.slip + c.roll);
  }
  ASSERT_GT(map_loop.outside(), 0.0);
  auto same_map = [&](const DissipationMap& m) {
    return std::equal(m.values().begin(), m.values().end(), map_loop.values().begin()) &&
           m.outside() == map_loop.outside();
  };

  DissipationBinning binning;
  DissipationMap map1 = fresh_map();
  PolarAccumulator polar1(36);
  binning.add(d, &map1, &polar1, 1);
  EXPECT_TRUE(same_map(map1));
  for (int k = 0; k < 36; ++k) EXPECT_EQ(polar1.sums()[k], polar_loop.sums()[k]) << "sector " << k;

  std::vector<double> first_two;
  for (int repeat = 0; repeat < 2; ++repeat) {
    DissipationMap map2 = fresh_map();
    PolarAccumulator polar2(36);
    binning.add(d, &map2, &polar2, 2);
    EXPECT_TRUE(same_map(map2));
    for (int k = 0; k < 36; ++k)
      EXPECT_NEAR(polar2.sums()[k], polar_loop.sums()[k], 1e-12 * polar_loop.total()) << "sector " << k;
    if (repeat == 0) first_two.assign(polar2.sums().begin(), polar2.sums().end());
    else EXPECT_TRUE(std::equal(first_two.begin(), first_two.end(), polar2.sums().begin()));
  }
  // Three and four threads: the same histogram as two, bit for bit (the
  // list is cut in parts that do not depend on the threads).
  for (const int threads : {3, 4}) {
    DissipationMap map_n = fresh_map();
    PolarAccumulator polar_n(36);
    binning.add(d, &map_n, &polar_n, threads);
    EXPECT_TRUE(same_map(map_n)) << threads << " threads";
    EXPECT_TRUE(std::equal(first_two.begin(), first_two.end(), polar_n.sums().begin())) << threads << " threads";
  }

  // Either accumulator alone.
  PolarAccumulator polar_only(36);
  binning.add(d, nullptr, &polar_only, 2);
  EXPECT_NEAR(polar_only.total(), polar_loop.total(), 1e-12 * polar_loop.total());
  // Without a map both threads bin parts; the parts, and so the bits, are the same.
  EXPECT_TRUE(std::equal(first_two.begin(), first_two.end(), polar_only.sums().begin()));
  DissipationMap map_only = fresh_map();
  binning.add(d, &map_only, nullptr, 2);
  EXPECT_TRUE(same_map(map_only));

  d.back().tangent = Vec2(std::nan(""), 0.0);  // in the second thread's share
  PolarAccumulator polar_bad(36);
  EXPECT_THROW(binning.add(d, nullptr, &polar_bad, 2), InputError);
}
