// World::step(): the phases in their order and the step's context, the
// apply_loads phase, the observation queries and the failures.
#include "core/contact_geometry.h"
#include "core/world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

namespace sb {

namespace {

using Clock = std::chrono::steady_clock;

std::string fmt_vec(const Vec2& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ")";
  return s.str();
}

// Adds the seconds since `start` to `slot` when it goes out of scope.
struct PhaseTimer {
  double& slot;
  Clock::time_point start = Clock::now();
  ~PhaseTimer() { slot += std::chrono::duration<double>(Clock::now() - start).count(); }
};

}  // namespace

void World::apply_loads() {
  const Vec2 g = settings_.gravity;
  if (!g.isZero())
    for (std::size_t i = 0; i < bodies_.pos.size(); ++i) bodies_.force[i] += bodies_.mass[i] * g;
  if (!load_hook_) return;
  const std::size_t n = bodies_.pos.size();
  loads_.force.assign(n, Vec2(0.0, 0.0));
  loads_.moment.assign(n, 0.0);
  load_hook_(*this);
  for (std::size_t i = 0; i < n; ++i) {
    bodies_.force[i] += loads_.force[i];
    bodies_.moment[i] += loads_.moment[i];
  }
}

// The step as the list of its phases (world.h gives each one's job). Every
// phase is timed into the StepProfile field of its name.
void World::step() {
  if (!initialized_) {
    PhaseTimer t{profile_.initialize};
    initialize();
  }
  if (shapes_dirty_) {
    PhaseTimer t{profile_.update_shapes};
    update_shapes();
    shapes_dirty_ = false;
  }
  const StepContext ctx = begin_step();
  {
    PhaseTimer t{profile_.update_broadphase};
    update_broadphase();
  }
  {
    PhaseTimer t{profile_.contact_forces};
    contact_forces(ctx);
  }
  if (!bonds_.a.empty()) {
    PhaseTimer t{profile_.bond_forces};
    bond_forces(ctx);
  }
  {
    PhaseTimer t{profile_.apply_loads};
    apply_loads();
  }
  if (ctx.implicit) {
    PhaseTimer t{profile_.implicit_dashpots};
    implicit_dashpots(ctx);
  }
  if (ctx.track_work) {
    PhaseTimer t{profile_.wall_work};
    work_.wall_work(walls_);
  }
  {
    PhaseTimer t{profile_.integrate};
    integrate(ctx);  // and the shapes' places (update_shapes of each range)
  }
  if (ctx.track_work) {
    PhaseTimer t{profile_.observe};
    if (dissipation_observer_) dissipation_observer_(dissipation_);
    work_.end_step(dt_, step_);
  }
  ++step_;
  time_ += dt_;
  if (controller_) {
    PhaseTimer t{profile_.boundary_control};
    controller_(*this);
  }
  ++profile_.steps;
  if (step_ % settings_.dt_interval == 0) {
    PhaseTimer t{profile_.check_time_step};
    check_time_step();
  }
}

// The requests made since the last step become this step's context; the
// energy bookkeeping opens the step's StepWork. A request made from inside
// the step (by the load hook, say) is served at the next step: the whole
// step runs with one context (before the context, track_work(true) from
// the load hook gave a step whose contacts went untracked but whose
// integration was tracked; the cases make their requests between steps or
// from the controller, which runs after the tracked phases).
World::StepContext World::begin_step() {
  StepContext ctx;
  ctx.record = record_next_;
  record_next_ = false;
  ctx.track_work = work_.on();
  ctx.elastic_now = ctx.track_work && work_.begin_step();
  ctx.dissipation = ctx.track_work && static_cast<bool>(dissipation_observer_);
  ctx.damp = settings_.local_damping > 0.0;
  ctx.implicit = settings_.implicit_dashpots &&
                 std::visit([](const auto& table) { return std::decay_t<decltype(table)>::LawType::kHasMomentDashpot; }, law_);
  return ctx;
}

// --- observation -----------------------------------------------------------

double World::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < bodies_.pos.size(); ++i)
    e += 0.5 * (bodies_.mass[i] * bodies_.vel[i].squaredNorm() + bodies_.inertia[i] * bodies_.omega[i] * bodies_.omega[i]);
  return e;
}

// Touching pairs by the contact loop's own test (contact_geometry.h).
World::ContactCounts World::count_contacts() const {
  ContactCounts c;
  for (const Pair& p : pp_) {
    const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
    const double rs = shapes_.radius[a] + shapes_.radius[b];
    if (!separated((shapes_.world_pos[b] - shapes_.world_pos[a]).squaredNorm(), rs)) ++c.particle_particle;
  }
  for (const Pair& p : pw_) {
    const auto w = static_cast<std::size_t>(p.a), s = static_cast<std::size_t>(p.b);
    const Vec2 q = closest_point_on_segment(walls_.p0[w], walls_.p1[w], shapes_.world_pos[s]);
    if (!separated((shapes_.world_pos[s] - q).squaredNorm(), shapes_.radius[s])) ++c.particle_wall;
  }
  return c;
}

// --- failures ------------------------------------------------------------

void World::fail_overlap(Index a, Index b, double overlap, double r) const {
  std::ostringstream s;
  s << "step " << step_ << ": contact between " << (a < 0 ? "wall " + std::to_string(-a - 1) : "shape " + std::to_string(a))
    << " and shape " << b << " overlaps by " << overlap << " m, " << overlap / r
    << " of the smaller radius (limit " << settings_.max_overlap_ratio
    << ") at dt = " << dt_ << " s (critical step estimate " << dt_crit_
    << " s); likely cause: too soft a contact for the load, a wall moving too fast, or too large a time step";
  throw InstabilityError(s.str());
}

// The first body whose state is not finite (integrate found the sum of
// all coordinates and velocities non-finite).
void World::fail_non_finite() const {
  const std::size_t n = bodies_.pos.size();
  std::size_t bad = 0;
  while (bad < n && std::isfinite(bodies_.pos[bad].x() + bodies_.pos[bad].y() + bodies_.angle[bad] +
                                  bodies_.vel[bad].x() + bodies_.vel[bad].y() + bodies_.omega[bad]))
    ++bad;
  std::ostringstream s;
  s << "step " << step_ << ": body " << bad << " has a non-finite state (position " << fmt_vec(bodies_.pos[bad])
    << ", velocity " << fmt_vec(bodies_.vel[bad]) << "); likely cause: the time step " << dt_
    << " s is too large for the stiffness, or a parameter is NaN";
  throw InstabilityError(s.str());
}

// The first free body moving more than max_move_ratio of its radius in one
// step (limit: max_move_ratio / dt, in 1/s).
void World::fail_too_fast(double limit) const {
  const std::size_t n = bodies_.pos.size();
  const double dt = dt_;
  std::size_t fast = 0;
  while (fast < n && !(bodies_.fixed[fast] == kDofNone &&
                       bodies_.vel[fast].squaredNorm() * bodies_.inv_radius2[fast] > limit * limit))
    ++fast;
  std::ostringstream s;
  s << "step " << step_ << ": body " << fast << " moves " << bodies_.vel[fast].norm() * dt
    << " m in one step, more than " << settings_.max_move_ratio
    << " of its radius; likely cause: an instability (time step too large for the stiffness) or an impact far "
       "faster than the case intends";
  throw InstabilityError(s.str());
}

}  // namespace sb
