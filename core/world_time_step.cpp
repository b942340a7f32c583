// The time step: the critical step of the stiffest mode present, and the
// step chosen from it (fixed, or automatic with hysteresis).
#include "core/contact_geometry.h"
#include "core/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace sb {

namespace {

// The critical step reported when no body has a stiffness bound: only a
// world without bodies (every shape's body is bounded by the stiffest
// contact it could make, and a validated table has k_n > 0). Any positive
// value would do; nothing is integrated with it.
constexpr double kNothingToIntegrateDt = 1e-6;  // s

// The automatic step's hysteresis (check_time_step): re-chosen only when
// above kDtRaise times its target or below kDtLower times it.
constexpr double kDtRaise = 1.1;
constexpr double kDtLower = 0.7;

// Dashpots (raise_damped_inertia): the largest C dt / m a body may have
// before its mass (C dt / I its inertia) is raised. The leapfrog with the
// dashpot on the half-step velocity is stable for (w dt)^2 + 2 C dt / m < 4
// (one degree of freedom; below). A pair of equal bodies moves relative to
// each other with twice each one's K/m and C/m, and the step gives each
// body w dt <= dt_safety <= 1/2 on its own K, so the pair needs
// 2 (1/2)^2 + 4 C dt / m < 4: C dt / m < 0.875. 0.5 leaves room for the
// contacts a body makes between two estimates (1.75 times the damping it
// had at the estimate).
constexpr double kMaxDampingPerStep = 0.5;  // -, C dt / m

}  // namespace

// --- time step -------------------------------------------------------------

// Critical time step of the stiffest mode present: for every body with
// contacts, 1/w for translation, w^2 = K_t / m with K_t = sum over its
// contacts of max(k_n, k_s) (an upper bound of the largest eigenvalue of
// sum k_n n n^T + k_s t t^T), and for rotation, w^2 = K_r / I with
// K_r = sum k_n (l x n)^2 + k_s (l . n)^2 + k_r (l the lever arm from the
// centroid to the contact point): the PFC2D estimate sqrt(m / k) (PFC2D
// manual, "time step").
// Contacts that do not exist yet: every body is also bounded by the one
// stiffest contact it could make, with any material in the scene (walls
// included), for the estimate holds for the next dt_interval steps and a
// contact made in between must not meet a step sized for softer ones. (A
// packing confined by walls 1e7 times stiffer than its grains, as 002's,
// blew up when the first grain touched a wall: test_energy.cpp.)
//
// Dashpots. The same sums over the dashpots (C_t, C_r) are kept. An
// explicit step of a damped oscillator (mass m, spring K, dashpot C on the
// half-step velocity, the contact loop's) has the amplification matrix of
// trace 2 - (w dt)^2 - C dt/m and determinant 1 - C dt/m, so it is stable
// for C dt / m < 2 and (w dt)^2 + 2 C dt / m < 4: a dashpot stiffer than
// the springs (003 Table 2's rolling dashpots on 5 mm discs: C_r dt / I ~ 20
// at the springs' step) needs the step cut to ~m / C, 21 times below the
// springs' for 003's "no rolling" row. By default (the explicit reference)
// the dashpots shorten the step so: each mode's step is
// (1/w)(sqrt(1 + z^2) - z), z = C / (2 sqrt(K m)), which tends to m / C
// when the dashpot dominates.
// With WorldSettings::scale_damped_inertia the dashpots do not shorten the
// step; instead, a body whose C dt / m would exceed kMaxDampingPerStep is
// integrated with the mass (inertia) raised to C dt / kMaxDampingPerStep.
// The dashpot force is still C v, exact for motion slower than the step (a
// quasi-static test's: the viscous resistance to a steady rate is
// unchanged), and the raised body's
// relaxation time m'/C = dt / kMaxDampingPerStep is still far below any
// loading time, so its motion stays over-damped as the real one is. What
// it changes: the body's inertia in motions as fast as the step, which the
// dashpot damps out in a few steps either way (and gravity accelerates a
// raised body less: a quasi-static test has none). A body whose dashpots
// the step can carry (C dt / m <= 0.5: damping ratios below ~0.3) is
// integrated exactly as before. Energy: the integrator's kinetic energy
// uses the raised masses, so the ledger balances as before. A small-step
// run (world.dt) raises nothing: it is the explicit reference. 003's
// perfect no-rolling lattice peaks within 0.4% of the explicit step's q
// scaled (README.md "Dashpots and the time step"; 34% lower, as this said
// before, was records too sparse to see the peak).
// With WorldSettings::implicit_dashpots the moment dashpots the implicit
// phase takes (core/world_dashpots.cpp) are left out of the sums.
double World::estimate_critical_dt() {
  auto rotational = [](double kn, double ks, double kr, const Vec2& l, const Vec2& n) {
    const double ln = l.dot(n), lxn = cross(l, n);
    return kn * lxn * lxn + ks * ln * ln + kr;
  };
  // The shapes of s's body (s included) whose circle lies within
  // max_overlap_ratio r_s of s's: |c_j - c_s| + |r_j - r_s|, the largest
  // distance between the two circles, below it. A loop over the body's
  // shapes for each shape, once per estimate: sum_b n_b^2 (n_b the body's
  // shapes), a few operations per pebble for clumps of a few pebbles (the
  // seeds' 3 and 4), which is what it assumes; a body of hundreds of
  // pebbles would want a spatial lookup or counts cached with the template.
  auto stacked = [this](std::size_t s) {
    const auto b = static_cast<std::size_t>(shapes_.body[s]);
    const auto n = static_cast<std::size_t>(bodies_.shape_count[b]);
    if (n == 1) return 1;
    const auto j0 = static_cast<std::size_t>(bodies_.first_shape[b]);
    const double reach = settings_.max_overlap_ratio * shapes_.radius[s];  // m
    int m = 0;
    for (std::size_t j = j0; j < j0 + n; ++j)
      if ((shapes_.world_pos[j] - shapes_.world_pos[s]).norm() + std::fabs(shapes_.radius[j] - shapes_.radius[s]) < reach) ++m;
    return m;
  };
  const std::size_t nb = bodies_.pos.size();
  // Per-body sums, in storage kept from the last estimate (assign reuses it).
  std::vector<double>& kt = dt_sums_.kt;
  std::vector<double>& kr = dt_sums_.kr;
  std::vector<double>& ct = dt_sums_.ct;
  std::vector<double>& cr = dt_sums_.cr;
  kt.assign(nb, 0.0);
  kr.assign(nb, 0.0);
  ct.assign(nb, 0.0);
  cr.assign(nb, 0.0);
  auto add = [&](std::size_t body, const PairStiffness& k, const Vec2& lever, const Vec2& n) {
    kt[body] += std::max(k.kn, k.ks);
    ct[body] += std::max(k.cn, k.cs);
    kr[body] += rotational(k.kn, k.ks, k.kr, lever, n);
    cr[body] += rotational(k.cn, k.cs, k.cr, lever, n);
  };
  std::visit(
      [&](const auto& table) {
        using Law = typename std::decay_t<decltype(table)>::LawType;
        // The moment dashpots implicit_dashpots takes do not bound the
        // step (core/world_dashpots.cpp): left out of the sums.
        const bool implicit = settings_.implicit_dashpots;
        auto without_implicit = [implicit](PairStiffness k, const typename Law::Params& par) {
          if constexpr (Law::kHasMomentDashpot)
            if (implicit) k.cr = std::max(0.0, k.cr - Law::RollingPart::moment_dashpot(par.rolling));
          return k;
        };
        for (const Pair& p : pp_) {
          const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
          const Vec2 d = shapes_.world_pos[b] - shapes_.world_pos[a];
          const double rsum = shapes_.radius[a] + shapes_.radius[b];
          const double d2 = d.squaredNorm();
          if (separated(d2, rsum)) continue;
          const DiscPairGeometry g = disc_pair(shapes_.world_pos[a], shapes_.radius[a], shapes_.radius[b], d, std::sqrt(d2));
          const double ov = g.overlap;
          const auto ba = static_cast<std::size_t>(shapes_.body[a]), bb = static_cast<std::size_t>(shapes_.body[b]);
          ContactInput in;
          in.overlap = ov;
          in.r_eff = shapes_.radius[a] * shapes_.radius[b] / rsum;
          in.r_min = std::min(shapes_.radius[a], shapes_.radius[b]);
          in.inv_m_sum = bodies_.inv_mass[ba] + bodies_.inv_mass[bb];
          in.inv_i_sum = bodies_.inv_inertia[ba] + bodies_.inv_inertia[bb];
          const auto& par = table.at(shapes_.material[a], shapes_.material[b]);
          const PairStiffness k = without_implicit(stiffness_of<Law>(par, par.normal.kn * ov, in), par);
          add(ba, k, g.point - bodies_.pos[ba], g.n);
          add(bb, k, g.point - bodies_.pos[bb], g.n);
        }
        for (const Pair& p : pw_) {
          const auto w = static_cast<std::size_t>(p.a), s = static_cast<std::size_t>(p.b);
          const double r = shapes_.radius[s];
          const DiscWallGeometry g = disc_wall(walls_.p0[w], walls_.p1[w], shapes_.world_pos[s], r);
          if (separated((shapes_.world_pos[s] - g.q).squaredNorm(), r)) continue;
          const auto b = static_cast<std::size_t>(shapes_.body[s]);
          ContactInput in;
          in.overlap = g.overlap;
          in.r_eff = in.r_min = r;
          in.inv_m_sum = bodies_.inv_mass[b];
          in.inv_i_sum = bodies_.inv_inertia[b];
          const auto& par = table.at(walls_.material[w], shapes_.material[s]);
          const PairStiffness k = without_implicit(stiffness_of<Law>(par, par.normal.kn * in.overlap, in), par);
          // The lever to the wall's surface point q (not the middle of the
          // overlap, as the contact loop has it): the estimate has always
          // used q, and an overlap is a small fraction of the radius.
          add(b, k, g.q - bodies_.pos[b], g.n);
        }
        for (std::size_t k = 0; k < bonds_.a.size(); ++k) {
          const auto a = static_cast<std::size_t>(bonds_.a[k]), b = static_cast<std::size_t>(bonds_.b[k]);
          const DiscPairGeometry g =
              disc_pair(shapes_.world_pos[a], shapes_.radius[a], shapes_.world_pos[b], shapes_.radius[b]);
          const Vec2& n = g.n;
          // The lever to A's surface (not the middle of the gap, as
          // bond_forces has it): the estimate has always used it, and a
          // bond's gap is a small fraction of the radii.
          const Vec2 c = shapes_.world_pos[a] + shapes_.radius[a] * n;
          PairStiffness k_b;
          k_b.kn = bonds_.kn[k];
          k_b.ks = bonds_.ks[k];
          for (const std::size_t s : {a, b}) {
            const auto body = static_cast<std::size_t>(shapes_.body[s]);
            add(body, k_b, c - bodies_.pos[body], n);
          }
        }
        // The stiffest single contact each body could make: each of its
        // shapes against every material present, an equal disc or a wall.
        // Pebbles of one clump that (nearly) coincide make one contact
        // several times over: a neighbour touching pebble s touches every
        // pebble of s's body whose circle lies within the overlap a run
        // may reach of s's (stacked(), below), so a contact with s is m_s
        // contacts, and m_s m_max with another stack (a wall: m_s). Left
        // to the estimate of the contacts present, three coincident
        // pebbles (9 k_n per neighbour) blew up between two estimates
        // (tests/test_stability.cpp). Plain discs and the seeds' clumps
        // (pebbles a radius apart, templates.h) have m = 1.
        std::vector<int>& stack = dt_sums_.stack;  // -, per shape (clumps only)
        int stack_max = 1;                         // -, over all shapes
        if (!plain_) {
          stack.resize(shapes_.radius.size());
          for (std::size_t s = 0; s < stack.size(); ++s) stack_max = std::max(stack_max, stack[s] = stacked(s));
        }
        {
          std::vector<std::uint8_t>& present = dt_sums_.present;
          std::vector<std::uint8_t>& is_wall_material = dt_sums_.is_wall_material;
          present.assign(static_cast<std::size_t>(table.n_materials), 0);
          is_wall_material.assign(present.size(), 0);
          for (const auto m : shapes_.material) present[m] = 1;
          for (std::size_t w = 0; w < walls_.material.size(); ++w)
            if (walls_.active[w]) present[walls_.material[w]] = is_wall_material[walls_.material[w]] = 1;
          for (std::size_t s = 0; s < shapes_.radius.size(); ++s) {
            const auto b = static_cast<std::size_t>(shapes_.body[s]);
            const double r = shapes_.radius[s];
            const double lever = (shapes_.world_pos[s] - bodies_.pos[b]).norm() + r;
            const bool centred = lever == r;  // a plain disc: l along n
            const int stack_s = plain_ ? 1 : stack[s];
            for (std::size_t m = 0; m < present.size(); ++m) {
              if (!present[m]) continue;
              const auto& par = table.at(shapes_.material[s], static_cast<int>(m));
              for (const bool wall : {false, true}) {
                if (wall && !is_wall_material[m]) continue;
                ContactInput in;
                in.r_min = r;
                in.r_eff = wall ? r : 0.5 * r;
                in.inv_m_sum = bodies_.inv_mass[b] * (wall ? 1.0 : 2.0);
                in.inv_i_sum = bodies_.inv_inertia[b] * (wall ? 1.0 : 2.0);
                PairStiffness k = without_implicit(stiffness_of<Law>(par, 0.0, in), par);
                const double times = static_cast<double>(stack_s * (wall ? 1 : stack_max));  // contacts in one
                k.kn *= times;
                k.ks *= times;
                k.kr *= times;
                k.cn *= times;
                k.cs *= times;
                k.cr *= times;
                kt[b] = std::max(kt[b], std::max(k.kn, k.ks));
                ct[b] = std::max(ct[b], std::max(k.cn, k.cs));
                const double kl = centred ? k.ks : std::max(k.kn, k.ks), cl = centred ? k.cs : std::max(k.cn, k.cs);
                kr[b] = std::max(kr[b], kl * lever * lever + k.kr);
                cr[b] = std::max(cr[b], cl * lever * lever + k.cr);
              }
            }
          }
        }
        // The step of one mode of stiffness k, damping c, inertia m; with
        // scale_damped_inertia the dashpots do not count (above).
        auto mode = [](double k, double c, double m) {
          if (k <= 0.0) return c > 0.0 ? m / c : std::numeric_limits<double>::infinity();
          const double z = c / (2.0 * std::sqrt(k * m));
          return std::sqrt(m / k) * (std::sqrt(1.0 + z * z) - z);
        };
        const double counted = settings_.scale_damped_inertia ? 0.0 : 1.0;  // -, the dashpots' share in the step
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < nb; ++i) {
          best = std::min(best, mode(kt[i], counted * ct[i], bodies_.mass[i]));
          best = std::min(best, mode(kr[i], counted * cr[i], bodies_.inertia[i]));
        }
        // Every body with a shape has a bound above (validated tables have
        // k_n > 0); without bodies there is nothing to integrate.
        dt_crit_ = std::isfinite(best) ? best : kNothingToIntegrateDt;
      },
      law_);
  return dt_crit_;
}

void World::check_time_step() {
  estimate_critical_dt();
  if (settings_.dt > 0.0) {
    if (settings_.dt > dt_crit_) {
      std::ostringstream s;
      s << "step " << step_ << ": the fixed time step dt = " << settings_.dt
        << " s exceeds the critical time step " << dt_crit_
        << " s estimated from the contact stiffnesses and masses; lower dt or leave it 0 (automatic)";
      throw InstabilityError(s.str());
    }
    dt_ = settings_.dt;
  } else {
    // Automatic: change dt only when it is more than 10% above the target
    // (never above the critical step) or far below it (hysteresis), so that
    // the step rarely changes: a leapfrog with a constant step is
    // symplectic and its energy bookkeeping exact; each change of step
    // costs the ledger an error of order (change of dt / dt) * E_kinetic.
    const double target = settings_.dt_safety * dt_crit_;
    if (dt_ <= 0.0 || dt_ > std::min(kDtRaise * target, dt_crit_) || dt_ < kDtLower * target) dt_ = target;
  }
  raise_damped_inertia();
}

// The factors of the integration masses for the step chosen (the
// estimate's dashpot sums C_t, C_r; "Dashpots" above).
void World::raise_damped_inertia() {
  const std::size_t nb = bodies_.pos.size();
  inertia_raised_ = false;  // the integrator and the checkpoint read the factors only when set
  if (!settings_.scale_damped_inertia || dt_sums_.ct.size() != nb) return;
  inv_mass_factor_.assign(nb, 1.0);
  inv_inertia_factor_.assign(nb, 1.0);
  for (std::size_t i = 0; i < nb; ++i) {
    // A kinematic degree of freedom is not integrated: nothing to raise.
    const std::uint8_t fixed = bodies_.fixed[i];
    const double bt = (fixed & kDofX) && (fixed & kDofY) ? 0.0 : dt_ * dt_sums_.ct[i] * bodies_.inv_mass[i];
    const double br = (fixed & kDofRot) ? 0.0 : dt_ * dt_sums_.cr[i] * bodies_.inv_inertia[i];
    if (bt > kMaxDampingPerStep) {
      inv_mass_factor_[i] = kMaxDampingPerStep / bt;
      inertia_raised_ = true;
    }
    if (br > kMaxDampingPerStep) {
      inv_inertia_factor_[i] = kMaxDampingPerStep / br;
      inertia_raised_ = true;
    }
  }
}

World::DampedInertia World::damped_inertia() const {
  DampedInertia d;
  if (!inertia_raised_) return d;
  for (std::size_t i = 0; i < inv_mass_factor_.size(); ++i) {
    if (inv_mass_factor_[i] < 1.0) {
      ++d.translational;
      d.max_mass_factor = std::max(d.max_mass_factor, 1.0 / inv_mass_factor_[i]);
    }
    if (inv_inertia_factor_[i] < 1.0) {
      ++d.rotational;
      d.max_inertia_factor = std::max(d.max_inertia_factor, 1.0 / inv_inertia_factor_[i]);
    }
  }
  return d;
}

}  // namespace sb
