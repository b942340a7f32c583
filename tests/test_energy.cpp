// The energy ledger closes: W + W_body + E_0 = E_strain + E_kin + dissipation.
#include "core/energy_ledger.h"
#include "core/rolling_laws.h"
#include "core/world.h"
#include "sheared_box.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <vector>

using namespace sb;

// A row of discs between two walls, compressed so every contact persists,
// no friction, no damping: the springs are linear and their normals fixed,
// so the leapfrog bookkeeping closes to round-off while the right wall
// moves in and out (boundary work both ways). The step is fixed (a change
// of step breaks the exactness, see World::check_time_step).
TEST(Energy, ElasticFrictionlessUndampedChainClosesToRoundOff) {
  WorldSettings s;
  s.dt = 1e-5;  // about 0.2 sqrt(m / k)
  World w(s);
  const double r = 1e-3, ov = 2e-5;
  const int n = 10;
  for (int i = 0; i < n; ++i) {
    DiscDef d;
    d.radius = r * (1.0 + 0.05 * (i % 3));
    w.add_disc(d);
  }
  // Place them touching with overlap ov along x.
  double x = -ov;
  for (int i = 0; i < n; ++i) {
    const double ri = w.shapes().radius[i];
    x += ri;
    w.bodies().pos[i] = Vec2(x, 0.0);
    w.bodies().vel[i] = Vec2(0.0, 0.0);
    x += ri - ov;
  }
  w.sync_shapes();
  const Index right = w.add_wall({Vec2(x + ov, -0.01), Vec2(x + ov, 0.01), Vec2(0, 0), 0});
  w.add_wall({Vec2(0, -0.01), Vec2(0, 0.01), Vec2(0, 0), 0});
  LinearLaw::Params p;
  p.normal = {1e6, 0.0, 0.0, false};
  p.tangential = {1e6, 0.0, 0.0, 0.0};
  w.set_law(LawTable<LinearLaw>(1, p));
  w.track_work(true);
  EnergyLedger ledger;
  double scale = 0.0;
  for (int i = 0; i < 20000; ++i) {
    w.walls().vel[right] = Vec2(i < 10000 ? -2e-3 : 2e-3, 0.0);
    w.step();
    ledger.add(w.step_work());
    scale = std::max(scale, ledger.E_0 + std::fabs(ledger.W_boundary));
    ASSERT_EQ(w.count_contacts().particle_particle, n - 1) << "a contact broke at step " << i;
  }
  EXPECT_GT(std::fabs(ledger.W_boundary), 1e-3 * ledger.E_0);
  RecordProperty("balance_over_scale", std::to_string(ledger.balance() / scale));
  EXPECT_LT(std::fabs(ledger.balance()), 1e-11 * scale) << "balance " << ledger.balance() << " of " << scale;
  EXPECT_EQ(ledger.D_slip + ledger.D_roll + ledger.D_damp + ledger.D_visc, 0.0);
}

// A compressed, sheared assembly with friction, rolling resistance, local
// damping and dashpots: contacts form, slide and break, and the balance
// stays within 1% of the input work.
TEST(Energy, ShearedAssemblyWithDissipationClosesWithinOnePercent) {
  RRLinearLaw::Params p;
  p.normal = {1e6, 0.1, 0.0, true};
  p.tangential = {1e6, 0.1, 0.0, 0.5};
  p.rolling = {0.0, 1.0, 1e6, 0.2, 1.0, 0.1};
  const EnergyLedger ledger = test::run_sheared_box<RRLinearLaw>(p, [](World&) {});
  EXPECT_GT(ledger.W_boundary, 0.0);
  EXPECT_GT(ledger.D_slip, 0.0);
  EXPECT_GT(ledger.D_roll, 0.0);
  EXPECT_GT(ledger.D_damp, 0.0);
  EXPECT_GT(ledger.D_visc, 0.0);
  RecordProperty("balance_over_W", std::to_string(ledger.balance() / ledger.W_boundary));
  EXPECT_LT(std::fabs(ledger.balance()), 0.01 * ledger.W_boundary)
      << "W " << ledger.W_boundary << " E_strain " << ledger.E_strain << " E_kin " << ledger.E_kinetic << " slip "
      << ledger.D_slip << " roll " << ledger.D_roll << " damp " << ledger.D_damp << " visc " << ledger.D_visc;
}

// Gravity's work is counted as body work: a disc dropped on a floor and
// brought to rest by damping has W_body = m g h dissipated and stored. The
// impacts make and break the contact: each costs the trapezoidal rule an
// error of order (w dt)^2 of the impact energy, so the step is small here.
TEST(Energy, BodyWorkOfGravity) {
  WorldSettings s;
  s.gravity = Vec2(0, -9.81);
  s.local_damping = 0.5;
  s.dt_safety = 0.05;
  World w(s);
  DiscDef d;
  d.radius = 2e-3;
  d.position = Vec2(0, 0.01);
  w.add_disc(d);
  w.add_wall({Vec2(-1, 0), Vec2(1, 0), Vec2(0, 0), 0});
  LinearLaw::Params p;
  p.normal = {1e5, 0.3, 0.0, true};
  p.tangential = {1e5, 0.0, 0.0, 0.5};
  w.set_law(LawTable<LinearLaw>(1, p));
  w.track_work(true);
  EnergyLedger ledger;
  const double y0 = w.bodies().pos[0].y();
  while (w.time() < 1.0) {
    w.step();
    ledger.add(w.step_work());
  }
  const double m = w.bodies().mass[0];
  const double drop = y0 - w.bodies().pos[0].y();
  EXPECT_NEAR(ledger.W_body / (m * 9.81 * drop), 1.0, 1e-9);
  EXPECT_LT(std::fabs(ledger.balance()), 1e-2 * ledger.W_body);
}

// 002's walls are 1e10 kN/m = 1e13 N/m against grain contacts of order
// 1e4-1e6 N/m: an extreme stiffness ratio (1e7 here). The critical step
// follows the wall mode (a disc on a wall has K >= k_wall, so the step is
// at most sqrt(m / k_wall)), and a packing squeezed between such walls runs
// stably at the estimated step, with the ledger closing within 1% of the
// work put in.
TEST(Energy, WallsTenMillionTimesStifferThanTheGrainsStayStable) {
  WorldSettings s;
  s.local_damping = 0.3;
  s.dt_safety = 0.3;
  World w(s);
  // An 8 x 8 square array of equal discs, just touching each other and the walls.
  const double L = 0.02, k_wall = 1e13;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      DiscDef d;
      d.radius = 0.5 * L / 8;
      d.position = Vec2((i + 0.5) * L / 8, (j + 0.5) * L / 8);
      w.add_disc(d);
    }
  const Index top = w.add_wall({Vec2(-0.01, L), Vec2(L + 0.01, L), Vec2(0, 0), 1});
  const Index right = w.add_wall({Vec2(L, -0.01), Vec2(L, L + 0.01), Vec2(0, 0), 1});
  w.add_wall({Vec2(-0.01, 0), Vec2(L + 0.01, 0), Vec2(0, 0), 1});
  w.add_wall({Vec2(0, -0.01), Vec2(0, L + 0.01), Vec2(0, 0), 1});
  LinearLaw::Params grain, wall;
  grain.normal = {1e6, 0.1, 0.0, true};
  grain.tangential = {1e6, 0.1, 0.0, 0.5};
  wall.normal = {k_wall, 0.1, 0.0, true};
  wall.tangential = {k_wall, 0.1, 0.0, 0.0};  // frictionless walls (002)
  LawTable<LinearLaw> table(2, grain);
  table.set(0, 1, wall);
  w.set_law(table);
  w.track_work(true);
  EnergyLedger ledger;
  double m_min = 1e300, m_max = 0.0;
  for (double m : w.bodies().mass) {
    m_min = std::min(m_min, m);
    m_max = std::max(m_max, m);
  }
  // Squeeze 1% from the top and the right in 40,000 steps.
  w.step();
  ledger.add(w.step_work());
  const double speed = 0.01 * L / (40000 * w.dt());
  for (int i = 0; i < 40000; ++i) {
    w.walls().vel[top] = Vec2(0.0, -speed);
    w.walls().vel[right] = Vec2(-speed, 0.0);
    w.step();
    ledger.add(w.step_work());
  }
  EXPECT_LE(w.critical_dt(), std::sqrt(m_max / k_wall));  // any disc on a wall bounds it
  EXPECT_GT(w.critical_dt(), 0.1 * std::sqrt(m_min / k_wall));
  const auto contacts = w.count_contacts();
  EXPECT_GE(contacts.particle_wall, 16u);  // the rows against the moving walls at least
  EXPECT_EQ(contacts.particle_particle, 112u);  // the whole array
  EXPECT_GT(ledger.W_boundary, 0.0);
  RecordProperty("balance_over_W", std::to_string(ledger.balance() / ledger.W_boundary));
  EXPECT_LT(std::fabs(ledger.balance()), 0.01 * ledger.W_boundary)
      << "W " << ledger.W_boundary << " E_strain " << ledger.E_strain << " E_kin " << ledger.E_kinetic << " slip "
      << ledger.D_slip << " damp " << ledger.D_damp << " visc " << ledger.D_visc;
}

// The stored energy measured only on request: the same run (the motion does
// not depend on the bookkeeping), the same ledger on the measured steps,
// and in between step_work().elastic holds the last measured value.
TEST(Energy, ElasticEnergyOnRequestMatchesEveryStep) {
  auto run = [](bool every_step) {
    WorldSettings s;
    s.local_damping = 0.3;
    World w(s);
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        DiscDef d;
        d.radius = 1.1e-3 + 0.1e-3 * ((i * 7 + j * 3) % 5) / 4.0;
        d.position = Vec2((i + 0.5) * 2.5e-3, (j + 0.5) * 2.5e-3);
        w.add_disc(d);
      }
    const Index top = w.add_wall({Vec2(-0.01, 0.02), Vec2(0.03, 0.02), Vec2(0, 0), 0});
    w.add_wall({Vec2(-0.01, 0), Vec2(0.03, 0), Vec2(0, 0), 0});
    w.add_wall({Vec2(0, -0.01), Vec2(0, 0.03), Vec2(0, 0), 0});
    w.add_wall({Vec2(0.02, -0.01), Vec2(0.02, 0.03), Vec2(0, 0), 0});
    LinearLaw::Params p;
    p.normal = {1e6, 0.1, 0.0, true};
    p.tangential = {1e6, 0.1, 0.0, 0.5};
    w.set_law(LawTable<LinearLaw>(1, p));
    w.track_work(true);
    w.elastic_energy_every_step(every_step);
    EnergyLedger ledger;
    std::vector<double> measured, between;
    for (int i = 0; i < 6000; ++i) {
      w.walls().vel[top] = Vec2(0.0, -0.05);
      const bool request = i % 1000 == 999;
      if (request) w.measure_elastic_next_step();
      w.step();
      ledger.add(w.step_work());
      if (request) measured.push_back(ledger.E_strain);
      if (i % 1000 == 500) between.push_back(w.step_work().elastic);
    }
    return std::tuple{measured, between, ledger, w.bodies().pos};
  };
  const auto [m_every, b_every, l_every, x_every] = run(true);
  const auto [m_req, b_req, l_req, x_req] = run(false);
  EXPECT_EQ(x_every, x_req);
  EXPECT_EQ(m_every, m_req);
  ASSERT_EQ(m_req.size(), 6u);
  EXPECT_GT(m_req.back(), 0.0);
  // Between requests: the value of the last request (the first step's at first).
  for (std::size_t k = 1; k < b_req.size(); ++k) EXPECT_EQ(b_req[k], m_req[k - 1]);
  EXPECT_NE(b_req[3], b_every[3]);
  EXPECT_EQ(l_every.balance(), l_req.balance());  // the last step was measured
  EXPECT_LT(std::fabs(l_req.balance()), 0.01 * l_req.W_boundary);
}
