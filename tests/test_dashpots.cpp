// Dashpots and the step (core/world_time_step.cpp, "Dashpots"): by default
// a dashpot the springs' step cannot carry shortens the step; with
// WorldSettings::scale_damped_inertia the body is integrated at the
// springs' step with its mass or inertia raised, and the viscous force of
// slow motion is kept; with WorldSettings::implicit_dashpots the moment
// dashpots are solved for with the step's new rates
// (core/world_dashpots.cpp), at the springs' step, with nothing raised.
#include "core/energy_ledger.h"
#include "core/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <memory>

using namespace sb;

namespace {

constexpr double kR = 5e-3;  // m, 003's discs

// 003's law (Eq. 1) with only a rolling-moment dashpot: no tangential
// spring, no rolling springs, limits far away.
RollingFrictionLaw::Params moment_dashpot(double c_theta) {
  RollingFrictionLaw::Params p;
  p.normal = {2.5e8, 0.0, 0.0, true};  // N/m (003 Table 1)
  p.tangential = {0.0, 0.0, 0.0, 0.5};
  p.rolling = {0.0, 0.0, 0.0, 0.0, c_theta, 1e6};
  return p;
}

// Disc B pressed against a fixed disc A, free to turn only, driven by a
// constant moment T on B: I dw/dt = T - c w, so w -> T / c.
enum class Stiff { kSetStep, kScale, kImplicit };  // how the dashpot the step cannot carry is met

std::unique_ptr<World> driven_pair(double c_theta, double torque, double dt = 0.0, Stiff how = Stiff::kScale,
                                   double mu_theta = 1e6) {
  WorldSettings s;
  s.dt = dt;
  s.scale_damped_inertia = how == Stiff::kScale;
  s.implicit_dashpots = how == Stiff::kImplicit;
  auto w = std::make_unique<World>(s);
  DiscDef a;
  a.radius = kR;
  a.fixed = kDofAll;
  w->add_disc(a);
  DiscDef b = a;
  b.position = Vec2(2.0 * kR - 1e-6, 0.0);  // overlap 1 um: f_n = 250 N
  b.fixed = kDofX | kDofY;
  w->add_disc(b);
  RollingFrictionLaw::Params p = moment_dashpot(c_theta);
  p.rolling.mu_theta = mu_theta;
  w->set_law(LawTable<RollingFrictionLaw>(1, p));
  w->set_loads([torque](World& world) { world.loads().moment[1] = torque; });
  return w;
}

// A patch of 003's lattice with every dashpot of Table 2's "no rolling"
// row (c_r = 1 N s/m, c_theta = c_rolling, and damping ratios 0.02),
// compressed by a wall.
std::unique_ptr<World> dashpot_lattice(double c_rolling, Stiff how, double dt = 0.0) {
  WorldSettings s;
  s.dt = dt;
  s.scale_damped_inertia = how == Stiff::kScale;
  s.implicit_dashpots = how == Stiff::kImplicit;
  auto w = std::make_unique<World>(s);
  const int cols = 10, rows = 10;
  const double pitch = 2.0 * kR * (1.0 - 1e-4);  // slightly pressed: contacts from the start
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols - (j % 2); ++i) {
      DiscDef d;
      d.radius = kR;
      d.position = Vec2(kR + i * pitch + (j % 2) * 0.5 * pitch, kR + j * pitch * std::sqrt(3.0) / 2.0);
      w->add_disc(d);
    }
  const double width = cols * pitch + 2.0 * kR * 1e-4, height = (rows - 1) * pitch * std::sqrt(3.0) / 2.0 + 2.0 * kR;
  w->add_wall({Vec2(-kR, 0.0), Vec2(width + kR, 0.0), Vec2(0.0, 0.0), 0});
  w->add_wall({Vec2(-kR, height), Vec2(width + kR, height), Vec2(0.0, -0.01), 0});  // m/s, closing
  w->add_wall({Vec2(0.0, -kR), Vec2(0.0, height + kR), Vec2(0.0, 0.0), 0});
  w->add_wall({Vec2(width, -kR), Vec2(width, height + kR), Vec2(0.0, 0.0), 0});
  RollingFrictionLaw::Params p;
  p.normal = {2.5e8, 0.02, 0.0, true};  // 003 Table 1
  p.tangential = {2.0e8, 0.02, 0.0, 0.5};
  p.rolling = {1e8, c_rolling, 1.0, 2.5, c_rolling, 1.0};  // 003 Table 2, "no rolling"
  w->set_law(LawTable<RollingFrictionLaw>(1, p));
  return w;
}

// `steps` steps with the energy bookkeeping on, and their ledger.
EnergyLedger tracked_steps(World& w, int steps) {
  w.track_work(true);
  EnergyLedger ledger;
  for (int i = 0; i < steps; ++i) {
    w.step();
    ledger.add(w.step_work());
  }
  return ledger;
}

}  // namespace

// c_theta = 1 N m s/rad on a 5 mm disc (003 Table 2, "no rolling"): I / c =
// 2.6e-6 s, five times below the springs' step. The step is the springs'
// (the same as without the dashpot), the inertia is raised, and the disc
// still turns at exactly T / c: the viscous moment of a steady rate is kept.
TEST(Dashpots, AStiffRollingDashpotKeepsTheSpringStepAndItsSteadyMoment) {
  const double c = 1.0, torque = 0.01;  // N m s/rad, N m
  auto plain = driven_pair(0.0, torque);
  plain->step();
  auto w = driven_pair(c, torque);
  w->step();
  EXPECT_DOUBLE_EQ(w->dt(), plain->dt());
  const double inertia = w->bodies().inertia[1];
  ASSERT_GT(c * w->dt() / inertia, 2.0) << "the explicit step could not carry this dashpot";
  const World::DampedInertia raised = w->damped_inertia();
  EXPECT_EQ(raised.rotational, 1);
  EXPECT_EQ(raised.translational, 0);
  EXPECT_NEAR(raised.max_inertia_factor, 2.0 * c * w->dt() / inertia, 1e-12 * raised.max_inertia_factor);
  w->run(3000);
  EXPECT_NEAR(w->bodies().omega[1], torque / c, 1e-12 * torque / c);
}

// The default: the dashpot sets the step. B can only turn and nothing but
// the dashpot resists it, so its one mode's step is I / c (k = 0), and the
// step is dt_safety (0.5) of it; nothing is raised and w -> T / c.
TEST(Dashpots, ByDefaultAStiffDashpotShortensTheStep) {
  const double c = 1.0, torque = 0.01;  // N m s/rad, N m
  auto w = driven_pair(c, torque, 0.0, Stiff::kSetStep);
  w->step();
  const double inertia = w->bodies().inertia[1];
  EXPECT_NEAR(w->dt(), 0.5 * inertia / c, 1e-12 * inertia / c);
  EXPECT_EQ(w->damped_inertia().rotational, 0);
  w->run(2000);
  EXPECT_NEAR(w->bodies().omega[1], torque / c, 1e-9 * torque / c);
}

// The explicit reference: at a step the dashpot allows (a tenth of I / c)
// nothing is raised, and the same steady rate is reached.
TEST(Dashpots, ASmallStepRaisesNothingAndReachesTheSameRate) {
  const double c = 1.0, torque = 0.01;
  auto probe = driven_pair(c, torque);
  const double inertia = probe->bodies().inertia[1];
  auto w = driven_pair(c, torque, 0.1 * inertia / c);
  w->step();
  EXPECT_EQ(w->damped_inertia().rotational, 0);
  w->run(2000);
  EXPECT_NEAR(w->bodies().omega[1], torque / c, 1e-9 * torque / c);
}

// The energy budget with raised inertia: the moment's work goes into the
// dashpot (D_visc) and the (raised) kinetic energy, to round-off.
TEST(Dashpots, TheLedgerClosesWithRaisedInertia) {
  auto w = driven_pair(1.0, 0.01);
  const EnergyLedger ledger = tracked_steps(*w, 4000);
  ASSERT_GT(w->damped_inertia().rotational, 0);
  ASSERT_GT(ledger.W_boundary, 0.0);
  EXPECT_NEAR(ledger.D_visc / ledger.W_boundary, 1.0, 0.01);
  EXPECT_LT(std::fabs(ledger.balance()), 0.01 * ledger.W_boundary);
}

// A patch of 003's lattice with every dashpot of Table 2's "no rolling"
// row (c_r = 1 N s/m, c_theta = 1 N m s/rad, and damping ratios 0.02),
// compressed by a wall: it runs at the step of the same patch without the
// rolling dashpots, stays stable, and its energy budget closes within 1%.
TEST(Dashpots, NoRollingLatticeRunsAtTheSpringStep) {
  auto build = [](double c_rolling) { return dashpot_lattice(c_rolling, Stiff::kScale); };
  auto free_dashpots = build(0.0);
  free_dashpots->step();
  auto w = build(1.0);
  const EnergyLedger ledger = tracked_steps(*w, 3000);
  // The figures the closing notes quote, kept in the test's XML record.
  ::testing::Test::RecordProperty("dt", std::to_string(w->dt()));
  ::testing::Test::RecordProperty("dt_without_rolling_dashpots", std::to_string(free_dashpots->dt()));
  ::testing::Test::RecordProperty("bodies_inertia_raised", static_cast<int>(w->damped_inertia().rotational));
  ::testing::Test::RecordProperty("max_inertia_factor", std::to_string(w->damped_inertia().max_inertia_factor));
  ::testing::Test::RecordProperty("balance_over_work", std::to_string(ledger.balance() / ledger.W_boundary));
  EXPECT_GE(w->dt(), 0.5 * free_dashpots->dt());
  EXPECT_GT(w->damped_inertia().rotational, 0);
  for (std::size_t i = 0; i < static_cast<std::size_t>(w->bodies().size()); ++i) ASSERT_TRUE(std::isfinite(w->bodies().omega[i]));
  ASSERT_GT(ledger.W_boundary, 0.0);
  EXPECT_LT(std::fabs(ledger.balance()), 0.01 * ledger.W_boundary)
      << "W " << ledger.W_boundary << " D_visc " << ledger.D_visc << " E " << ledger.E_strain;
}

// --- implicit moment dashpots (core/world_dashpots.cpp) ----------------------

// c_theta = 1 N m s/rad on a 5 mm disc at the springs' step (C dt / I > 2,
// which no explicit step survives): with the dashpot solved for, the step
// is the springs', nothing is raised, and the steady rate is T / c
// exactly, the viscous moment of a steady rotation kept whole.
TEST(ImplicitDashpots, AStiffMomentDashpotKeepsTheSpringStepAndItsSteadyMoment) {
  const double c = 1.0, torque = 0.01;  // N m s/rad, N m
  auto plain = driven_pair(0.0, torque, 0.0, Stiff::kImplicit);
  plain->step();
  auto w = driven_pair(c, torque, 0.0, Stiff::kImplicit);
  w->step();
  EXPECT_DOUBLE_EQ(w->dt(), plain->dt());
  ASSERT_GT(c * w->dt() / w->bodies().inertia[1], 2.0) << "the explicit step could not carry this dashpot";
  EXPECT_EQ(w->damped_inertia().rotational, 0);
  w->run(200);
  EXPECT_NEAR(w->bodies().omega[1], torque / c, 1e-12 * torque / c);
  // The recorded contact carries the dashpot's moment: on B, -c w = -T.
  w->record_contacts_next_step();
  w->step();
  ASSERT_EQ(w->recorded_contacts().size(), 1u);
  EXPECT_NEAR(w->recorded_contacts()[0].m, -torque, 1e-12 * torque);
}

// Backward Euler of the dashpot alone, by hand: two discs pinned in place,
// free to turn, spun +w0 and -w0/2 with no moment acting. Each step the
// relative rate falls by 1 / (1 + c dt (1/I_A + 1/I_B)), with no change of
// sign however stiff the dashpot, and the two turning together (I_A w_A +
// I_B w_B) is untouched: the dashpot resists w_B - w_A only.
TEST(ImplicitDashpots, TheRelativeRateDecaysByHandAndTheCommonRotationIsKept) {
  WorldSettings s;
  s.implicit_dashpots = true;
  World w(s);
  DiscDef a;
  a.radius = kR;
  a.fixed = kDofX | kDofY;
  a.omega = 2.0;  // rad/s
  w.add_disc(a);
  DiscDef b = a;
  b.position = Vec2(2.0 * kR - 1e-6, 0.0);
  b.omega = -1.0;
  w.add_disc(b);
  const double c = 1.0;  // N m s/rad
  w.set_law(LawTable<RollingFrictionLaw>(1, moment_dashpot(c)));
  w.step();  // the first step sets dt
  const double ia = w.bodies().inertia[0], ib = w.bodies().inertia[1];
  const double momentum = ia * w.bodies().omega[0] + ib * w.bodies().omega[1];
  const double factor = 1.0 / (1.0 + c * w.dt() * (1.0 / ia + 1.0 / ib));
  ASSERT_LT(factor, 0.2) << "a dashpot the explicit step could not carry";
  double rel = w.bodies().omega[1] - w.bodies().omega[0];
  for (int i = 0; i < 5; ++i) {
    w.step();
    const double now = w.bodies().omega[1] - w.bodies().omega[0];
    EXPECT_NEAR(now, factor * rel, 1e-9 * std::fabs(rel));
    rel = now;
    EXPECT_NEAR(ia * w.bodies().omega[0] + ib * w.bodies().omega[1], momentum, 1e-12 * std::fabs(momentum));
  }
}

// The cap: B driven by T above the moment limit mu_theta r f_n against a
// fixed A. The contact holds at the limit, never beyond, so B spins up
// at (T - limit) / I, as by hand.
TEST(ImplicitDashpots, TheCapHoldsTheTotalMoment) {
  const double c = 1.0, mu_theta = 1e-3;  // N m s/rad, -
  const double limit = mu_theta * kR * 250.0;  // N m: f_n = k_n * 1 um = 250 N
  const double torque = 3.0 * limit;           // N m
  auto w = driven_pair(c, torque, 0.0, Stiff::kImplicit, mu_theta);
  w->run(50);
  const double w0 = w->bodies().omega[1];
  w->record_contacts_next_step();
  w->step();
  const double inertia = w->bodies().inertia[1];
  EXPECT_NEAR(w->bodies().omega[1] - w0, (torque - limit) / inertia * w->dt(), 1e-9 * torque / inertia * w->dt());
  ASSERT_EQ(w->recorded_contacts().size(), 1u);
  EXPECT_NEAR(w->recorded_contacts()[0].m, -limit, 1e-9 * limit);
}

// 003's no-rolling patch with the moment dashpots solved for: the step is
// the one without rolling dashpots (c_r's tiny share aside: at least half of
// it), every rate stays finite, and the energy budget closes within 1%.
TEST(ImplicitDashpots, NoRollingLatticeRunsAtTheSpringStepAndTheLedgerCloses) {
  auto free_dashpots = dashpot_lattice(0.0, Stiff::kImplicit);
  free_dashpots->step();
  auto w = dashpot_lattice(1.0, Stiff::kImplicit);
  const EnergyLedger ledger = tracked_steps(*w, 3000);
  ::testing::Test::RecordProperty("dt", std::to_string(w->dt()));
  ::testing::Test::RecordProperty("dt_without_rolling_dashpots", std::to_string(free_dashpots->dt()));
  ::testing::Test::RecordProperty("balance_over_work", std::to_string(ledger.balance() / ledger.W_boundary));
  ::testing::Test::RecordProperty("cg_iterations_per_step",
                                  std::to_string(static_cast<double>(w->profile().dashpot_iterations) / 3000.0));
  EXPECT_GE(w->dt(), 0.5 * free_dashpots->dt());
  EXPECT_EQ(w->damped_inertia().rotational, 0);
  for (std::size_t i = 0; i < static_cast<std::size_t>(w->bodies().size()); ++i) ASSERT_TRUE(std::isfinite(w->bodies().omega[i]));
  ASSERT_GT(ledger.W_boundary, 0.0);
  EXPECT_GT(ledger.D_visc, 0.0);
  EXPECT_LT(std::fabs(ledger.balance()), 0.01 * ledger.W_boundary)
      << "W " << ledger.W_boundary << " D_visc " << ledger.D_visc << " E " << ledger.E_strain;
}

// Where the explicit step carries the dashpot (c_theta = 0.01: C dt / I ~
// 0.1), explicit and implicit are two first-order schemes of one equation:
// after the same compression of the patch at the same step their rates
// agree to a few per cent of the largest rate, and the wall's force to 1%.
TEST(ImplicitDashpots, AgreesWithTheExplicitDashpotWhereBothAreStable) {
  const double dt = 3.5e-6;  // s, below the step both estimate (3.75e-6 s with the dashpot counted)
  auto explicit_w = dashpot_lattice(0.01, Stiff::kSetStep, dt);
  auto implicit_w = dashpot_lattice(0.01, Stiff::kImplicit, dt);
  explicit_w->run(2000);
  implicit_w->run(2000);
  double w_max = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(explicit_w->bodies().size()); ++i) {
    w_max = std::max(w_max, std::fabs(explicit_w->bodies().omega[i]));
    diff = std::max(diff, std::fabs(explicit_w->bodies().omega[i] - implicit_w->bodies().omega[i]));
  }
  ::testing::Test::RecordProperty("max_rate_difference_over_max_rate", std::to_string(diff / w_max));
  ASSERT_GT(w_max, 0.0);
  EXPECT_LT(diff, 0.05 * w_max);
  const double fe = explicit_w->walls().force[1].y(), fi = implicit_w->walls().force[1].y();
  EXPECT_NEAR(fi, fe, 0.01 * std::fabs(fe));
}

TEST(ImplicitDashpots, AndScaledInertiaTogetherAreRefused) {
  WorldSettings s;
  s.implicit_dashpots = true;
  s.scale_damped_inertia = true;
  try {
    World w(s);
    FAIL() << "accepted both";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.implicit_dashpots"), std::string::npos) << e.what();
  }
}

// The damped oscillation of the relative rotation, by hand: two 5 mm discs
// pinned in place, free to turn, a moment spring k_theta and dashpot
// c_theta between them (003 Eq. 1's rolling moment, the cap far away),
// B spun at w0. The relative angle obeys I_eff th'' = -K th - C th'
// (I_eff = 1 / (1/I_A + 1/I_B)), so th(t) = (w0 / w_d) exp(-z w_n t)
// sin(w_d t). With the dashpot solved for, the run follows it over two
// periods within 6% of the first swing at 200 steps a period, and the
// error halves with the step (first order: backward Euler for the
// dashpot, and the leapfrog's start).
TEST(ImplicitDashpots, TheDampedRelativeRotationFollowsTheAnalyticSolution) {
  const double k = 2.5, zeta = 0.1, w0 = 1.0;  // N m/rad, -, rad/s
  auto max_error = [&](int steps_per_period, bool implicit) {
    // Two equal discs: I_eff = I / 2 (the inertia of DiscDef's default density).
    const double inertia = 0.5 * (2600.0 * M_PI * kR * kR) * kR * kR;  // kg m^2
    const double i_eff = 0.5 * inertia, wn = std::sqrt(k / i_eff), c = 2.0 * zeta * std::sqrt(k * i_eff);
    const double wd = wn * std::sqrt(1.0 - zeta * zeta), period = 2.0 * M_PI / wd;
    WorldSettings s;
    s.implicit_dashpots = implicit;
    s.dt = period / steps_per_period;
    World w(s);
    DiscDef a;
    a.radius = kR;
    a.fixed = kDofX | kDofY;
    w.add_disc(a);
    DiscDef b = a;
    b.position = Vec2(2.0 * kR - 1e-6, 0.0);
    b.omega = w0;
    w.add_disc(b);
    RollingFrictionLaw::Params p = moment_dashpot(c);
    p.rolling.k_theta = k;
    w.set_law(LawTable<RollingFrictionLaw>(1, p));
    EXPECT_NEAR(w.bodies().inertia[1], inertia, 1e-9 * inertia) << "the disc's inertia as assumed";
    double err = 0.0;
    for (int n = 0; n < 2 * steps_per_period; ++n) {
      w.step();
      const double t = w.time(), th = w.bodies().angle[1] - w.bodies().angle[0];
      const double exact = w0 / wd * std::exp(-zeta * wn * t) * std::sin(wd * t);
      err = std::max(err, std::fabs(th - exact));
    }
    return err / (w0 / wd);  // of the first swing's amplitude
  };
  const double coarse = max_error(200, true), fine = max_error(400, true);
  const double coarse_explicit = max_error(200, false);
  RecordProperty("max_error_200_steps_a_period", std::to_string(coarse));
  RecordProperty("max_error_400_steps_a_period", std::to_string(fine));
  RecordProperty("max_error_200_steps_a_period_explicit", std::to_string(coarse_explicit));
  EXPECT_LT(coarse, 0.06);
  EXPECT_GT(coarse / fine, 1.6);
  EXPECT_LT(coarse / fine, 2.5);
  // The explicit dashpot, stable at this step, is no closer: most of the
  // error is the leapfrog's start (w0 taken as the rate at -dt/2), not the
  // dashpot's update.
  EXPECT_LT(coarse, 1.2 * coarse_explicit);
}
