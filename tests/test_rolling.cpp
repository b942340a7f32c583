// Rolling-resistance laws against derived values.
#include "core/rolling_laws.h"
#include "core/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace sb;

namespace {

constexpr double kG = 9.81;

template <class Law>
typename Law::Params base(double kn, double ks, double mu) {
  typename Law::Params p;
  p.normal = {kn, 0.2, 0.0, true};
  p.tangential = {ks, 0.0, 0.0, mu};
  return p;
}

// A disc of radius r resting on a long floor under gravity g (vector).
template <class Law>
std::unique_ptr<World> disc_on_floor(const typename Law::Params& p, double r, Vec2 g, Vec2 v0, double w0) {
  WorldSettings s;
  s.gravity = g;
  s.dt_safety = 0.2;
  auto world = std::make_unique<World>(s);
  World& w = *world;
  DiscDef d;
  d.radius = r;
  const double m = disc_mass(r, d.density, 1.0);
  d.position = Vec2(0.0, r + g.y() * m / p.normal.kn);  // resting overlap (g.y < 0)
  d.velocity = v0;
  d.omega = w0;
  w.add_disc(d);
  w.add_wall({Vec2(-10.0, 0.0), Vec2(10.0, 0.0), Vec2(0.0, 0.0), 0});
  w.set_law(LawTable<Law>(1, p));
  return world;
}

// Rolling at v0 (no slip: mu large) against a limit moment M*, the disc
// loses (3/4) m v^2 (translation + rotation, I = m r^2 / 2) at the rate
// M* v / r, so it decelerates at (2/3) M*/(m r) and stops after
//   s = 3 m r v0^2 / (4 M*).
template <class Law>
double stopping_distance(const typename Law::Params& p, double r, double v0) {
  auto world = disc_on_floor<Law>(p, r, Vec2(0.0, -kG), Vec2(v0, 0.0), -v0 / r);
  World& w = *world;
  const double x0 = w.bodies().pos[0].x();
  while (w.time() < 5.0 && w.bodies().vel[0].x() > 1e-5) w.step();
  EXPECT_LT(w.bodies().vel[0].x(), 1e-4) << "still rolling";
  return w.bodies().pos[0].x() - x0;
}

}  // namespace

TEST(Rolling, RRLinearDiscStopsWithinThePredictedDistance) {
  const double r = 5e-3, v0 = 0.2, mu_r = 0.1;
  auto p = base<RRLinearLaw>(1e6, 1e6, 1.0);
  p.rolling = {0.0, 1.0, 1e6, mu_r, 1.0, 0.0};  // k_r = k_s R^2, R = r on a wall
  const double m = disc_mass(r, 2600.0, 1.0);
  const double m_star = mu_r * r * m * kG;  // 002 App. B, R-bar = r on a wall
  const double predicted = 3.0 * m * r * v0 * v0 / (4.0 * m_star);
  EXPECT_NEAR(stopping_distance<RRLinearLaw>(p, r, v0) / predicted, 1.0, 0.02);
}

TEST(Rolling, IwashitaOdaDiscStopsWithinThePredictedDistance) {
  const double r = 5e-3, v0 = 0.2, eta = 5e-4;
  auto p = base<IwashitaOdaLaw>(1e6, 1e6, 1.0);
  p.rolling = {0.0, true, 0.5, eta, 0.0};  // Bardet-Huang k_r
  const double m = disc_mass(r, 2600.0, 1.0);
  const double predicted = 3.0 * m * r * v0 * v0 / (4.0 * eta * m * kG);  // M* = eta N, N = m g
  EXPECT_NEAR(stopping_distance<IwashitaOdaLaw>(p, r, v0) / predicted, 1.0, 0.02);
}

// On a slope beta (gravity tilted), a non-sliding disc needs a rolling
// moment m g sin(beta) r; RRLCM offers at most mu_r r m g cos(beta): it
// holds iff mu_r >= tan(beta) (002 Eq. 1). When it rolls, it accelerates at
// g (sin(beta) - mu_r cos(beta)) / (3/2).
TEST(Rolling, DiscOnAnInclineHoldsIffMuRExceedsTanBeta) {
  const double r = 5e-3, beta = 20.0 * kPi / 180.0;
  const Vec2 g(kG * std::sin(beta), -kG * std::cos(beta));
  for (double mu_r : {0.40, 0.30}) {
    auto p = base<RRLinearLaw>(1e6, 1e6, 1.0);
    p.rolling = {0.0, 1.0, 1e6, mu_r, 1.0, 0.0};
    auto world = disc_on_floor<RRLinearLaw>(p, r, g, Vec2(0, 0), 0.0);
    World& w = *world;
    const double x0 = w.bodies().pos[0].x();
    const double T = 0.3;
    while (w.time() < T) w.step();
    const double moved = w.bodies().pos[0].x() - x0;
    if (mu_r > std::tan(beta)) {
      EXPECT_LT(std::fabs(moved), 1e-5) << "mu_r " << mu_r;
    } else {
      const double a = kG * (std::sin(beta) - mu_r * std::cos(beta)) / 1.5;
      EXPECT_NEAR(moved / (0.5 * a * T * T), 1.0, 0.03) << "mu_r " << mu_r;
    }
  }
}

// Below the limit the rolling spring is elastic: a rotation and its
// reversal return the moment to zero and dissipate nothing. Beyond it, the
// dissipated work is the limit moment times the plastic rotation.
template <class R>
void check_elastic_plastic(const typename R::Params& p, double fn, double limit, double kr) {
  ContactInput in;
  in.dt = 1e-6;
  in.r_eff = 2.5e-3;
  in.r_min = 5e-3;
  in.inv_i_sum = 1e6;
  typename R::History h;
  double work = 0.0;
  auto turn = [&](double angle, int steps) {
    in.w_rel = angle / (steps * in.dt);
    double m = 0.0;
    for (int i = 0; i < steps; ++i) {
      const RollingResult r = R::eval(p, h, fn, in);
      work += r.work_plastic;
      m = r.m;
    }
    return m;
  };
  const double elastic = 0.5 * limit / kr;
  EXPECT_NEAR(turn(elastic, 100), -kr * elastic, 1e-9 * limit);
  EXPECT_NEAR(turn(-elastic, 100), 0.0, 1e-9 * limit);
  EXPECT_EQ(work, 0.0);
  const double big = 20.0 * limit / kr;
  EXPECT_NEAR(turn(big, 4000), -limit, 1e-9 * limit);
  EXPECT_NEAR(work / (limit * (big - limit / kr)), 1.0, 1e-9);
}

TEST(Rolling, ElasticBelowTheLimitPlasticBeyond) {
  const double fn = 2.0;
  RRLinearRolling::Params rr{0.0, 1.0, 1e6, 0.1, 1.0, 0.0};
  const double kr_rr = 1e6 * 2.5e-3 * 2.5e-3;
  check_elastic_plastic<RRLinearRolling>(rr, fn, 0.1 * 2.5e-3 * fn, kr_rr);
  IwashitaOdaRolling::Params io{0.0, true, 0.5, 1e-5, 0.0};
  check_elastic_plastic<IwashitaOdaRolling>(io, fn, 1e-5 * fn, 2.0 * 5e-3 * fn * 0.5);
  IwashitaOdaRolling::Params io_fixed{3.0, false, 0.5, 1e-5, 0.0};
  check_elastic_plastic<IwashitaOdaRolling>(io_fixed, fn, 1e-5 * fn, 3.0);
  RollingFrictionRolling::Params rf{0.0, 0.0, 0.0, 2.5, 0.0, 0.1};  // moment part only
  check_elastic_plastic<RollingFrictionRolling>(rf, fn, 0.1 * 5e-3 * fn, 2.5);
}

// The rolling spring is a rotational mode: for a two-disc contact whose
// rotational mode is the stiffest, the critical step is
// sqrt(I / (k_s r^2 + k_r)) (the lever of the stiffest contact a disc could
// make is its radius r; this one's is rho = r - overlap/2), and a very
// stiff rolling spring lowers it.
TEST(Rolling, RollingStiffnessEntersTheTimeStep) {
  const double r = 1e-3, ov = 1e-6, ks = 1e6, kr = 10.0;
  auto make = [&](auto params) {
    using Law = typename std::decay_t<decltype(params)>::LawType;
    auto w = std::make_unique<World>();
    DiscDef d;
    d.radius = r;
    d.position = Vec2(0, 0);
    w->add_disc(d);
    d.position = Vec2(2 * r - ov, 0);
    w->add_disc(d);
    w->set_law(params);
    (void)sizeof(Law);
    return w;
  };
  auto pl = base<LinearLaw>(1e6, ks, 0.5);
  auto pr = base<RRLinearLaw>(1e6, ks, 0.5);
  pr.rolling = {kr, 1.0, ks, 0.5, 1.0, 0.0};
  auto wl = make(LawTable<LinearLaw>(1, pl));
  auto wr = make(LawTable<RRLinearLaw>(1, pr));
  wl->step();
  wr->step();
  const double m = wl->bodies().mass[0], inertia = wl->bodies().inertia[0];
  const double trans = std::sqrt(m / 1e6);
  EXPECT_NEAR(wl->critical_dt(), std::min(trans, std::sqrt(inertia / (ks * r * r))), 1e-12 * trans);
  EXPECT_NEAR(wr->critical_dt(), std::min(trans, std::sqrt(inertia / (ks * r * r + kr))), 1e-12 * trans);
  EXPECT_LT(wr->critical_dt(), 0.5 * wl->critical_dt());
}

// A small packing with a rolling spring a thousand times the default
// (k_r = 1000 k_s R^2) runs stably at the estimated step (safety 1), while
// a fixed step taken from the estimate without the rolling spring is
// refused as above the critical step.
TEST(Rolling, VeryStiffRollingSpringStaysStableAtTheEstimatedStep) {
  auto build = [](double dt, double safety) {
    WorldSettings s;
    s.dt = dt;
    s.dt_safety = safety;
    s.local_damping = 0.1;
    auto w = std::make_unique<World>(s);
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        DiscDef d;
        d.radius = 1e-3 * (1.0 + 0.1 * ((i * 7 + j * 3) % 5) / 4.0);
        d.position = Vec2(i * 2.15e-3 + (j % 2) * 1.0e-3, j * 1.9e-3);
        d.velocity = Vec2(0.01 * ((i + j) % 3 - 1), -0.02);
        d.omega = 5.0 * ((i * j) % 3 - 1);
        w->add_disc(d);
      }
    w->add_wall({Vec2(-0.01, -1.2e-3), Vec2(0.03, -1.2e-3), Vec2(0, 0), 0});
    auto p = base<RRLinearLaw>(1e6, 1e6, 0.5);
    p.rolling = {0.0, 1000.0, 1e6, 0.5, 1.0, 0.0};
    w->set_law(LawTable<RRLinearLaw>(1, p));
    return w;
  };
  auto w = build(0.0, 1.0);
  w->run(1);
  const double estimated = w->critical_dt();
  EXPECT_NO_THROW(w->run(20000));
  EXPECT_LT(w->kinetic_energy(), 1e-3);
  // The step without the rolling spring's contribution: sqrt(m / k_n) is
  // about 40 times larger here; the engine refuses it.
  auto too_big = build(30.0 * estimated, 1.0);
  EXPECT_THROW(too_big->run(200), InstabilityError);
}
