// Contact laws as small value types composed at compile time
// (README.md "Design: Principles" and "Design: Contact laws").
//
// A law is ContactLaw<Normal, Tangential, Rolling>. Each part is a struct
// with nested Params (set per material pair) and History (per contact,
// empty if the part keeps none) and a static eval(). Data flows between the
// parts by value: the normal force is an argument of the tangential and
// rolling parts, so the order of evaluation is fixed by the types.
//
// Frame of one contact between shapes A and B (B may not be a wall; a wall
// is always A):
//
//        A ( o )----> n ----( o ) B      n: unit normal from A to B
//                    ^ t                 t = perp(n) = (-n_y, n_x)
//
// Forces are those ON B (A receives the opposite): F = f_n*n + f_t*t, and a
// rolling moment M on B (-M on A). f_n > 0 is compression.
// The kinematic inputs (vn, vs, w_rel) are defined in core/kinematics.h.
#pragma once

#include "core/errors.h"
#include "core/law_keys.h"
#include "core/types.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <tuple>

namespace sb {

// Everything a law part may read about the current state of one contact.
struct ContactInput {
  double overlap = 0.0;  // m, > 0 while touching
  double vn = 0.0;       // m/s, normal relative velocity of B w.r.t. A at the contact (< 0 approaching)
  double vs = 0.0;       // m/s, slip rate (kinematics.h)
  double w_rel = 0.0;    // rad/s, relative rotation rate omega_B - omega_A
  double vr = 0.0;       // m/s, rolling velocity (kinematics.h); only set when a part asks for it
  double inv_m_sum = 0.0;  // 1/kg, 1/m_A + 1/m_B: the effective mass is its inverse (a wall is infinitely heavy)
  double inv_i_sum = 0.0;  // 1/(kg m^2), 1/I_A + 1/I_B (a wall: 1/I_B); effective inertia = its inverse
  double r_eff = 0.0;    // m, effective radius r_A*r_B/(r_A+r_B) (002 App. B; wall: r -> infinity)
  double r_min = 0.0;    // m, the smaller radius
  double dt = 0.0;       // s
  // The rolling moment's dashpot (on w_rel) is left to the implicit phase
  // (World::implicit_dashpots, core/world_dashpots.cpp): the part returns
  // the moment without it, its coefficient and the cap on the total.
  bool implicit_moment_dashpot = false;
};

// Work done in this step by the dissipative parts of one contact (J), and
// the elastic energy it stores after the step. The loop fills it only when
// the energy ledger is attached.
struct ContactWork {
  double slip = 0.0;     // J, Coulomb sliding: <f_s> * slip increment (001 Eq. 7)
  double roll = 0.0;     // J, plastic rolling: <M> * plastic rotation (001 Eq. 8)
  double visc = 0.0;     // J, dashpots
  double elastic = 0.0;  // J, stored in the springs (normal, tangential, rolling)
  bool want_elastic = true;  // sum `elastic` (World::elastic_energy_every_step)
};

// One elastic-perfectly-plastic spring with a dashpot, the total capped in
// magnitude with its sign kept (003 Eq. 1: min(k U + c dU/dt, mu |f_n|)).
// The spring is incremental: spring -= k * increment. The spring itself is
// held within the limit (it slips, PFC's slip mode, only as far as its own
// trial value exceeds the limit); the dashpot then acts with what is left
// of the limit, nothing while the spring is at it in the dashpot's
// direction. plastic is the part of the increment the spring did not take:
// increment = -(spring_new - spring_old)/k + plastic.
// A dashpot never sets the spring: capping the total and storing that as
// the spring (as this did up to issue 14) gave a spring pushed past zero by
// a dominant dashpot (003 Table 2's c_theta = 1 N m s/rad against k_theta =
// 2.5 N m/rad) the limit's value on the dashpot's side, energy no motion
// paid for, booked as negative plastic dissipation (`shearband stability`,
// the 003 row). Without a dashpot (dash = 0) this is what it always was.
struct CappedSpring {
  double total;    // spring + dashpot, |total| <= limit
  double spring;   // new spring value, |spring| <= limit
  double dash;     // dashpot part of total: the dashpot's force, or what the limit left of it
  double plastic;  // plastic increment, same unit as the increment
  bool capped;     // the spring slipped or the total is at the limit
};
// The two caps are clamps (min/max, no branch): whether a rolling spring
// is at its limit changes from one contact to the next at random, and a
// mispredicted branch costs about as much as the rest of the spring. The
// flags and the plastic part are for the energy ledger and the records
// only; in the plain step the compiler drops them.
// The part after the clamps: flags, the dashpot's share, the plastic increment.
inline CappedSpring capped_spring_from(double trial, double spring, double free_total, double total, double k,
                                       double increment, double dash) {
  const bool slips = spring != trial, capped = total != free_total;
  double plastic = slips ? (k > 0.0 ? (spring - trial) / k : increment) : 0.0;
  if (capped && !(k > 0.0)) plastic = increment;
  return {total, spring, capped ? total - spring : dash, plastic, slips || capped};
}
inline CappedSpring capped_spring(double spring_old, double k, double increment, double dash, double limit) {
  const double trial = spring_old - k * increment;
  const double spring = std::min(std::max(trial, -limit), limit);  // |spring| <= limit, its sign kept
  const double free_total = spring + dash;
  const double total = std::min(std::max(free_total, -limit), limit);
  return capped_spring_from(trial, spring, free_total, total, k, increment, dash);
}
// Two capped springs at once, one per lane of an Eigen::Array2d (003's
// rolling force and rolling moment, RollingFrictionRolling): the same
// numbers as capped_spring() on each (Eigen's packed min and max keep
// std::min's and std::max's operand order, so a NaN goes through as it
// does there), in half the clamp instructions. Measured on
// `shearband bench --law rolling_friction`: 6% of the step.
inline std::array<CappedSpring, 2> capped_springs(const Eigen::Array2d& spring_old, const Eigen::Array2d& k,
                                                  const Eigen::Array2d& increment, const Eigen::Array2d& dash,
                                                  const Eigen::Array2d& limit) {
  const Eigen::Array2d trial = spring_old - k * increment;
  const Eigen::Array2d spring = trial.max(-limit).min(limit);
  const Eigen::Array2d free_total = spring + dash;
  const Eigen::Array2d total = free_total.max(-limit).min(limit);
  return {capped_spring_from(trial[0], spring[0], free_total[0], total[0], k[0], increment[0], dash[0]),
          capped_spring_from(trial[1], spring[1], free_total[1], total[1], k[1], increment[1], dash[1])};
}

struct ContactOutput {
  double fn = 0.0;  // N, normal force on B along n (compression > 0)
  double ft = 0.0;  // N, tangential force on B along t
  double m = 0.0;   // N m, rolling moment on B (CCW+)
  double fr = 0.0;  // N, rolling friction force: the generalised force conjugate to the rolling velocity (003);
                    // 0 when the law puts it in ft (acts_tangentially)
  bool sliding = false;  // the Coulomb limit is active
  // The cap on |m + the moment dashpot's moment| (laws with a moment
  // dashpot: ContactInput::implicit_moment_dashpot leaves it out of m).
  double m_limit = 0.0;    // N m
};

// ---------------------------------------------------------------------------
// Normal part: linear spring k_n and dashpot (003 Eq. 1, first line).
//   f_n = k_n*overlap - c_n*vn,   c_n = c_abs + 2*beta*sqrt(k_n*m_eff),
//   m_eff = 1/(1/m_A + 1/m_B)
// beta is the critical-damping ratio; with no_tension the total is capped
// below at 0 (no attraction through the dashpot at the end of an impact).
struct LinearNormal {
  struct Params {
    double kn = 0.0;        // N/m
    double beta = 0.0;      // critical-damping ratio, [0, 1)
    double c_abs = 0.0;     // N s/m, an absolute dashpot coefficient added to the ratio's
    bool no_tension = true;
    // Every member, in order (checkpoints write them; a member added and
    // not listed breaks the structured binding, so the build).
    auto fields() {
      auto& [a, b, c, d] = *this;
      return std::tie(a, b, c, d);
    }
  };
  struct History {};
  static constexpr std::array<NumberKey<Params>, 3> kNumbers{{
      {"kn", &Params::kn, KeyRange::positive(), "N/m", "normal spring stiffness (003 Eq. 1, Table 1; 001 Table 2)",
       0.0, true, 8e7},
      {"damping_n", &Params::beta, KeyRange::unit_open(), "-",
       "normal dashpot as a critical-damping ratio (003 Table 1: 0.02)", 0.0, false, 0.0},
      {"dashpot_n", &Params::c_abs, KeyRange::non_negative(), "N s/m", "normal dashpot coefficient, absolute", 0.0,
       false, 0.0},
  }};
  static constexpr std::array<SwitchKey<Params>, 1> kSwitches{{
      {"no_tension", &Params::no_tension, "the dashpot cannot pull: the normal force is capped below at 0", true},
  }};
  static void validate(const Params& p, const std::string& where) {
    if (!(p.kn > 0.0)) throw InputError(where + "kn must be > 0 N/m");
    if (!(p.beta >= 0.0 && p.beta < 1.0)) throw InputError(where + "damping ratios must be in [0, 1)");
    if (!(p.c_abs >= 0.0)) throw InputError(where + "dashpot coefficients must be >= 0 N s/m");
  }
  struct Result {
    double fn;       // N, total
    double f_visc;   // N, the dashpot part actually applied
  };
  // N s/m. The effective mass is only formed when a ratio asks for it.
  static double damping(const Params& p, double inv_m_sum) {
    return p.beta > 0.0 ? p.c_abs + 2.0 * p.beta * std::sqrt(p.kn / inv_m_sum) : p.c_abs;
  }
  // J, stored in the spring.
  static double energy(const Params& p, const History&, double overlap) { return 0.5 * p.kn * overlap * overlap; }
  static Result eval(const Params& p, const ContactInput& in) {
    const double fe = p.kn * in.overlap;
    const double c = damping(p, in.inv_m_sum);
    double fv = -c * in.vn;
    if (p.no_tension && fe + fv < 0.0) fv = -fe;
    return {fe + fv, fv};
  }
};

// ---------------------------------------------------------------------------
// Tangential part: incremental linear spring k_s with a dashpot, the total
// capped by the Coulomb limit mu*|f_n| (003 Eq. 1 second line, sliding
// part; 001 Eq. 1). The spring force f_s is kept as a scalar along t: in 2D
// t is fixed by n, so the history turns with the contact and is objective
// (a rigid rotation of the pair leaves vs = 0 and f_s unchanged).
struct CoulombTangential {
  struct Params {
    double ks = 0.0;      // N/m
    double beta = 0.0;    // critical-damping ratio
    double c_abs = 0.0;   // N s/m
    double mu = 0.0;      // sliding friction coefficient
    auto fields() {
      auto& [a, b, c, d] = *this;
      return std::tie(a, b, c, d);
    }
  };
  struct History {
    double fs = 0.0;  // N, spring force along t
    auto fields() {
      auto& [a] = *this;
      return std::tie(a);
    }
  };
  static constexpr std::array<NumberKey<Params>, 4> kNumbers{{
      {"ks", &Params::ks, KeyRange::non_negative(), "N/m", "tangential spring stiffness (003 Table 1; 001 Table 2)",
       0.0, true, 8e7},
      {"friction", &Params::mu, KeyRange::non_negative(), "-", "sliding friction coefficient (003 Table 1, 001 §3: 0.5)",
       0.5, false, 0.5},
      {"damping_s", &Params::beta, KeyRange::unit_open(), "-",
       "tangential dashpot as a critical-damping ratio (003 Table 1: 0.02)", 0.0, false, 0.0},
      {"dashpot_s", &Params::c_abs, KeyRange::non_negative(), "N s/m", "tangential dashpot coefficient, absolute",
       0.0, false, 0.0},
  }};
  static constexpr std::array<SwitchKey<Params>, 0> kSwitches{};
  static void validate(const Params& p, const std::string& where) {
    if (!(p.ks >= 0.0)) throw InputError(where + "ks must be >= 0 N/m");
    if (!(p.mu >= 0.0)) throw InputError(where + "friction must be >= 0");
    if (!(p.beta >= 0.0 && p.beta < 1.0)) throw InputError(where + "damping ratios must be in [0, 1)");
    if (!(p.c_abs >= 0.0)) throw InputError(where + "dashpot coefficients must be >= 0 N s/m");
  }
  struct Result {
    double ft;        // N, total tangential force on B
    double f_visc;    // N, dashpot part
    double du_slip;   // m, plastic slip increment of B relative to A this step, along t
    bool sliding;
  };
  static double damping(const Params& p, double inv_m_sum) {
    return p.beta > 0.0 ? p.c_abs + 2.0 * p.beta * std::sqrt(p.ks / inv_m_sum) : p.c_abs;
  }
  // J, stored in the spring.
  static double energy(const Params& p, const History& h) { return p.ks > 0.0 ? 0.5 * h.fs * h.fs / p.ks : 0.0; }
  static Result eval(const Params& p, History& h, double fn, const ContactInput& in) {
    const CappedSpring c = capped_spring(h.fs, p.ks, in.vs * in.dt, -damping(p, in.inv_m_sum) * in.vs, p.mu * std::fabs(fn));
    h.fs = c.spring;
    return {c.total, c.dash, c.plastic, c.capped};
  }
};

// ---------------------------------------------------------------------------
// No rolling resistance: free rolling. Costs nothing. The rolling parts
// that exist are in core/rolling_laws.h; they follow this interface:
//   kNames (the case file's contact.law values that choose it),
//   kNumbers, kSwitches (its keys, core/law_keys.h), validate(Params, where),
//   Params::fields(), History::fields() (every member, for checkpoints),
//   kActive, kNeedsRollingVelocity, kNeedsEffectiveRadius, Params, History,
//   static RollingResult eval(const Params&, History&, double fn, const ContactInput&)
//   static double energy(const Params&, const History&, double fn, const ContactInput&)
//   static double rotational_stiffness(const Params&, double fn, const ContactInput&)   N m/rad
//   static double rotational_damping(const Params&, double fn, const ContactInput&)     N m s/rad
//   static double tangential_stiffness(const Params&)                                   N/m (a force spring, 003)
// and optionally
//   static double moment_dashpot(const Params&)   N m s/rad, an absolute dashpot on w_rel that eval leaves
//                                                 to the implicit phase when in.implicit_moment_dashpot
//   static double tangential_damping(const Params&)                                     N s/m (its dashpot)
//   static bool acts_tangentially(const Params&)   fr is added to ft at the contact point (003 Eq. 1 as written)
struct RollingResult {
  double m = 0.0;             // N m, rolling moment on B (CCW+), -m on A
  double fr = 0.0;            // N, rolling friction force, conjugate to v_r (003; see rolling_laws.h)
  double work_plastic = 0.0;  // J, dissipated by the plastic parts this step
  double work_visc = 0.0;     // J, dissipated by the dashpots this step
  double m_limit = 0.0;       // N m, the cap on |m + the moment dashpot's moment| (laws with moment_dashpot)
};

struct NoRolling {
  static constexpr std::array<const char*, 1> kNames{"linear"};
  struct Params {};
  struct History {};
  static constexpr std::array<NumberKey<Params>, 0> kNumbers{};
  static constexpr std::array<SwitchKey<Params>, 0> kSwitches{};
  static void validate(const Params&, const std::string&) {}
  static constexpr bool kNeedsRollingVelocity = false;
  static constexpr bool kNeedsEffectiveRadius = false;
  static constexpr bool kActive = false;
};

// ---------------------------------------------------------------------------
// The composed law. Unused parts take no bytes ([[no_unique_address]]) and
// no work (if constexpr on Rolling::kActive).
template <class Normal, class Tangential, class Rolling = NoRolling>
struct ContactLaw {
  using NormalPart = Normal;
  using TangentialPart = Tangential;
  using RollingPart = Rolling;

  struct Params {
    typename Normal::Params normal;
    typename Tangential::Params tangential;
    [[no_unique_address]] typename Rolling::Params rolling;
  };
  struct History {
    [[no_unique_address]] typename Normal::History normal;
    typename Tangential::History tangential;
    [[no_unique_address]] typename Rolling::History rolling;
  };
  static constexpr bool kNeedsRollingVelocity = Rolling::kNeedsRollingVelocity;
  // The rolling part has an absolute moment dashpot the implicit phase can take.
  static constexpr bool kHasMomentDashpot = requires(const typename Rolling::Params& r) { Rolling::moment_dashpot(r); };
  // The case file's names of this law (contact.law): the rolling part's.
  static constexpr auto kNames = Rolling::kNames;

  // Values one part takes from another once the parameters are set (e.g.
  // RRLinearRolling's default k_r is built from the tangential k_s).
  static void complete(Params& p) {
    if constexpr (requires { Rolling::complete(p.rolling, p.tangential); }) Rolling::complete(p.rolling, p.tangential);
  }
  // InputError naming `where` and the value no run can use.
  static void validate(const Params& p, const std::string& where) {
    Normal::validate(p.normal, where);
    Tangential::validate(p.tangential, where);
    Rolling::validate(p.rolling, where);
  }

  // J, elastic energy stored in the contact's springs (in: the contact's
  // current geometry; fn its normal force).
  static double energy(const Params& p, const History& h, double fn, const ContactInput& in) {
    double e = Normal::energy(p.normal, h.normal, in.overlap) + Tangential::energy(p.tangential, h.tangential);
    if constexpr (Rolling::kActive) e += Rolling::energy(p.rolling, h.rolling, fn, in);
    return e;
  }

  // Evaluate one touching contact. With kWork the dissipated work of this
  // step is added to *work (001 Eqs. 7-8: mean force over the step times the
  // plastic increment).
  template <bool kWork>
  static ContactOutput eval(const Params& p, History& h, const ContactInput& in, ContactWork* work) {
    const double fs_old = h.tangential.fs;
    const auto n = Normal::eval(p.normal, in);
    const auto t = Tangential::eval(p.tangential, h.tangential, n.fn, in);
    ContactOutput out{n.fn, t.ft, 0.0, 0.0, t.sliding};
    if constexpr (kWork) {
      // Dissipated = minus the work of the friction force on the slip.
      work->slip -= 0.5 * (fs_old + h.tangential.fs) * t.du_slip;
      work->visc += -(n.f_visc * in.vn + t.f_visc * in.vs) * in.dt;
    }
    if constexpr (Rolling::kActive) {
      const auto r = Rolling::eval(p.rolling, h.rolling, n.fn, in);
      out.m = r.m;
      out.m_limit = r.m_limit;
      // A rolling part may put its force at the contact point instead
      // (RollingFrictionRolling's f_r_tangential: 003 Eq. 1, f_t = f_s +
      // f_r); a per-law parameter, so the branch goes the same way for
      // every contact of a run.
      bool at_contact = false;
      if constexpr (requires { Rolling::acts_tangentially(p.rolling); }) at_contact = Rolling::acts_tangentially(p.rolling);
      if (at_contact)
        out.ft += r.fr;
      else
        out.fr = r.fr;
      if constexpr (kWork) {
        work->roll += r.work_plastic;
        work->visc += r.work_visc;
      }
    }
    if constexpr (kWork)
      if (work->want_elastic) work->elastic += energy(p, h, n.fn, in);
    return out;
  }
};

using LinearLaw = ContactLaw<LinearNormal, CoulombTangential, NoRolling>;

}  // namespace sb
