// The implicit_dashpots phase (WorldSettings::implicit_dashpots): the
// rolling moment's absolute dashpots (003 Eq. 1's c_theta, Table 2; 001
// Eq. 4's C_r) integrated with the rotation rates the step produces
// instead of the lagging ones, so that a dashpot stiffer than the step
// allows stays stable at the springs' step (issue 14, deliverable 2).
//
// Why a linear solve and not a per-body trick. 003's c_theta = 1 N m s/rad
// on 5 mm discs (I = 2.6e-6 kg m^2) gives C dt / I ~ 20 per disc at the
// springs' step; the explicit step is stable only below ~I / C
// (world_time_step.cpp, "Dashpots"). Raising the inertia of those discs
// (density scaling, scale_damped_inertia) or treating each body's own
// share of its dashpots implicitly with its neighbours' rates lagging (a
// Jacobi split, which is density scaling with m + C dt) both slow every
// rotation of the disc, also the ones the dashpots do not resist: the
// dashpot acts on w_B - w_A only, and a region turning as one (the mode
// the tangential springs and the contact moments drive) is not damped by it
// at all. (On 003's no-rolling lattice raised inertia still peaks within
// 0.4% of the explicit step's q, and costs less; README.md "Dashpots and
// the time step".) Here the dashpot moments are solved for together: with
// leapfrog's
//   I_i (w_i' - w_i) / dt = tau_i + sum over i's rows of (+-) dash,
//   dash = -c (w_B' - w_A')   (the moment on B, -dash on A)
// (tau_i: every other moment of the step, springs, contact forces, loads),
// the new rates w' solve the symmetric positive definite system
//   (I / dt + L) w' = I w / dt + tau,   L = sum c (e_B - e_A)(e_B - e_A)^T,
// a weighted graph Laplacian plus I / dt on the diagonal. That is backward
// Euler for the dashpot alone: unconditionally stable, and a steady
// relative rotation meets the resistance c w exactly (at any step), which
// is what a quasi-static test asks of a viscous moment. Conjugate gradients
// with a diagonal preconditioner solve it; the condition number is about
// 1 + 2 z C dt / I (z contacts a disc), ~10^2 for 003, so some tens of
// iterations, each one pass over the rows. The first guess is the rates
// without the dashpots (the step's explicit prediction): a region turning
// as one starts, and stays, exact.
//
// The cap (003 Eq. 1: |k theta + c dtheta/dt| <= mu_theta r f_n; core/
// contact_law.h capped_spring): the rest of the moment, m_spring, is
// already applied; a row whose solved total m_spring + dash exceeds the
// limit is held at it (dash = +-limit - m_spring, a known moment) and the
// system is solved again without it, at most kMaxCapPasses times.
//
// What it leaves out: local damping (PFC's, on the total moment) acts after
// this phase on the moments it produced, so with local damping on, the
// rates are not exactly the solved ones (003's cases use none while
// shearing); the translational and tangential dashpots stay explicit (they
// are damping ratios below 1 in the seeds' laws, which the springs' step
// carries); the rolling friction force's c_r (003 Table 2, on v_r) stays
// explicit too: on 5 mm discs it is c_r rho^2 / 4 ~ 6e-6 N m s/rad, five
// orders below c_theta.
//
// Energy: the dashpot's moment dash acts at step n with the new rate; the
// leapfrog's kinetic energy (1/2 I w(t - dt/2) w(t + dt/2)) changes by the
// work of a step-n moment over the mean of the two rates, so that is what
// is booked as D_visc: -dash (w_old + w_new) / 2 dt.
#include "core/world.h"

#include <algorithm>
#include <cmath>

namespace sb {

namespace {

// The solve stops when the largest residual has fallen by this factor
// from the prediction's, or after kMaxIterations. 003's no-rolling lattice
// peaks at the same q to 9 digits at 1e-6 and 1e-8 (37 and 51 iterations a
// step).
constexpr double kRelativeResidual = 1e-6;  // -
constexpr int kMaxIterations = 1000;
// Solves per step for rows reaching the cap (each one holds more rows at
// it; the rows a last solve finds beyond the cap are held without another).
// 003's no-rolling lattice needs 1.6 a step on average, 0.7% of its rows
// held (summary.json implicit_dashpots).
constexpr int kMaxCapPasses = 4;

}  // namespace

void World::implicit_dashpots(const StepContext& ctx) {
  if (rows_.empty()) return;
  const std::size_t nb = bodies_.pos.size();
  const std::size_t n = nb + 1;  // the last slot stands for the walls: rate 0, not solved for
  const double dt = dt_;
  DashpotSolve& s = dash_;
  s.free.resize(n);
  s.x.resize(n);
  s.rhs.resize(n);
  s.inertia_dt.resize(n);
  for (std::size_t i = 0; i < nb; ++i) {
    s.free[i] = (bodies_.fixed[i] & kDofRot) ? 0.0 : 1.0;
    // The body's own inertia: none is raised (the World refuses
    // scale_damped_inertia with implicit dashpots).
    const double inv_i = bodies_.inv_inertia[i];  // 1/(kg m^2)
    s.inertia_dt[i] = s.free[i] / (inv_i * dt);
    // A fixed rotation keeps its prescribed rate; a free one starts from
    // the step without the dashpots: I w' / dt = I w / dt + tau.
    s.x[i] = bodies_.omega[i] + s.free[i] * dt * bodies_.moment[i] * inv_i;
    s.rhs[i] = s.inertia_dt[i] * s.x[i];
  }
  s.free[nb] = s.x[nb] = s.rhs[nb] = s.inertia_dt[nb] = 0.0;
  const std::size_t nr = rows_.size();
  s.ra.resize(nr);
  s.rb.resize(nr);
  s.rc.resize(nr);
  for (std::size_t k = 0; k < nr; ++k) {
    DashpotRow& row = rows_[k];
    row.dash = 0.0;
    s.ra[k] = row.a >= 0 ? row.a : static_cast<Index>(nb);
    s.rb[k] = row.b;
    s.rc[k] = row.c;  // > 0 (only such rows are made); 0 once held at the cap
  }
  auto rate = [&](std::size_t k) {
    return s.x[static_cast<std::size_t>(s.rb[k])] - s.x[static_cast<std::size_t>(s.ra[k])];
  };
  for (int pass = 0; pass < kMaxCapPasses; ++pass) {
    profile_.dashpot_iterations += solve_dashpots();
    ++profile_.dashpot_passes;
    bool held = false;
    for (std::size_t k = 0; k < nr; ++k) {
      DashpotRow& row = rows_[k];
      if (s.rc[k] == 0.0) continue;  // held
      const double dash = -row.c * rate(k);
      const double total = row.m_spring + dash;
      if (std::fabs(total) > row.limit) {
        // Held at the cap from here on: a known moment, out of the system.
        row.dash = std::clamp(total, -row.limit, row.limit) - row.m_spring;
        s.rc[k] = 0.0;
        s.rhs[static_cast<std::size_t>(s.rb[k])] += row.dash;
        s.rhs[static_cast<std::size_t>(s.ra[k])] -= row.dash;
        held = true;
      } else {
        row.dash = dash;
      }
    }
    if (!held) break;
  }
  profile_.dashpot_rows += static_cast<std::int64_t>(nr);
  ContactWork work;
  for (std::size_t k = 0; k < nr; ++k) {
    const DashpotRow& row = rows_[k];
    profile_.dashpot_rows_held += s.rc[k] == 0.0 ? 1 : 0;
    bodies_.moment[static_cast<std::size_t>(row.b)] += row.dash;
    if (row.a >= 0) bodies_.moment[static_cast<std::size_t>(row.a)] -= row.dash;
    if (row.record >= 0) records_[static_cast<std::size_t>(row.record)].m += row.dash;
    work.visc -= row.dash * 0.5 * (row.w_old + rate(k)) * dt;
  }
  if (ctx.track_work) {
    work.want_elastic = false;
    work_.add_contacts(work);
  }
}

// Preconditioned conjugate gradients on (I / dt + L) x = rhs over the
// free rotations, from s.x (a held row has c = 0 here and its moment in
// rhs; a fixed rotation's known rate enters through the first residual,
// its own equation is left out). Returns the iterations taken.
int World::solve_dashpots() {
  DashpotSolve& s = dash_;
  const std::size_t n = s.x.size(), nr = s.rc.size();
  s.r.resize(n);
  s.z.resize(n);
  s.p.resize(n);
  s.ap.resize(n);
  s.precond.resize(n);
  // out = (I / dt + L) v on the free rotations (0 elsewhere).
  auto apply = [&](const std::vector<double>& v, std::vector<double>& out) {
    for (std::size_t i = 0; i < n; ++i) out[i] = s.inertia_dt[i] * v[i];
    for (std::size_t k = 0; k < nr; ++k) {
      const auto a = static_cast<std::size_t>(s.ra[k]), b = static_cast<std::size_t>(s.rb[k]);
      const double d = s.rc[k] * (v[b] - v[a]);  // N m
      out[b] += d;
      out[a] -= d;
    }
    for (std::size_t i = 0; i < n; ++i) out[i] *= s.free[i];
  };
  // The preconditioner: the diagonal of I / dt + L (1 where not solved for).
  for (std::size_t i = 0; i < n; ++i) s.precond[i] = s.inertia_dt[i];
  for (std::size_t k = 0; k < nr; ++k) {
    s.precond[static_cast<std::size_t>(s.rb[k])] += s.rc[k];
    s.precond[static_cast<std::size_t>(s.ra[k])] += s.rc[k];
  }
  for (std::size_t i = 0; i < n; ++i)
    if (s.free[i] == 0.0) s.precond[i] = 1.0;
  apply(s.x, s.ap);
  double rz = 0.0, r0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    s.r[i] = s.free[i] * (s.rhs[i] - s.ap[i]);
    s.z[i] = s.r[i] / s.precond[i];
    s.p[i] = s.z[i];
    rz += s.r[i] * s.z[i];
    r0 = std::max(r0, std::fabs(s.r[i]));
  }
  if (!(r0 > 0.0)) return 0;
  int it = 0;
  while (it < kMaxIterations) {
    ++it;
    apply(s.p, s.ap);
    double pap = 0.0;
    for (std::size_t i = 0; i < n; ++i) pap += s.p[i] * s.ap[i];
    if (!(pap > 0.0)) break;
    const double alpha = rz / pap;
    double rz_new = 0.0, rmax = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      s.x[i] += alpha * s.p[i];
      s.r[i] -= alpha * s.ap[i];
      s.z[i] = s.r[i] / s.precond[i];
      rz_new += s.r[i] * s.z[i];
      rmax = std::max(rmax, std::fabs(s.r[i]));
    }
    if (rmax <= kRelativeResidual * r0) break;
    const double beta = rz_new / rz;
    rz = rz_new;
    for (std::size_t i = 0; i < n; ++i) s.p[i] = s.z[i] + beta * s.p[i];
  }
  return it;
}

}  // namespace sb
