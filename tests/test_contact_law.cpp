// The linear contact law's parts against hand-computed values.
#include "core/contact_law.h"
#include "core/laws.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

using namespace sb;

TEST(LinearNormal, SpringAndDashpotAndNoTension) {
  LinearNormal::Params p{1e6, 0.0, 10.0, true};
  ContactInput in;
  in.overlap = 1e-4;
  in.vn = -0.5;  // approaching: the dashpot adds compression
  auto r = LinearNormal::eval(p, in);
  EXPECT_DOUBLE_EQ(r.fn, 1e6 * 1e-4 + 10.0 * 0.5);
  in.vn = 100.0;  // separating fast: the dashpot would pull; no tension caps at 0
  r = LinearNormal::eval(p, in);
  EXPECT_DOUBLE_EQ(r.fn, 0.0);
  p.no_tension = false;
  r = LinearNormal::eval(p, in);
  EXPECT_DOUBLE_EQ(r.fn, 100.0 - 1000.0);
}

TEST(LinearNormal, DampingRatioGivesCriticalCoefficient) {
  // c = 2*beta*sqrt(k*m): beta = 1 is critical damping of k with mass m.
  LinearNormal::Params p{4e6, 0.5, 0.0, false};
  EXPECT_DOUBLE_EQ(LinearNormal::damping(p, 1.0 / 0.01), 2.0 * 0.5 * std::sqrt(4e6 * 0.01));
}

TEST(CoulombTangential, StickThenSlipAtTheLimit) {
  CoulombTangential::Params p{1e6, 0.0, 0.0, 0.5};
  CoulombTangential::History h;
  ContactInput in;
  in.dt = 1e-6;
  in.vs = 1.0;  // 1 um of slip per step
  // Elastic: f = -k*du accumulates, 1 N per step.
  for (int i = 0; i < 3; ++i) {
    auto r = CoulombTangential::eval(p, h, 10.0, in);
    EXPECT_FALSE(r.sliding);
    EXPECT_NEAR(r.ft, -(i + 1) * 1.0, 1e-12);
  }
  // Limit mu*fn = 0.5 N < 4 N: slides with the force at the limit, opposing
  // the motion; the slip is du minus what the spring took.
  auto r = CoulombTangential::eval(p, h, 1.0, in);
  EXPECT_TRUE(r.sliding);
  EXPECT_DOUBLE_EQ(r.ft, -0.5);
  // Spring went from -3 N to -0.5 N: elastic part du_el = -(-0.5 + 3)/k.
  EXPECT_NEAR(r.du_slip, 1e-6 + 2.5 / 1e6, 1e-18);
}

TEST(ContactLaw, SlipWorkIsForceTimesSlip) {
  LinearLaw::Params p{{1e6, 0.0, 0.0, true}, {1e6, 0.0, 0.0, 0.5}, {}};
  LinearLaw::History h;
  h.tangential.fs = -0.5;  // already at the limit for fn = 1 N
  ContactInput in;
  in.overlap = 1e-6;  // fn = 1 N
  in.dt = 1e-6;
  in.vs = 2.0;  // 2 um this step, all of it slip
  ContactWork w;
  auto o = LinearLaw::eval<true>(p, h, in, &w);
  EXPECT_TRUE(o.sliding);
  EXPECT_DOUBLE_EQ(o.ft, -0.5);
  EXPECT_NEAR(w.slip, 0.5 * 2e-6, 1e-18);  // |f| * slip, positive
  EXPECT_DOUBLE_EQ(w.visc, 0.0);
}

TEST(ContactLaw, NoRollingPartTakesNoSpace) {
  // [[no_unique_address]]: the free-rolling law's history is the
  // tangential spring alone.
  EXPECT_EQ(sizeof(LinearLaw::History), sizeof(double));
}

// The one list of laws (core/laws.h): every law's parts name distinct case
// keys, every law has a name, and the names are unique across laws, so a
// case file's [contact] keys and contact.law value mean one thing each.
TEST(LawList, KeyAndLawNamesAreUnique) {
  std::set<std::string> law_names_seen;
  std::size_t laws = 0;
  Laws::each([&]<class L>() {
    ++laws;
    ASSERT_GE(L::kNames.size(), 1u);
    for (const char* n : L::kNames) EXPECT_TRUE(law_names_seen.insert(n).second) << "law name " << n << " twice";
    std::set<std::string> keys;
    auto add = [&](const auto& part_keys) {
      for (const auto& k : part_keys) EXPECT_TRUE(keys.insert(k.name).second) << L::kNames[0] << ": key " << k.name;
    };
    add(L::NormalPart::kNumbers);
    add(L::NormalPart::kSwitches);
    add(L::TangentialPart::kNumbers);
    add(L::TangentialPart::kSwitches);
    add(L::RollingPart::kNumbers);
    add(L::RollingPart::kSwitches);
    EXPECT_TRUE(keys.count("kn") && keys.count("ks") && keys.count("friction"));
  });
  EXPECT_EQ(laws, std::variant_size_v<AnyLawTable>);
  EXPECT_EQ(law_names().size(), law_names_seen.size());
  EXPECT_EQ(law_label(AnyLawTable(LawTable<RRLinearLaw>{})), "rrlinear (or moment_transfer)");
}

// Every key's example lies in its allowed range (the benchmark runs the
// examples), and a required key has no fallback to fall back on.
TEST(LawList, ExamplesAreInRange) {
  Laws::each([&]<class L>() {
    auto check = [&](const auto& part_keys) {
      for (const auto& k : part_keys) {
        if (!(k.word && k.example_is_word)) {
          EXPECT_TRUE(k.range.contains(k.example)) << k.name;
        }
        if (!k.required && !k.word) {
          EXPECT_TRUE(k.range.contains(k.fallback)) << k.name;
        }
      }
    };
    check(L::NormalPart::kNumbers);
    check(L::TangentialPart::kNumbers);
    check(L::RollingPart::kNumbers);
    typename L::Params p{examples<typename L::NormalPart>(), examples<typename L::TangentialPart>(),
                         examples<typename L::RollingPart>()};
    L::complete(p);
    EXPECT_NO_THROW(L::validate(p, "")) << L::kNames[0];
  });
}

// capped_springs() (two springs in the lanes of an Eigen::Array2d, 003's
// rolling force and moment) against capped_spring() one spring at a time:
// the same numbers, bit for bit, in every regime (stick, slip either way,
// the dashpot cut by the cap, no stiffness, no limit, a NaN let through),
// with the two lanes in different regimes.
TEST(CappedSprings, TwoLanesGiveTheOneSpringNumbers) {
  struct Case {
    double old, k, inc, dash, limit;
  };
  const double nan = std::nan("");
  const Case cases[] = {
      {0.2, 10.0, 0.01, 0.05, 1.0},    // stick
      {0.9, 10.0, -0.05, 0.0, 1.0},    // slips at +limit
      {-0.9, 10.0, 0.05, 0.0, 1.0},    // slips at -limit
      {0.5, 1.0, 0.0, -3.0, 1.0},      // the dashpot cut by the cap
      {0.0, 0.0, 0.3, 0.5, 0.2},       // no spring, the dashpot capped
      {0.4, 10.0, 0.01, 0.0, 0.0},     // no limit
      {0.1, 10.0, nan, 0.0, 1.0},      // a NaN increment goes through
      {0.1, 10.0, 0.01, 0.0, nan},     // a NaN limit
  };
  auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; };
  for (const Case& x : cases)
    for (const Case& y : cases) {
      const auto [cx, cy] = capped_springs({x.old, y.old}, {x.k, y.k}, {x.inc, y.inc}, {x.dash, y.dash},
                                            {x.limit, y.limit});
      for (const auto& [lane, c] : {std::pair{cx, x}, std::pair{cy, y}}) {
        const CappedSpring one = capped_spring(c.old, c.k, c.inc, c.dash, c.limit);
        EXPECT_TRUE(same(lane.total, one.total)) << c.old << " " << c.inc << " " << c.limit;
        EXPECT_TRUE(same(lane.spring, one.spring)) << c.old << " " << c.inc << " " << c.limit;
        EXPECT_TRUE(same(lane.dash, one.dash)) << c.old << " " << c.inc << " " << c.limit;
        EXPECT_TRUE(same(lane.plastic, one.plastic)) << c.old << " " << c.inc << " " << c.limit;
        EXPECT_EQ(lane.capped, one.capped) << c.old << " " << c.inc << " " << c.limit;
      }
    }
  // And the regimes are what the comments say (the comparison above would
  // pass for two wrong implementations that agree).
  const CappedSpring slip = capped_spring(0.9, 10.0, -0.05, 0.0, 1.0);
  EXPECT_EQ(slip.spring, 1.0);
  EXPECT_NEAR(slip.plastic, -0.04, 1e-15);  // trial 1.4: 0.4 of it over the limit, / k
  const CappedSpring cut = capped_spring(0.5, 1.0, 0.0, -3.0, 1.0);
  EXPECT_EQ(cut.total, -1.0);
  EXPECT_EQ(cut.dash, -1.5);
}
