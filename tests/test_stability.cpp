// `shearband stability` (cases/app/stability.h, issue 14): every hard scene
// at the fast sizes either runs stably at the engine's own step or stops
// with a message naming the cause and the fix; and the checks it relies on,
// each against a hand-built configuration: the confining-pressure check
// (cases/protocols/pressure_check.h), the start-overlap check
// (World::check_start_overlaps), the critical step of a clump whose pebbles
// nearly coincide (core/world_time_step.cpp), the capped spring with a
// dominant dashpot (core/contact_law.h) and Iwashita-Oda's (core/rolling_laws.h).
#include "cases/app/run.h"
#include "cases/app/stability.h"
#include "cases/input/case_reader.h"
#include "cases/protocols/pressure_check.h"
#include "clumps/clump_world.h"
#include "clumps/templates.h"
#include "core/errors.h"
#include "core/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace sb;
using namespace sb::cases;

namespace {

// The fast sizes, run once for the whole suite (about 0.3 s in release).
const std::vector<SceneOutcome>& outcomes() {
  static const std::vector<SceneOutcome> o = run_stability(true);
  return o;
}

const SceneOutcome& scene(const std::string& name_start) {
  for (const SceneOutcome& o : outcomes())
    if (o.name.rfind(name_start, 0) == 0) return o;
  ADD_FAILURE() << "no scene named " << name_start << "...";
  static const SceneOutcome none;
  return none;
}

bool contains(const std::string& s, const std::string& word) { return s.find(word) != std::string::npos; }

}  // namespace

// No scene ends NaN or silently wrong: each is stable or stopped with a
// diagnosis, every reported figure is finite, and no chosen step exceeds
// the estimate.
TEST(StabilityScenes, EachIsStableOrStopsWithADiagnosis) {
  ASSERT_EQ(outcomes().size(), 13u);
  for (const SceneOutcome& o : outcomes()) {
    SCOPED_TRACE(o.name);
    EXPECT_TRUE(o.stable() || (o.stopped && !o.diagnosis.empty())) << o.diagnosis;
    EXPECT_FALSE(std::isnan(o.dt_ratio));
    EXPECT_FALSE(std::isnan(o.residual));
    EXPECT_FALSE(std::isnan(o.residual_signed));
    EXPECT_FALSE(std::isnan(o.twin_residual));
    EXPECT_FALSE(o.negative_dissipation);
    if (o.dt_ratio > 0.0) {
      EXPECT_LE(o.dt_ratio, 1.0);
    }
    if (!o.stopped) {
      EXPECT_GT(o.dt_ratio, 0.0);
      EXPECT_GT(o.steps, 0);
      EXPECT_TRUE(std::isfinite(o.residual));
    }
  }
  for (std::size_t k = 0; k < outcomes().size(); ++k) {
    const std::string id = "scene" + std::to_string(k + 1);
    RecordProperty(id + "_dt_ratio", std::to_string(outcomes()[k].dt_ratio));
    RecordProperty(id + "_residual", std::to_string(outcomes()[k].residual));
  }
}

TEST(StabilityScenes, TheRunnableScenesRunStablyAtTheEstimatedStep) {
  for (const char* name : {"walls 1e13", "membrane discs", "k_n contrast", "rolling arm", "rolling springs",
                           "003 dashpots (", "003 dashpots, scaled", "003 dashpots, implicit", "local damping 0", "local damping 0.99", "clumps of 3"}) {
    const SceneOutcome& o = scene(name);
    SCOPED_TRACE(o.name);
    EXPECT_TRUE(o.stable()) << o.diagnosis;
    EXPECT_FALSE(o.stopped) << o.diagnosis;
  }
  // Stable with the strict residual, but for the rolling arm: its
  // Bardet-Huang k_r makes the ledger lose energy by construction, and its
  // constant-k_r twin must balance.
  for (const SceneOutcome& o : outcomes())
    if (!o.stopped && o.name.rfind("rolling arm", 0) != 0) {
      EXPECT_LT(o.residual, kStableResidual) << o.name;
    }
  const SceneOutcome& arm = scene("rolling arm");
  if (arm.residual >= kStableResidual) {
    EXPECT_GT(arm.residual_signed, 0.0);
    EXPECT_GE(arm.twin_residual, 0.0);
    EXPECT_LT(arm.twin_residual, kStableResidual);
    EXPECT_TRUE(contains(arm.diagnosis, "Bardet-Huang")) << arm.diagnosis;
  }
  // 003's dashpots: by default they set the step and nothing is raised;
  // scaled, they are carried by raising inertia, and the row says so.
  EXPECT_FALSE(contains(scene("003 dashpots (").diagnosis, "raised inertia")) << scene("003 dashpots (").diagnosis;
  EXPECT_TRUE(contains(scene("003 dashpots, scaled").diagnosis, "raised inertia"))
      << scene("003 dashpots, scaled").diagnosis;
  // Implicit: nothing raised, and the row says how it was solved.
  const SceneOutcome& implicit = scene("003 dashpots, implicit");
  EXPECT_FALSE(contains(implicit.diagnosis, "raised inertia")) << implicit.diagnosis;
  EXPECT_TRUE(contains(implicit.diagnosis, "solved implicitly")) << implicit.diagnosis;
}

TEST(StabilityScenes, ADiscInAWallStopsBeforeTheFirstStepNamingTheWall) {
  const SceneOutcome& o = scene("a disc 0.8 r inside a wall");
  EXPECT_TRUE(o.stopped);
  EXPECT_EQ(o.steps, 0);
  EXPECT_TRUE(contains(o.diagnosis, "wall")) << o.diagnosis;
  EXPECT_TRUE(contains(o.diagnosis, "0.8 of the smaller radius")) << o.diagnosis;
  EXPECT_TRUE(contains(o.diagnosis, "place the disc clear of the wall")) << o.diagnosis;
}

TEST(StabilityScenes, APressureTheContactsCannotCarryStopsNamingKnAndTheFix) {
  const SceneOutcome& o = scene("pressure beyond the contacts");
  EXPECT_TRUE(o.stopped);
  EXPECT_EQ(o.steps, 0);
  EXPECT_TRUE(contains(o.diagnosis, "pressure")) << o.diagnosis;
  EXPECT_TRUE(contains(o.diagnosis, "k_n")) << o.diagnosis;
  EXPECT_TRUE(contains(o.diagnosis, "0.6 of the grain radius")) << o.diagnosis;
  EXPECT_TRUE(contains(o.diagnosis, "stiffer contacts (contact.kn) or a lower pressure")) << o.diagnosis;
}

// --- the confining-pressure check -------------------------------------------

TEST(PressureCheck, OverlapRatioIsTwoPTOverKn) {
  EXPECT_DOUBLE_EQ(pressure_overlap_ratio(1e5, 1.0, 8e7), 2.5e-3);   // 001: 100 kPa, 8e7 N/m
  EXPECT_DOUBLE_EQ(pressure_overlap_ratio(2.4e7, 1.0, 8e7), 0.6);    // the stability scene
  EXPECT_DOUBLE_EQ(pressure_overlap_ratio(1e6, 0.01, 1e6), 0.02);    // a thin specimen
  EXPECT_DOUBLE_EQ(pressure_overlap_ratio(0.0, 1.0, 8e7), 0.0);
}

namespace {

std::string pressure_case(const std::string& pressure, const std::string& kn) {
  return R"(
[case]
name = "pressure_check"
kind = "biaxial"
[specimen]
kind = "hex"
radius = 1e-3
long_row = 6
rows = 6
[contact]
law = "linear"
kn = )" + kn + R"(
ks = 8e7
friction = 0.5
[boundary]
lateral = "walls"
pressure = )" + pressure + R"(
[shear]
axial_strain = 0.001
inertial_number = 1e-3
)";
}

}  // namespace

// The case-read check: 24 MPa on 8e7 N/m (0.6 of a radius) is refused at
// boundary.pressure; 100 kPa (0.0025), and 24 MPa on 1e9 N/m (0.048), are
// accepted; the limit is world.max_overlap_ratio.
TEST(PressureCheck, ACaseIsRefusedOnlyWhenItsPressureOverlapsBeyondTheLimit) {
  {
    CaseReader r = CaseReader::from_string(pressure_case("2.4e7", "8e7"), "p");
    try {
      check_case(r);
      ADD_FAILURE() << "accepted";
    } catch (const CaseError& e) {
      EXPECT_TRUE(contains(e.what(), "boundary.pressure")) << e.what();
      EXPECT_TRUE(contains(e.what(), "grain-grain")) << e.what();
      EXPECT_TRUE(contains(e.what(), "2 p t / k_n = 0.6")) << e.what();
    }
  }
  {
    CaseReader r = CaseReader::from_string(pressure_case("1e5", "8e7"), "p");
    EXPECT_NO_THROW(check_case(r));
  }
  {
    CaseReader r = CaseReader::from_string(pressure_case("2.4e7", "1e9"), "p");
    EXPECT_NO_THROW(check_case(r));
  }
  {
    // 0.6 passes when the run would stop only at 0.7 of a radius.
    CaseReader r = CaseReader::from_string(pressure_case("2.4e7", "8e7") + "[world]\nmax_overlap_ratio = 0.7\n", "p");
    EXPECT_NO_THROW(check_case(r));
  }
}

// --- the start-overlap check ------------------------------------------------

namespace {

constexpr double kR = 1e-3;  // m

LinearLaw::Params linear() {
  LinearLaw::Params p;
  p.normal.kn = 8e7;
  p.tangential.ks = 8e7;
  p.tangential.mu = 0.5;
  return p;
}

// A disc of radius kR whose centre is (1 - depth) kR above the wall y = 0:
// it overlaps the wall by depth kR.
std::unique_ptr<World> disc_in_wall(double depth) {
  auto w = std::make_unique<World>();
  w->set_law(LawTable<LinearLaw>(1, linear()));
  w->add_wall({Vec2(-0.01, 0.0), Vec2(0.01, 0.0)});
  DiscDef d;
  d.radius = kR;
  d.position = Vec2(0.0, (1.0 - depth) * kR);
  w->add_disc(d);
  return w;
}

std::unique_ptr<World> two_discs(double distance) {
  auto w = std::make_unique<World>();
  w->set_law(LawTable<LinearLaw>(1, linear()));
  DiscDef d;
  d.radius = kR;
  w->add_disc(d);
  d.position = Vec2(distance, 0.0);
  w->add_disc(d);
  return w;
}

}  // namespace

TEST(StartOverlap, ADiscEightTenthsOfItsRadiusInsideAWallIsRefused) {
  auto w = disc_in_wall(0.8);
  try {
    w->step();
    ADD_FAILURE() << "the first step ran";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "starts inside wall 0")) << e.what();
    EXPECT_TRUE(contains(e.what(), "0.8 of the smaller radius")) << e.what();
  }
  EXPECT_EQ(w->step_index(), 0);
}

TEST(StartOverlap, ADiscATenthOfItsRadiusInsideAWallRuns) {
  auto w = disc_in_wall(0.1);
  EXPECT_NO_THROW(w->run(10));
  EXPECT_EQ(w->step_index(), 10);
  EXPECT_GT(w->bodies().vel[0].y(), 0.0);  // pushed out
}

TEST(StartOverlap, TwoDiscsOneInsideTheOtherAreRefusedAndATouchingPairRuns) {
  auto deep = two_discs(0.4 * kR);  // overlap 1.6 r
  EXPECT_THROW(deep->step(), InputError);
  auto shallow = two_discs(1.9 * kR);  // overlap 0.1 r
  EXPECT_NO_THROW(shallow->run(10));
}

// --- the critical step of nearly coincident pebbles --------------------------

// A clump of three pebbles of radius kR whose centres are e = 1e-3 kR from
// its centroid: a neighbour touching one touches all three, a neighbouring
// such clump makes nine contacts. The estimate bounds the body by the
// stiffest contact it could make (k = max(k_n, k_s), here k_n = k_s):
//   one centred disc:  w^2 = k / m (translation), k_s r^2 / I (rotation)
//   the clump:         9 k / M, 9 k (r + e)^2 / J (each pebble's lever
//                      |offset| + r; not centred)
// so dt_clump / dt_disc = min(sqrt(M / 9k), sqrt(J / 9k) / (r + e)) /
// min(sqrt(m / k), sqrt(I / k) / r): 1/3 up to the union's slightly larger
// mass and inertia and the lever e. Pebbles 0.6 r from the centroid (1.04 r
// apart, beyond max_overlap_ratio r) count once each.
TEST(ClumpStack, ThreeCoincidentPebblesCutTheCriticalStepToAThird) {
  const double k = linear().normal.kn;  // N/m, = k_s
  auto estimate = [&](const std::vector<Pebble>& pebbles, double& mass, double& inertia) {
    World w;
    w.set_law(LawTable<LinearLaw>(1, linear()));
    const Index b = pebbles.size() == 1 && pebbles[0].offset.isZero()
                        ? w.add_disc({Vec2(0.0, 0.0), pebbles[0].radius})
                        : add_clump(w, make_template("t", pebbles), Vec2(0.0, 0.0), 0.3, 2600.0, 0);
    mass = w.bodies().mass[static_cast<std::size_t>(b)];
    inertia = w.bodies().inertia[static_cast<std::size_t>(b)];
    return w.estimate_critical_dt();
  };
  auto ring = [](double e) {
    std::vector<Pebble> p;
    for (int i = 0; i < 3; ++i) p.push_back({Vec2(e * std::cos(2.0 * M_PI * i / 3.0), e * std::sin(2.0 * M_PI * i / 3.0)), kR});
    return p;
  };
  double m = 0.0, inertia = 0.0;
  const double dt_disc = estimate({{Vec2(0.0, 0.0), kR}}, m, inertia);
  EXPECT_NEAR(dt_disc, std::min(std::sqrt(m / k), std::sqrt(inertia / k) / kR), 1e-15 * dt_disc);

  const double e = 1e-3 * kR;
  double mc = 0.0, jc = 0.0;
  const double dt_clump = estimate(ring(e), mc, jc);
  const double expected = std::min(std::sqrt(mc / (9.0 * k)), std::sqrt(jc / (9.0 * k)) / (kR + e));
  EXPECT_NEAR(dt_clump, expected, 1e-12 * expected);
  const double ratio = dt_clump / dt_disc;
  EXPECT_NEAR(ratio, 1.0 / 3.0, 2e-3);
  RecordProperty("dt_ratio_coincident_over_disc", std::to_string(ratio));

  // Apart: each pebble one contact.
  const double apart = 0.6 * kR;
  double ma = 0.0, ja = 0.0;
  const double dt_apart = estimate(ring(apart), ma, ja);
  const double expected_apart = std::min(std::sqrt(ma / k), std::sqrt(ja / k) / (kR + apart));
  EXPECT_NEAR(dt_apart, expected_apart, 1e-12 * expected_apart);
}

// --- the capped spring with a dashpot ----------------------------------------

// A dashpot that pushes the total past the limit caps the total, not the
// spring: the spring keeps its trial value (sign included), the dashpot
// gets what the limit leaves. Before issue 14 the spring took the capped
// total's value and sign, energy from nothing (the 003 scene's negative
// rolling dissipation).
TEST(CappedSpring, ADominantDashpotNeverSetsTheSpring) {
  const CappedSpring c = capped_spring(0.5, 1.0, 0.0, -3.0, 1.0);
  EXPECT_DOUBLE_EQ(c.total, -1.0);
  EXPECT_DOUBLE_EQ(c.spring, 0.5);
  EXPECT_DOUBLE_EQ(c.dash, -1.5);
  EXPECT_DOUBLE_EQ(c.plastic, 0.0);
  EXPECT_TRUE(c.capped);
  // A spring beyond the limit slips to it; the dashpot pulling back acts.
  const CappedSpring s = capped_spring(0.9, 1.0, -0.5, -0.5, 1.0);
  EXPECT_DOUBLE_EQ(s.spring, 1.0);
  EXPECT_DOUBLE_EQ(s.plastic, -0.4);
  EXPECT_DOUBLE_EQ(s.total, 0.5);
  EXPECT_DOUBLE_EQ(s.dash, -0.5);
  // Without a dashpot: the elastic-perfectly-plastic spring as it was.
  const CappedSpring p = capped_spring(0.9, 2.0, -0.25, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(p.spring, 1.0);
  EXPECT_DOUBLE_EQ(p.total, 1.0);
  EXPECT_DOUBLE_EQ(p.dash, 0.0);
  EXPECT_DOUBLE_EQ(p.plastic, -0.2);
  EXPECT_TRUE(p.capped);
}

// The same for Iwashita-Oda's rolling moment with a viscous C_r (001 Eq. 4;
// 0 in 001's runs): the dashpot never sets theta_el.
TEST(CappedSpring, IwashitaOdaKeepsItsSpringUnderADominantDashpot) {
  IwashitaOdaRolling::Params p;
  p.bardet_huang = false;
  p.kr = 1.0;   // N m/rad
  p.eta = 1.0;  // m: limit eta |N| = 1 N m at N = 1 N
  p.c_r = 1.0;  // N m s/rad
  IwashitaOdaRolling::History h;
  h.theta_el = -0.5;  // rad: spring moment +0.5 N m
  ContactInput in;
  in.w_rel = 3.0;  // rad/s: dashpot -3 N m
  in.dt = 1e-9;    // s
  in.r_min = 1e-3;
  const RollingResult r = IwashitaOdaRolling::eval(p, h, 1.0, in);
  EXPECT_DOUBLE_EQ(r.m, -1.0);                          // the total, capped
  EXPECT_DOUBLE_EQ(h.theta_el, -0.5 + 3.0 * in.dt);     // the spring took the increment, its sign kept
  EXPECT_DOUBLE_EQ(r.work_plastic, 0.0);
  EXPECT_NEAR(r.work_visc, 1.5 * 3.0 * in.dt, 1e-16);  // J, the dashpot's part -1.5 N m over 3e-9 rad
  // Without the dashpot: the elastic-perfectly-plastic spring.
  p.c_r = 0.0;
  h.theta_el = -0.9;
  in.w_rel = -0.5 / in.dt;  // dtheta = -0.5: trial -1.4, moment 1.4 > 1
  const RollingResult q = IwashitaOdaRolling::eval(p, h, 1.0, in);
  EXPECT_DOUBLE_EQ(q.m, 1.0);
  EXPECT_DOUBLE_EQ(h.theta_el, -1.0);
  EXPECT_NEAR(q.work_plastic, -0.5 * (0.9 + 1.0) * (-1.4 + 1.0), 1e-15);  // 0.38 J
  EXPECT_EQ(q.work_visc, 0.0);
}
