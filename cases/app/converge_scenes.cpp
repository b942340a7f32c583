#include "cases/app/converge_scenes.h"

#include "analysis/convergence.h"
#include "cases/input/case_reader.h"
#include "core/world.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace sb::cases {

namespace {

LinearLaw::Params linear(double kn, double ks, double mu, double beta, bool no_tension) {
  LinearLaw::Params p;
  p.normal = {kn, beta, 0.0, no_tension};
  p.tangential = {ks, 0.0, 0.0, mu};
  return p;
}

// --- two discs meeting head on ----------------------------------------------
// Radius 1 mm, 2600 kg/m^3, k = 1e6 N/m, approach speed 2 v0 = 0.2 m/s. With
// m* = m/2 and c = 2 beta sqrt(k m*) (LinearNormal::damping) the overlap x
// obeys m* x'' + c x' + k x = 0 from x(0) = 0, x'(0) = 2 v0; tension is
// allowed (no_tension = false) so that the force is k x + c x' until x = 0
// again, at t_c = pi / w_d, w_d = w0 sqrt(1 - beta^2), w0 = sqrt(k/m*), and
// the relative velocity is then -e 2 v0 with e = exp(-beta pi / sqrt(1 - beta^2))
// (Schwager & Poschel 2007, as in tests/test_world.cpp).
constexpr double kImpactRadius = 1e-3;  // m
constexpr double kImpactK = 1e6;        // N/m
constexpr double kImpactV0 = 0.1;       // m/s, each disc

double impact_mass() {
  World w;
  DiscDef d;
  d.radius = kImpactRadius;
  w.add_disc(d);
  return w.bodies().mass[0];  // kg
}

double impact_contact_duration(double beta) {
  const double w0 = std::sqrt(kImpactK / (0.5 * impact_mass()));
  return kPi / (w0 * std::sqrt(1.0 - beta * beta));  // s
}

struct ImpactResult {
  double restitution = 0.0;  // -
  double duration = 0.0;     // s
};

// The discs start touching (overlap 0) and approaching, so the contact
// begins exactly at t = 0 and the constant velocities before it are the
// leapfrog's v(-dt/2) exactly; the end is where the gap crosses zero,
// interpolated linearly between steps (an O(dt^2) error, below the step's).
// A contact acts only at overlap > 0, so the first step (overlap exactly 0)
// has no force: nothing lost for the spring (k 0 = 0), one step of dashpot
// force c 2 v0 lost for the damped contact. This scene reproduces, digit for
// digit, a stand-alone leapfrog of m* x'' = -k x - c x' with the dashpot on
// the lagging velocity x'(t - dt/2) and the force on only while x > 0.
ImpactResult impact(double beta, double dt) {
  WorldSettings s;
  s.dt = dt;
  World w(s);
  DiscDef d;
  d.radius = kImpactRadius;
  d.position = Vec2(-kImpactRadius, 0.0);
  d.velocity = Vec2(kImpactV0, 0.0);
  w.add_disc(d);
  d.position = Vec2(kImpactRadius, 0.0);
  d.velocity = Vec2(-kImpactV0, 0.0);
  w.add_disc(d);
  w.set_law(LawTable<LinearLaw>(1, linear(kImpactK, 0.0, 0.0, beta, false)));
  auto gap = [&] { return (w.bodies().pos[1] - w.bodies().pos[0]).norm() - 2.0 * kImpactRadius; };
  double g_prev = 0.0, t_prev = 0.0, t_out = -1.0;
  const int max_steps = static_cast<int>(4.0 * impact_contact_duration(beta) / dt) + 10;
  for (int i = 0; i < max_steps && t_out < 0.0; ++i) {
    w.step();
    const double g = gap();
    if (i > 0 && g_prev < 0.0 && g >= 0.0) t_out = t_prev + (w.time() - t_prev) * (-g_prev) / (g - g_prev);
    g_prev = g;
    t_prev = w.time();
  }
  const double v_rel = w.bodies().vel[1].x() - w.bodies().vel[0].x();
  return {v_rel / (2.0 * kImpactV0), t_out};
}

SceneLadder two_disc_impact(const std::vector<int>& steps) {
  SceneLadder l;
  l.scene = "two_disc_impact";
  l.time_scale = "contact duration t_c of the undamped contact";
  l.time_scale_s = impact_contact_duration(0.0);
  l.quantities = {"restitution, beta 0", "duration, beta 0", "restitution, beta 0.3", "duration, beta 0.3"};
  l.expected = {
      "at most O(dt^2) for an arbitrary dt, varying with where the separation falls within a step; 3 on this "
      "ladder: dt = t_c / n puts the separation at the same phase of a step on "
      "every rung, and the velocity's error from that phase is O(dt^3)",
      "expected 2",
      "O(dt) with a coefficient that depends on where the separation falls within a step: the dashpot force, "
      "c v at zero overlap, is cut off at a step boundary (and the first step, at overlap 0, has none); the "
      "order between rungs means nothing",
      "expected 1: the dashpot acts on the leapfrog's lagging velocity v(t - dt/2), an O(dt) error of the "
      "force (the contact ends about 0.45 dt early)"};
  l.error.assign(4, {});
  for (int n : steps) {
    const double dt = l.time_scale_s / n;
    l.dt.push_back(dt);
    int q = 0;
    for (double beta : {0.0, 0.3}) {
      const ImpactResult r = impact(beta, dt);
      const double e = std::exp(-beta * kPi / std::sqrt(1.0 - beta * beta));
      l.error[q++].push_back(relative_error(r.restitution, e));
      l.error[q++].push_back(relative_error(r.duration, impact_contact_duration(beta)));
    }
  }
  return l;
}

// --- a disc rolling down a slope ---------------------------------------------
// Radius 5 mm, 2600 kg/m^3, on a flat wall along x with gravity g tilted by
// beta = 20 deg (g_x = g sin beta, g_y = -g cos beta); normal spring kn =
// 1e6 N/m at its resting overlap d = m g cos(beta) / kn (no normal motion);
// tangential spring ks = 1e6 N/m, undamped, friction 1 (the spring needs
// |F|/N = tan(beta)/3 = 0.12: no slip). The contact point is rho = r - d/2
// below the centre (core/contact_geometry.h), so the contact point slips at
// s' = x' + rho omega (omega CCW; rolling down +x turns clockwise) and the
// spring force along x, F = -ks s, gives
//   m x'' = m g_x + F,  I omega' = rho F  =>  s'' + kappa ks s = g_x,
//   kappa = 1/m + rho^2/I (1/m + 2/m for rho = r, I = m r^2/2),
// from rest: s = g_x (1 - cos W t) / W^2 with W^2 = kappa ks, and
//   x(t) = g_x t^2/2 (1 - 1/(m kappa)) + g_x (1 - cos W t) / (m kappa W^2),
//   v(t) = g_x t (1 - 1/(m kappa)) + g_x sin(W t) / (m kappa W),
//   omega(t) = -(rho ks / I) (g_x / W^2) (t - sin(W t) / W),
// the rolling disc's a = 2 g_x / 3 plus the spring's oscillation.
constexpr double kRollRadius = 5e-3;           // m
constexpr double kRollK = 1e6;                 // N/m, kn and ks
constexpr double kRollSlope = 20.0 * kPi / 180.0;  // rad
constexpr double kRollG = 9.81;                // m/s^2
// The run lasts 20 1/4 oscillations of the slip. Not a whole number: at
// W t = 2 pi k the oscillating part of x, (1 - cos W t), is at its minimum,
// where the leapfrog's O(dt^2) errors of its phase and amplitude both drop
// out to first order and x comes out O(dt^4) (measured: order 4.0), which
// says nothing about the integrator's order; a quarter period later
// sin W t = 1 and the phase error shows at its full O(dt^2).
constexpr int kRollPeriods = 20;               // whole oscillations of the slip...
constexpr int kRollQuarters = 1;               // ...and quarter oscillations more the run lasts

struct RollingModel {
  double m = 0.0, inertia = 0.0;  // kg, kg m^2 (the engine's own, from add_disc)
  double overlap = 0.0;           // m
  double rho = 0.0;               // m
  double kappa = 0.0;             // 1/kg
  double w = 0.0;                 // rad/s, W
  double gx = kRollG * std::sin(kRollSlope), gy = -kRollG * std::cos(kRollSlope);  // m/s^2
  double x(double t) const { return gx * t * t / 2 * (1 - 1 / (m * kappa)) + gx * (1 - std::cos(w * t)) / (m * kappa * w * w); }
  double v(double t) const { return gx * t * (1 - 1 / (m * kappa)) + gx * std::sin(w * t) / (m * kappa * w); }
  double omega(double t) const { return -(rho * kRollK / inertia) * (gx / (w * w)) * (t - std::sin(w * t) / w); }
  double period() const { return 2 * kPi / w; }  // s
};

RollingModel rolling_model() {
  World probe;
  DiscDef d;
  d.radius = kRollRadius;
  probe.add_disc(d);
  RollingModel mdl;
  mdl.m = probe.bodies().mass[0];
  mdl.inertia = 1.0 / probe.bodies().inv_inertia[0];
  mdl.overlap = -mdl.gy * mdl.m / kRollK;
  mdl.rho = kRollRadius - 0.5 * mdl.overlap;
  mdl.kappa = 1.0 / mdl.m + mdl.rho * mdl.rho / mdl.inertia;
  mdl.w = std::sqrt(mdl.kappa * kRollK);
  return mdl;
}

// Relative error of x after kRollPeriods + kRollQuarters / 4 oscillations. staggered: the
// initial velocities are the exact ones at -dt/2 (the leapfrog's own
// starting values); otherwise the disc is released at rest.
double rolling_error(const RollingModel& mdl, double dt, int steps, bool staggered) {
  WorldSettings s;
  s.dt = dt;
  s.gravity = Vec2(mdl.gx, mdl.gy);
  World w(s);
  DiscDef d;
  d.radius = kRollRadius;
  d.position = Vec2(0.0, kRollRadius - mdl.overlap);
  if (staggered) {
    d.velocity = Vec2(mdl.v(-0.5 * dt), 0.0);
    d.omega = mdl.omega(-0.5 * dt);
  }
  w.add_disc(d);
  w.add_wall({Vec2(-1.0, 0.0), Vec2(1.0, 0.0), Vec2(0.0, 0.0), 0});
  w.set_law(LawTable<LinearLaw>(1, linear(kRollK, kRollK, 1.0, 0.0, true)));
  for (int i = 0; i < steps; ++i) w.step();
  return relative_error(w.bodies().pos[0].x(), mdl.x(w.time()));
}

SceneLadder rolling_disc(const std::vector<int>& steps) {
  const RollingModel mdl = rolling_model();
  SceneLadder l;
  l.scene = "rolling_disc";
  l.time_scale = "period of the slip oscillation 2 pi / W";
  l.time_scale_s = mdl.period();
  l.quantities = {"x after 20.25 periods, from rest", "x after 20.25 periods, staggered start"};
  l.expected = {"expected 1: v = 0 taken as v(-dt/2) is an O(dt) error of the start, dt/t of x",
                "expected 2"};
  l.error.assign(2, {});
  for (int n : steps) {
    const double dt = l.time_scale_s / n;
    l.dt.push_back(dt);
    if (n % 4 != 0) throw CaseError("converge --scene rolling_disc: steps per period must be a multiple of 4, got " +
                                    std::to_string(n));
    const int run_steps = kRollPeriods * n + kRollQuarters * n / 4;
    l.error[0].push_back(rolling_error(mdl, dt, run_steps, false));
    l.error[1].push_back(rolling_error(mdl, dt, run_steps, true));
  }
  return l;
}

}  // namespace

std::vector<std::string> scene_names() { return {"two_disc_impact", "rolling_disc"}; }

SceneLadder run_scene_ladder(const std::string& scene, const std::vector<int>& steps) {
  SceneLadder l;
  if (scene == "two_disc_impact")
    l = two_disc_impact(steps);
  else if (scene == "rolling_disc")
    l = rolling_disc(steps);
  else
    throw CaseError("converge --scene " + scene + ": unknown scene (two_disc_impact, rolling_disc)");
  l.order.assign(l.error.size(), {});
  for (std::size_t q = 0; q < l.error.size(); ++q)
    for (std::size_t i = 0; i < l.dt.size(); ++i)
      l.order[q].push_back(i == 0 ? std::nan("") : observed_order(l.error[q][i - 1], l.dt[i - 1], l.error[q][i], l.dt[i]));
  return l;
}

std::string scene_table(const SceneLadder& l) {
  std::string s = l.scene + ": dt = T / n, T = " + l.time_scale + " = ";
  char b[160];
  std::snprintf(b, sizeof b, "%.4g s\n", l.time_scale_s);
  s += b;
  for (std::size_t q = 0; q < l.quantities.size(); ++q) {
    s += "  " + l.quantities[q] + "\n";
    if (q < l.expected.size()) s += "  (" + l.expected[q] + ")\n";
    std::snprintf(b, sizeof b, "    %6s %12s %12s %8s\n", "n", "dt_s", "rel_error", "order");
    s += b;
    for (std::size_t i = 0; i < l.dt.size(); ++i) {
      std::snprintf(b, sizeof b, "    %6.0f %12.4g %12.4g %8.3f\n", l.time_scale_s / l.dt[i], l.dt[i], l.error[q][i],
                    l.order[q][i]);
      s += b;
    }
  }
  return s;
}

}  // namespace sb::cases
