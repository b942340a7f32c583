// 003 Eq. 1 as written (issue 13): the rolling friction force f_r added to
// the tangential contact force at the contact point
// (RollingFrictionRolling::Params::f_r_tangential, core/rolling_laws.h),
// beside the default form, f_r conjugate to the rolling velocity v_r.
// Against values worked out by hand from the definitions of
// core/kinematics.h (v_s, v_r, rho) and core/contact_geometry.h, and
// against the energy ledger's budget.
#include "cases/input/case_common.h"
#include "cases/input/case_reader.h"
#include "core/energy_ledger.h"
#include "core/rolling_laws.h"
#include "core/world.h"
#include "sheared_box.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

using namespace sb;

namespace {

// A law with only f_r besides the normal spring: no tangential spring or
// dashpot (so f_s = 0), no rolling moment (mu_theta = 0 caps it at 0), the
// cap mu_r f_n far away unless asked.
RollingFrictionLaw::Params only_fr(bool tangential, double k_r, double c_r, double mu_r = 10.0) {
  RollingFrictionLaw::Params p;
  p.normal = {1e7, 0.0, 0.0, true};     // N/m, undamped
  p.tangential = {0.0, 0.0, 0.0, 0.5};  // no spring, no dashpot
  p.rolling = {k_r, c_r, mu_r, 0.0, 0.0, 0.0, tangential};
  return p;
}

// Two discs, both driven (every DOF prescribed), A at the origin, B to its
// right at overlap ov: n = (1, 0), t = (0, 1). A at rest; B moving along t
// at v and spinning at w.
struct Pair {
  double ra = 5e-3, rb = 3e-3, ov = 1e-6;  // m
  double v = 0.02, w = 3.0;                // m/s, rad/s
  std::unique_ptr<World> world(const RollingFrictionLaw::Params& p) const {
    auto wd = std::make_unique<World>();
    DiscDef a;
    a.radius = ra;
    a.fixed = kDofAll;
    wd->add_disc(a);
    DiscDef b;
    b.radius = rb;
    b.position = Vec2(ra + rb - ov, 0.0);
    b.velocity = Vec2(0.0, v);
    b.omega = w;
    b.fixed = kDofAll;
    wd->add_disc(b);
    wd->set_law(LawTable<RollingFrictionLaw>(1, p));
    return wd;
  }
};

}  // namespace

// One step of the pair: f_r = -(k_r dt + c_r) v_r (the spring's first
// increment and the dashpot), with, by hand from kinematics.h,
//   rho_A = r_A - ov/2, rho_B = r_B - ov/2, d = r_A + r_B - ov,
//   Omega = v/d, v_r = (rho_A (Omega - 0) - rho_B (Omega - w)) / 2.
// Default form: torques -rho_A f_r/2 on A, +rho_B f_r/2 on B, and
// (rho_A - rho_B) f_r / (2 d) t on B's centre, the opposite on A's.
// Eq. 1 as written: the force f_r t on B at the contact point, -f_r t on A:
// torques -rho_B f_r on B and -rho_A f_r on A (l x t = -rho_B for l_B =
// -rho_B n; l_A = rho_A n on -f_r t), no torque left about the contact
// point, and the recorded ft (what the stress sums) is f_r.
TEST(RollingFrictionLiteral, TwoDiscForcesAndTorquesByHandInBothForms) {
  const Pair g;
  const double k_r = 1e6, c_r = 0.1;  // N/m, N s/m
  const double kn = 1e7;
  const double rho_a = g.ra - 0.5 * g.ov, rho_b = g.rb - 0.5 * g.ov, d = g.ra + g.rb - g.ov;
  const double vr = 0.5 * (rho_a * (g.v / d) - rho_b * (g.v / d - g.w));  // m/s
  const double vs = g.v - g.w * rho_b;                                    // m/s
  ASSERT_GT(std::fabs(vs), 1e-3) << "the set-up should slip, to tell v_s from v_r";
  const double fn = kn * g.ov;

  for (const bool literal : {false, true}) {
    auto w = g.world(only_fr(literal, k_r, c_r));
    w->record_contacts_next_step();
    w->step();
    const double dt = w->dt();
    const double fr = -(k_r * dt + c_r) * vr;  // N, along t
    const double tol = 1e-12 * std::fabs(fn);
    const Vec2 fb = w->bodies().force[1], fa = w->bodies().force[0];
    const double mb = w->bodies().moment[1], ma = w->bodies().moment[0];
    SCOPED_TRACE(literal ? "f_r_tangential" : "default");
    EXPECT_NEAR(fb.x(), fn, tol);
    EXPECT_NEAR(fa.x(), -fn, tol);
    ASSERT_EQ(w->recorded_contacts().size(), 1u);
    const ContactRecord& rec = w->recorded_contacts()[0];
    const double mtol = 1e-12 * std::fabs(fr) * g.ra;
    if (literal) {
      EXPECT_NEAR(fb.y(), fr, 1e-12 * std::fabs(fr));
      EXPECT_NEAR(fa.y(), -fr, 1e-12 * std::fabs(fr));
      EXPECT_NEAR(mb, -rho_b * fr, mtol);
      EXPECT_NEAR(ma, -rho_a * fr, mtol);
      // About the contact point c = (rho_A, 0): M + (x - c) x F for each.
      const Vec2 c(rho_a, 0.0);
      const double about_c = ma + cross(Vec2(Vec2(0.0, 0.0) - c), fa) + mb + cross(Vec2(Vec2(d, 0.0) - c), fb);
      EXPECT_NEAR(about_c, 0.0, mtol);
      EXPECT_NEAR(rec.ft, fr, 1e-12 * std::fabs(fr));
    } else {
      const double fc = (rho_a - rho_b) * fr / (2.0 * d);
      EXPECT_NEAR(fb.y(), fc, 1e-12 * std::fabs(fr));
      EXPECT_NEAR(fa.y(), -fc, 1e-12 * std::fabs(fr));
      EXPECT_NEAR(mb, 0.5 * rho_b * fr, mtol);
      EXPECT_NEAR(ma, -0.5 * rho_a * fr, mtol);
      EXPECT_EQ(rec.ft, 0.0);  // f_s = 0; f_r is not a force at the contact here
    }
  }
}

// The cap and the spring/dashpot split are the default form's: with mu_r
// f_n below the trial force, f_r = -mu_r f_n sign(v_r) in both forms, and
// the spring keeps itself within the cap (capped_spring).
TEST(RollingFrictionLiteral, TheCapIsTheDefaultFormsCap) {
  const Pair g;
  const double mu_r = 1e-3, fn = 1e7 * g.ov;
  const double rho_a = g.ra - 0.5 * g.ov, rho_b = g.rb - 0.5 * g.ov, d = g.ra + g.rb - g.ov;
  const double vr = 0.5 * (rho_a * (g.v / d) - rho_b * (g.v / d - g.w));
  ASSERT_GT(vr, 0.0);
  auto w = g.world(only_fr(true, 1e9, 10.0, mu_r));
  w->step();
  w->record_contacts_next_step();
  w->step();
  // After two steps B has moved along t: the overlap and the normal have
  // changed a little, so the cap is checked against this step's own f_n.
  ASSERT_EQ(w->recorded_contacts().size(), 1u);
  const ContactRecord& rec = w->recorded_contacts()[0];
  EXPECT_NEAR(rec.fn, fn, 1e-2 * fn);
  EXPECT_NEAR(rec.ft, -mu_r * rec.fn, 1e-12 * mu_r * fn);
  // The torque on B is that of -mu_r f_n at its contact point, arm rho_B.
  EXPECT_NEAR(w->bodies().moment[1], rho_b * mu_r * rec.fn, 1e-6 * mu_r * fn * g.rb);
}

// A disc rolling without slip on a floor, driven (every DOF prescribed):
// floor along x, n = (0, 1), t = (-1, 0); the disc's centre moves at +v
// along x and it turns at w = -v / rho, so v_s = (v_c - 0).t - rho w = 0
// and v_r = ((v_c).t + rho w) / 2 = -v (kinematics.h, wall). With k_r and
// c_r and no cap, after step j the spring is k_r v j dt and the dashpot
// c_r v (both along t, against the motion).
//
// Default form: f_r does work f_r v_r, paid by the drive: the ledger's
// boundary work is what the spring stores plus what the dashpot
// dissipates, D_visc = c_r v^2 dt per step, and nothing is plastic.
// Eq. 1 as written: f_r at the contact point does no work in pure rolling
// (f_r v_s = 0): the drive pays nothing, the dashpot dissipates nothing, the
// spring still stores k_r U_r^2 / 2, and the ledger books that as negative
// rolling dissipation: D_roll = -(the spring's gain).
TEST(RollingFrictionLiteral, InPureRollingTheLiteralForceDoesNoWork) {
  const double r = 5e-3, ov = 1e-6, v = 0.01;  // m, m, m/s
  const double rho = r - 0.5 * ov;
  const double k_r = 1e6, c_r = 0.1;
  const int steps = 2000;
  struct Result {
    EnergyLedger ledger;
    double dt = 0.0;
  };
  auto run = [&](bool literal) {
    auto w = std::make_unique<World>();
    w->add_wall({Vec2(-1.0, 0.0), Vec2(1.0, 0.0), Vec2(0.0, 0.0), 0});
    DiscDef b;
    b.radius = r;
    b.position = Vec2(0.0, r - ov);
    b.velocity = Vec2(v, 0.0);
    b.omega = -v / rho;
    b.fixed = kDofAll;
    w->add_disc(b);
    w->set_law(LawTable<RollingFrictionLaw>(1, only_fr(literal, k_r, c_r, 1e9)));
    w->track_work(true);
    Result res;
    for (int i = 0; i < steps; ++i) {
      w->step();
      res.ledger.add(w->step_work());
    }
    res.dt = w->dt();
    return res;
  };
  const Result plain = run(false), lit = run(true);
  // The two forms estimate slightly different steps (the literal form's
  // k_r is a tangential force spring, the default's a rotational one), so
  // each run's expectations use its own dt.
  // The first tracked step opens the ledger (E_0); the intervals are the
  // steps after it: the spring goes from k_r v dt to k_r v N dt.
  auto stored_of = [&](double dt) { return 0.5 * k_r * v * dt * v * dt * (double(steps) * steps - 1.0); };  // J
  auto visc_of = [&](double dt) { return (steps - 1) * c_r * v * v * dt; };  // J, c_r v_r^2 dt per step
  const double stored = stored_of(plain.dt), visc = visc_of(plain.dt);
  const double stored_lit = stored_of(lit.dt), visc_lit = visc_of(lit.dt);
  const EnergyLedger& a = plain.ledger;
  const EnergyLedger& b = lit.ledger;
  ASSERT_GT(stored, 0.0);
  EXPECT_NEAR(a.E_strain - a.E_0, stored, 1e-9 * stored);
  EXPECT_NEAR(b.E_strain - b.E_0, stored_lit, 1e-9 * stored_lit);
  // Default form.
  EXPECT_NEAR(a.D_visc, visc, 1e-9 * visc);
  EXPECT_EQ(a.D_roll, 0.0);
  EXPECT_NEAR(a.W_boundary, stored + visc, 1e-3 * (stored + visc));
  // Eq. 1 as written.
  EXPECT_NEAR(b.W_boundary, 0.0, 1e-9 * (stored_lit + visc_lit));
  EXPECT_NEAR(b.D_visc, 0.0, 1e-9 * visc_lit);
  EXPECT_NEAR(b.D_roll, -stored_lit, 1e-9 * stored_lit);
  EXPECT_NEAR(b.balance(), 0.0, 1e-9 * stored_lit);
  EXPECT_NEAR(a.balance(), 0.0, 1e-3 * (stored + visc));
  RecordProperty("default_W_boundary_J", std::to_string(a.W_boundary));
  RecordProperty("literal_W_boundary_J", std::to_string(b.W_boundary));
}

// A compressed, then sheared, assembly with Eq. 1 as written and every
// dissipation on (friction, f_r and the rolling moment with their
// dashpots, local damping): contacts form, slide and break, and the
// ledger's budget closes within 1% of the input work.
// (tests/sheared_box.h, as Energy.ShearedAssemblyWithDissipationClosesWithinOnePercent.)
TEST(RollingFrictionLiteral, TheBudgetClosesWithinOnePercentOnAShearedAssembly) {
  RollingFrictionLaw::Params p;
  p.normal = {1e6, 0.1, 0.0, true};
  p.tangential = {1e6, 0.1, 0.0, 0.5};
  // k_r a tenth of k_s, c_r about 5% of its critical value on these 8 g
  // discs, a rolling moment of k_s r^2 / 5 with a light dashpot.
  p.rolling = {1e5, 2.0, 0.1, 0.2, 3e-6, 0.1, true};
  double roll_abs = 0.0;  // J, the rolling terms' size, whatever their sign
  const EnergyLedger ledger = test::run_sheared_box<RollingFrictionLaw>(
      p, [&](World& w) { roll_abs += std::fabs(w.step_work().roll); });
  EXPECT_GT(ledger.W_boundary, 0.0);
  EXPECT_GT(ledger.D_slip, 0.0);
  EXPECT_GT(ledger.D_damp, 0.0);
  EXPECT_GT(ledger.D_visc, 0.0);
  EXPECT_GT(roll_abs, 1e-4 * ledger.W_boundary) << "f_r and the moment should have done something";
  RecordProperty("balance_over_W", std::to_string(ledger.balance() / ledger.W_boundary));
  RecordProperty("D_roll_over_W", std::to_string(ledger.D_roll / ledger.W_boundary));
  EXPECT_LT(std::fabs(ledger.balance()), 0.01 * ledger.W_boundary)
      << "W " << ledger.W_boundary << " E_strain " << ledger.E_strain << " E_kin " << ledger.E_kinetic << " slip "
      << ledger.D_slip << " roll " << ledger.D_roll << " damp " << ledger.D_damp << " visc " << ledger.D_visc;
}

// The key: a switch, false by default, inherited by [contact.wall], and
// a value that is not true or false is refused with the key named.
TEST(RollingFrictionLiteral, TheKeyIsASwitchNamedInItsErrors) {
  using namespace sb::cases;
  const std::string base = "[contact]\nlaw = \"rolling_friction\"\nkn = 1e7\nks = 1e7\n";
  {
    auto r = CaseReader::from_string(base, "t.toml");
    const AnyLawTable t = read_contact(r);
    EXPECT_FALSE(std::get<LawTable<RollingFrictionLaw>>(t).at(kGrain, kGrain).rolling.f_r_tangential);
  }
  {
    auto r = CaseReader::from_string(base + "f_r_tangential = true\n", "t.toml");
    const AnyLawTable t = read_contact(r);
    EXPECT_NO_THROW(r.finish());
    const auto& table = std::get<LawTable<RollingFrictionLaw>>(t);
    EXPECT_TRUE(table.at(kGrain, kGrain).rolling.f_r_tangential);
    EXPECT_TRUE(table.at(kGrain, kWall).rolling.f_r_tangential);  // inherited
  }
  {
    auto r = CaseReader::from_string(base + "f_r_tangential = true\n[contact.wall]\nf_r_tangential = false\n", "t.toml");
    const AnyLawTable t = read_contact(r);
    EXPECT_FALSE(std::get<LawTable<RollingFrictionLaw>>(t).at(kGrain, kWall).rolling.f_r_tangential);
  }
  for (const std::string bad : {"f_r_tangential = 1\n", "f_r_tangential = \"tangential\"\n"}) {
    auto r = CaseReader::from_string(base + bad, "t.toml");
    try {
      read_contact(r);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const CaseError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("contact.f_r_tangential"), std::string::npos) << m;
      EXPECT_NE(m.find("must be true or false"), std::string::npos) << m;
    }
  }
  {
    // Overrides too (shearband run --set contact.f_r_tangential=...).
    auto r = CaseReader::from_string(base, "t.toml");
    r.set("contact.f_r_tangential=yes");
    try {
      read_contact(r);
      ADD_FAILURE() << "--set contact.f_r_tangential=yes was accepted";
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find("contact.f_r_tangential"), std::string::npos) << e.what();
    }
  }
  {
    // Another law has no such key.
    auto r = CaseReader::from_string("[contact]\nlaw = \"rrlinear\"\nkn = 1e7\nks = 1e7\nf_r_tangential = true\n", "t.toml");
    read_contact(r);
    try {
      r.finish();
      ADD_FAILURE() << "rrlinear accepted f_r_tangential";
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find("contact.f_r_tangential: unknown key"), std::string::npos) << e.what();
    }
  }
}

// Eq. 1 as written makes f_r a tangential force spring and dashpot: the
// step estimate takes k_r and c_r beside k_s and c_s (and with the arm
// rho^2 for the rotation) instead of the default form's k_r rho^2 / 4.
TEST(RollingFrictionLiteral, TheTimeStepSeesAForceSpring) {
  ContactInput in;
  in.r_min = 5e-3;
  in.r_eff = 2.5e-3;
  in.inv_m_sum = 10.0;
  auto p = only_fr(false, 1e6, 0.1);
  p.tangential.ks = 2e8;
  const PairStiffness plain = stiffness_of<RollingFrictionLaw>(p, 10.0, in);
  p.rolling.f_r_tangential = true;
  const PairStiffness lit = stiffness_of<RollingFrictionLaw>(p, 10.0, in);
  EXPECT_EQ(plain.ks, 2e8);
  EXPECT_EQ(lit.ks, 2e8 + 1e6);
  EXPECT_EQ(lit.cs, plain.cs + 0.1);
  EXPECT_DOUBLE_EQ(plain.kr, 0.25 * 1e6 * 25e-6);
  EXPECT_EQ(lit.kr, 0.0);
  EXPECT_DOUBLE_EQ(plain.cr, 0.25 * 0.1 * 25e-6);
  EXPECT_EQ(lit.cr, 0.0);
}
