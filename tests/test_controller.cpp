// The servo law of the boundary controllers (core/controller.h): its clamp,
// and the fraction of a stress error it closes in one step on a wall whose
// stiffness is known by hand.
#include "core/controller.h"
#include "core/world.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sb;

TEST(Servo, VelocityIsCappedAtMaxSpeedBothWays) {
  const ServoLaw servo{0.5, 2e-3};  // -, m/s
  const double k = 1e9, dt = 1e-6;  // Pa/m, s
  // Uncapped: relax * error / (k dt).
  EXPECT_DOUBLE_EQ(servo.velocity(1.0, k, dt), 0.5 * 1.0 / (k * dt));
  EXPECT_DOUBLE_EQ(servo.velocity(1e9, k, dt), 2e-3);
  EXPECT_DOUBLE_EQ(servo.velocity(-1e9, k, dt), -2e-3);
  // A wall touching nothing (stiffness 0) moves at the cap, towards the target.
  EXPECT_DOUBLE_EQ(servo.velocity(10.0, 0.0, dt), 2e-3);
  EXPECT_DOUBLE_EQ(servo.velocity(-10.0, 0.0, dt), -2e-3);
}

// A top wall of length L pressing on N fixed discs of a linear law (k_n,
// no damping, frictionless), each overlapped by delta: its stiffness is
// N k_n / (L t) (Pa/m) and its stress N k_n delta / (L t). After the servo
// velocity has acted for one step the stress has moved by relax times the
// error, as the law promises.
TEST(Servo, ClosesTheStatedFractionOfTheStressErrorOnAKnownStiffness) {
  WorldSettings s;
  s.thickness = 0.5;  // m
  s.local_damping = 0.0;
  World w(s);
  const double r = 1e-3, kn = 1e6, delta = 1e-6;  // m, N/m, m
  const int n = 3;
  for (int i = 0; i < n; ++i) {
    DiscDef d;
    d.position = Vec2(3.0 * r * i, 0.0);
    d.radius = r;
    d.fixed = kDofAll;  // at rest whatever the wall does
    w.add_disc(d);
  }
  const double L = 12.0 * r;
  const Index top = w.add_wall({Vec2(-2.0 * r, r - delta), Vec2(-2.0 * r + L, r - delta), Vec2(0.0, 0.0), 0});
  LinearLaw::Params p;
  p.normal = {kn, 0.0, 0.0, true};
  p.tangential = {kn, 0.0, 0.0, 0.0};
  w.set_law(LawTable<LinearLaw>(1, p));
  w.step();  // the wall at rest: forces and stiffness of the overlap delta
  const auto i = static_cast<std::size_t>(top);
  const double area = L * s.thickness;  // m^2
  ASSERT_NEAR(w.walls().stiffness[i], n * kn, 1e-9 * kn);
  const double stress0 = w.walls().force[i].y() / area;  // Pa, the grains push the wall up
  ASSERT_NEAR(stress0, n * kn * delta / area, 1e-9 * stress0);

  const double target = 3.0 * stress0;  // Pa
  const ServoLaw servo{0.3, 1.0};       // relax 0.3; the cap far away
  const double v = servo.velocity(target - stress0, n * kn / area, w.dt());
  w.walls().vel[i] = Vec2(0.0, -v);  // inward: down
  w.step();                           // the wall moves by v dt (forces of this step at the old place)
  w.walls().vel[i] = Vec2(0.0, 0.0);
  w.step();  // forces at the new place
  const double stress1 = w.walls().force[i].y() / area;
  EXPECT_NEAR((stress1 - stress0) / (target - stress0), 0.3, 1e-9);
}

// A wall pressing on a plant stress = k (x - x0(t)) whose free end x0
// recedes at a constant speed u (a specimen dilating under a drained side
// wall), by hand, one step at a time. The proportional servo settles with
// the lag its law predicts, e = u k dt / relax; with the integral part the
// error goes to zero, without overshooting the target on the way.
TEST(Servo, TheIntegralPartRemovesTheLagOfAMovingBoundary) {
  const double k = 3.5e11, dt = 5e-8, u = 0.08, target = 1e5;  // Pa/m, s, m/s, Pa
  const ServoLaw servo{0.05, 1.0};                               // the biaxial runs' relax; the cap far away
  auto settle = [&](bool with_integral, double* max_stress) {
    double x = target / k, x0 = 0.0, integral = 0.0;  // m, m, m/s: at the target, at rest
    *max_stress = 0.0;
    double e = 0.0;
    for (int n = 0; n < 5000; ++n) {
      const double stress = k * (x - x0);
      *max_stress = std::max(*max_stress, stress);
      e = target - stress;
      x += servo.velocity(e, k, dt, with_integral ? &integral : nullptr) * dt;
      x0 -= u * dt;
    }
    return e;
  };
  double peak = 0.0;
  const double lag = settle(false, &peak);
  EXPECT_NEAR(lag, -u * k * dt / 0.05, 1e-6 * u * k * dt / 0.05);  // the stress stays above the target
  const double rest = settle(true, &peak);
  EXPECT_LT(std::fabs(rest), 1e-6 * std::fabs(lag));
  EXPECT_LE(peak, target - lag + 1e-6 * target);  // never beyond the proportional servo's lag
}
