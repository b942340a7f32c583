// The integrate phase: local damping, the leapfrog update of every body
// (one range, or threaded, the contact pass's ranges) and of its shapes' places, the
// walls' kinematic motion, and the integrator's share of the energy
// bookkeeping.
#include "core/threads.h"
#include "core/world.h"

#include <algorithm>
#include <cmath>

namespace sb {

void World::integrate(const StepContext& ctx) {
  // Eight instantiations (local damping, energy, raised inertia); one a step.
  auto run = [&]<bool kRaised>() {
    if (ctx.track_work)
      ctx.damp ? integrate_bodies<true, true, kRaised>() : integrate_bodies<false, true, kRaised>();
    else
      ctx.damp ? integrate_bodies<true, false, kRaised>() : integrate_bodies<false, false, kRaised>();
  };
  if (inertia_raised_)
    run.template operator()<true>();
  else
    run.template operator()<false>();
  for (std::size_t w = 0; w < walls_.p0.size(); ++w) {
    walls_.p0[w] += walls_.vel[w] * dt_;
    walls_.p1[w] += walls_.vel[w] * dt_;
  }
}

// Leapfrog: v(t + dt/2) = v(t - dt/2) + F(t)/m dt, x(t + dt) = x(t) + v(t + dt/2) dt,
// for each free degree of freedom; a fixed one keeps its prescribed velocity.
// Local non-viscous damping (PFC2D): each free DOF's force gets
// -alpha*|F|*sign(v). With kRaised, a body's mass and inertia are divided
// by its factors (raise_damped_inertia, world_time_step.cpp): the
// integrator and its kinetic energy use the raised values, forces and
// gravity's work the body's own.
template <bool kDamp, bool kWork, bool kRaised>
void World::integrate_range(std::size_t i0, std::size_t i1, PrevForces* prev, IntegratePartial& part) {
  const double dt = dt_;
  const double alpha = settings_.local_damping;
  double finite_sum = 0.0;  // NaN or inf anywhere makes it non-finite
  double worst_move = 0.0;  // max of (|v| dt / r)^2
  auto sgn = [](double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); };
  // Energy bookkeeping (StepWork): trapezoidal work over [x_{n-1}, x_n],
  // whose displacement is v0 * prev_dt (v0 = v_{n-1/2}, before the update).
  double kinetic = 0.0, damp_work = 0.0, body_work = 0.0, boundary = 0.0;
  const bool have_loads = static_cast<bool>(load_hook_);
  const Vec2 g = settings_.gravity;
  const bool first = work_.first();
  const double prev_dt = work_.prev_dt();
  (void)prev;
  (void)prev_dt;
  // The state of a body is held in locals and written back once: a packed
  // reload of components just stored one by one stalls on store forwarding
  // (it cost a third of this loop).
  for (std::size_t i = i0; i < i1; ++i) {
    const std::uint8_t fixed = bodies_.fixed[i];
    double vx = bodies_.vel[i].x(), vy = bodies_.vel[i].y(), w = bodies_.omega[i];
    double fx = bodies_.force[i].x(), fy = bodies_.force[i].y(), m = bodies_.moment[i];
    if constexpr (kDamp) {
      fx -= alpha * std::fabs(fx) * sgn(vx);
      fy -= alpha * std::fabs(fy) * sgn(vy);
      m -= alpha * std::fabs(m) * sgn(w);
    }
    const double vx0 = vx, vy0 = vy, w0 = w;
    double inv_m = bodies_.inv_mass[i], inv_i = bodies_.inv_inertia[i];
    if constexpr (kRaised) {
      inv_m *= inv_mass_factor_[i];
      inv_i *= inv_inertia_factor_[i];
    }
    if (fixed == kDofNone) [[likely]] {
      const double k = inv_m * dt;
      vx += fx * k;
      vy += fy * k;
      w += m * inv_i * dt;
      worst_move = std::max(worst_move, (vx * vx + vy * vy) * bodies_.inv_radius2[i]);
    } else {
      if (!(fixed & kDofX)) vx += fx * inv_m * dt;
      if (!(fixed & kDofY)) vy += fy * inv_m * dt;
      if (!(fixed & kDofRot)) w += m * inv_i * dt;
    }
    if constexpr (kWork) {
      const Vec2 v0(vx0, vy0), v(vx, vy), f(fx, fy);
      // Per DOF masks: 1 where free, 0 where fixed (prescribed velocity).
      const Vec2 free((fixed & kDofX) ? 0.0 : 1.0, (fixed & kDofY) ? 0.0 : 1.0);
      const double free_r = (fixed & kDofRot) ? 0.0 : 1.0;
      const Vec2 fixed_xy = Vec2(1.0, 1.0) - free;
      const double mass = bodies_.mass[i];
      double mass_int = mass, inertia_int = bodies_.inertia[i];  // what the integrator moves
      if constexpr (kRaised) {
        mass_int /= inv_mass_factor_[i];
        inertia_int /= inv_inertia_factor_[i];
      }
      kinetic += 0.5 * (mass_int * free.cwiseProduct(v0).dot(v) + free_r * inertia_int * w0 * w);
      PrevForces& pf = prev[i];
      __builtin_prefetch(&prev[std::min(i + 8, i1 - 1)], 1);  // out of cache after the contact pass
      const Vec2 fd = f - bodies_.force[i];
      const double md = m - bodies_.moment[i];
      const Vec2 fe = have_loads ? loads_.force[i] : Vec2(0.0, 0.0);
      const double me = have_loads ? loads_.moment[i] : 0.0;
      // Contact force on a kinematic DOF (the reaction it pushes back with).
      const Vec2 fr = (bodies_.force[i] - fe - mass * g).cwiseProduct(fixed_xy);
      const double mr = (1.0 - free_r) * (bodies_.moment[i] - me);
      if (!first) {
        const Vec2 dx = v0 * prev_dt;
        const double dth = w0 * prev_dt;
        damp_work -= (0.5 * (pf.damp + fd)).cwiseProduct(free).dot(dx) + 0.5 * (pf.damp_m + md) * free_r * dth;
        body_work += mass * g.cwiseProduct(free).dot(dx);
        boundary += (0.5 * (pf.ext + fe)).cwiseProduct(free).dot(dx) + 0.5 * (pf.ext_m + me) * free_r * dth;
        boundary -= (0.5 * (pf.reaction + fr)).dot(dx) + 0.5 * (pf.reaction_m + mr) * dth;
      }
      pf = {fd, fe, fr, md, me, mr};
    }
    (void)vx0;
    (void)vy0;
    (void)w0;
    const double px = bodies_.pos[i].x() + vx * dt, py = bodies_.pos[i].y() + vy * dt;
    const double th = bodies_.angle[i] + w * dt;
    bodies_.vel[i] = Vec2(vx, vy);
    bodies_.omega[i] = w;
    bodies_.pos[i] = Vec2(px, py);
    bodies_.angle[i] = th;
    finite_sum += px + py + th + vx + vy + w;
  }
  part = {finite_sum, worst_move, {kinetic, damp_work, body_work, boundary}};
}

// Bodies in one range, or in the ranges of body_ranges (each on the
// thread that summed its forces in the contact pass); the partial sums are
// kept per range and combined in range order, whichever thread ran one.
template <bool kDamp, bool kWork, bool kRaised>
void World::integrate_bodies() {
  const double dt = dt_;
  const std::size_t n = bodies_.pos.size();
  PrevForces* prev = nullptr;
  if constexpr (kWork) prev = work_.prev_forces(n);
  const int nt = threads_for(n);
  IntegratePartial total;
  // Each range's shapes follow their bodies in the same loop (on the
  // thread that just moved them, in one parallel region: a region's start
  // and end cost ~3 us on this two-core machine, a tenth of the threaded
  // integration).
  if (nt <= 1) {
    integrate_range<kDamp, kWork, kRaised>(0, n, prev, total);
    update_shapes(0, n);
  } else {
    const std::vector<BodyRange>& ranges = body_ranges(static_cast<std::size_t>(nt));
    integrate_parts_.assign(ranges.size(), IntegratePartial{});  // storage reused after the first step
#pragma omp parallel num_threads(nt)
    {
      const std::size_t t = thread_index();
      for (std::size_t i = 0; i < ranges.size(); ++i) {
        if (ranges[i].thread != t) continue;
        integrate_range<kDamp, kWork, kRaised>(ranges[i].lo, ranges[i].hi, prev, integrate_parts_[i]);
        update_shapes(ranges[i].lo, ranges[i].hi);
      }
    }
    for (const IntegratePartial& p : integrate_parts_) {
      total.finite_sum += p.finite_sum;
      total.worst_move = std::max(total.worst_move, p.worst_move);
      total.work.kinetic += p.work.kinetic;
      total.work.damp += p.work.damp;
      total.work.body += p.work.body;
      total.work.boundary += p.work.boundary;
    }
  }
  if constexpr (kWork) work_.add_integration(total.work);
  if (!std::isfinite(total.finite_sum)) [[unlikely]]
    fail_non_finite();
  const double limit = settings_.max_move_ratio / dt;
  if (total.worst_move > limit * limit) [[unlikely]]
    fail_too_fast(limit);
}

}  // namespace sb
