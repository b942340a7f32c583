// The integrator's observed order on scenes with a closed-form solution of
// the discrete-element model itself (not of rigid grains), so that the
// error left is the time step's alone: `shearband converge --scene <name>`
// and tests/test_converge.cpp.
//
//   two_disc_impact  two equal discs meet head on, linear spring-dashpot
//                    with tension allowed: the overlap is a damped
//                    oscillator (tests/test_world.cpp
//                    TwoDiscImpactMatchesLinearSpringDashpot); errors of the
//                    restitution coefficient and the contact duration, for
//                    an undamped and a damped (beta = 0.3) contact
//   rolling_disc     a disc rolls without slipping down a slope (gravity
//                    tilted, a flat wall) on a linear tangential spring
//                    (tests/test_rolling.cpp's disc_on_floor): the slip is
//                    an undamped oscillator and the centre's position has a
//                    closed form; its error after 20 1/4 oscillations,
//                    released from rest (v = 0 taken as v(-dt/2), as every
//                    case starts: order 1) and started at the exact
//                    v(-dt/2) (order 2)
//
// Expected orders, and why two of the impact's are not 2, are printed with
// the table (SceneLadder::expected): the undamped restitution is order 3 on
// a ladder of dt = t_c / n; the damped contact is first order, because the
// dashpot acts on the leapfrog's lagging velocity v(t - dt/2).
//
// The observed order between consecutive steps is
// p = log(e1/e2) / log(dt1/dt2) (analysis/convergence.h).
#pragma once

#include <string>
#include <vector>

namespace sb::cases {

struct SceneLadder {
  std::string scene;
  std::string time_scale;               // what dt is a fraction of, e.g. "contact duration t_c"
  double time_scale_s = 0.0;            // s
  std::vector<double> dt;               // s, the ladder, largest first
  std::vector<std::string> quantities;  // one name per error column
  std::vector<std::string> expected;    // one per quantity: the order expected and why
  std::vector<std::vector<double>> error;  // [quantity][dt], dimensionless (relative)
  std::vector<std::vector<double>> order;  // [quantity][dt]: order between dt[i-1] and dt[i]; NaN at i = 0
};

// The scenes `--scene` accepts.
std::vector<std::string> scene_names();

// Run a scene at dt = time_scale / n for each n of steps_per_scale
// (increasing: the step halves from one to the next in the default ladder).
// CaseError on an unknown scene.
SceneLadder run_scene_ladder(const std::string& scene, const std::vector<int>& steps_per_scale = {16, 32, 64, 128, 256, 512});

// The table `shearband converge --scene` prints.
std::string scene_table(const SceneLadder& l);

}  // namespace sb::cases
