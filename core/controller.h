// Boundary controllers (the boundary_control phase of World::step()) and
// the servo law they share.
//
// A controller is a function the case installs (servo platens, strain-rate
// platens, membrane ends); it runs once per step after integrate, reads the
// wall forces of the step and sets wall velocities. One call per step, never
// per contact, so a std::function costs nothing measurable.
#pragma once

#include <algorithm>
#include <cmath>

namespace sb {

// Servo velocity (PFC2D's servo, Itasca): move at G*(target - measured)
// along the compressing direction, capped at max_speed.
//   G = relax * L*t / (k_n * N_c * dt)
// is the velocity that would close a fraction `relax` of the stress error in
// one step if the wall pressed on N_c contacts of stiffness k_n over a
// length L (stiffness of the wall, k_n*N_c/(L*t), Pa per m). relax in (0, 1].
//
// A proportional servo following a boundary that must keep moving (the
// side walls of a drained test while the specimen dilates) lags by the
// error whose correction is that speed: v k dt / relax. 002's drained runs
// drifted so from 100 to 146 kPa of lateral stress over 40% axial strain.
// velocity() with an `integral` adds the integral of the proportional
// velocity, a fraction kIntegralShare of it per step, which removes the lag:
// on a plant stress = k (x - x0(t)) the error obeys
//   e' = (1 - relax) e - u,  u' = u + kIntegralShare relax e
// (u the integral's share of the correction), whose two poles are real and
// inside the unit circle for kIntegralShare <= relax / 4 (0.0125 at the
// biaxial runs' relax 0.05): no overshoot; at relax 0.05 they are 0.964
// and 0.986, so the lag decays with a time constant of ~70 steps.
struct ServoLaw {
  static constexpr double kIntegralShare = 0.01;  // -, of the proportional velocity, added to the integral per step
  double relax = 0.5;       // fraction of the error corrected per step
  double max_speed = 0.0;   // m/s, > 0

  // stress_error = target - measured (Pa); wall_stiffness = sum k_n of its
  // contacts / (L t) (Pa/m). Returns the velocity along the compressing
  // direction (m/s).
  // With `integral` (m/s, the wall's own, kept between steps) the integral
  // part is added; it only integrates while the wall touches something and
  // the proportional part is not saturated (no wind-up while a wall
  // travels to the specimen), and it is held within max_speed.
  double velocity(double stress_error, double wall_stiffness, double dt, double* integral = nullptr) const {
    // A wall touching nothing has no stiffness: the floor keeps the gain
    // finite (huge), so the velocity saturates at max_speed towards the
    // specimen instead of becoming inf or NaN.
    constexpr double kStiffnessFloor = 1e-300;  // Pa/m
    const double k = std::max(wall_stiffness, kStiffnessFloor);
    const double v = relax * stress_error / (k * dt);
    if (integral == nullptr) return std::clamp(v, -max_speed, max_speed);
    if (wall_stiffness > 0.0 && std::fabs(v) < max_speed)
      *integral = std::clamp(*integral + kIntegralShare * v, -max_speed, max_speed);
    return std::clamp(v + *integral, -max_speed, max_speed);
  }
};

}  // namespace sb
