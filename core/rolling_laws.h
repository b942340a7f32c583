// The rolling parts of the contact laws (the Rolling slot of ContactLaw,
// core/contact_law.h; the interface is written beside NoRolling there).
// Kinematic inputs: w_rel (relative rotation rate) and vr (rolling
// velocity) as core/kinematics.h defines them. Moments act on B; A gets the
// opposite. All resist the relative rotation theta_r = theta_B - theta_A.
//
//   IwashitaOdaRolling     001 §2.2, Eqs. 3-6 (MDEM, Iwashita & Oda 1998)
//   RRLinearRolling        002 App. B and 004 Eq. 1 (PFC's rolling
//                          resistance linear model); also the moment-transfer
//                          law of 000 (see below)
//   RollingFrictionRolling 003 §2, Eq. 1 (Li, Chu & Feng 2005): a rolling
//                          friction force plus a rolling moment
//
// The moment-transfer law (MTL) of 000 (Plassiard et al. 2009, Belheine et
// al. 2009) is, as those papers describe it, an elastic-perfectly-plastic
// moment M = -k_r theta_r, |M| <= eta_r R F_n, with k_r = beta_r k_s R^2:
// the structure of RRLinearRolling with kr_factor = beta_r and mu_r =
// eta_r. 000 itself gives no equations for it; shearband offers it as
// `law = "moment_transfer"`, mapped onto RRLinearRolling with R = R-bar
// (r1 r2 / (r1 + r2)); where a source uses another radius, scale beta_r and
// eta_r accordingly.
#pragma once

#include "core/contact_law.h"

#include <cmath>

namespace sb {

// ---------------------------------------------------------------------------
// Iwashita-Oda elastic-plastic rolling moment (001 Eqs. 4-6):
//   M = -k_r theta_r - C_r dtheta_r/dt,   |M| <= eta |N|   (eta: m)
// with k_r given, or from Bardet & Huang (001 Eq. 5, N compression-positive
// here): k_r = 2 r |N| J_n, J_n = 0.5 by default. Because k_r follows the
// normal force, the spring is kept in total form: the history is the elastic
// part of the relative rotation, theta_el (rad), M_spring = -k_r theta_el.
// r is the smaller radius of the pair (the disc's radius for equal discs and
// for a disc on a wall).
struct IwashitaOdaRolling {
  static constexpr std::array<const char*, 1> kNames{"iwashita_oda"};
  struct Params {
    double kr = 0.0;            // N m/rad, used when bardet_huang is false
    bool bardet_huang = true;   // k_r = 2 r |N| J_n
    double jn = 0.5;            // -, J_n in [0.25, 0.5] (001 after Eq. 5)
    double eta = 0.0;           // m, rolling resistance coefficient (001 Eq. 6)
    double c_r = 0.0;           // N m s/rad, viscous coefficient (0 in 001)
    auto fields() {
      auto& [a, b, c, d, e] = *this;
      return std::tie(a, b, c, d, e);
    }
  };
  struct History {
    double theta_el = 0.0;  // rad
    auto fields() {
      auto& [a] = *this;
      return std::tie(a);
    }
  };
  static constexpr std::array<NumberKey<Params>, 4> kNumbers{{
      {"eta", &Params::eta, KeyRange::non_negative(), "m", "rolling resistance coefficient, |M| <= eta N (001 Eq. 6)",
       0.0, false, 1e-5},
      {"rolling_stiffness", &Params::kr, KeyRange::positive(), "N m/rad",
       "k_r, or \"bardet_huang\": k_r = 2 r N J_n (001 Eq. 5)", 0.0, false, 0.0, "bardet_huang",
       &Params::bardet_huang, true},
      {"jn", &Params::jn, KeyRange::closed(0.0, 1.0), "-", "J_n of Bardet-Huang (001 Eq. 5)", 0.5, false, 0.5},
      {"rolling_viscosity", &Params::c_r, KeyRange::non_negative(), "N m s/rad", "C_r (001 Eq. 4; 0 in 001)", 0.0,
       false, 0.0},
  }};
  static constexpr std::array<SwitchKey<Params>, 0> kSwitches{};
  static void validate(const Params& p, const std::string& where) {
    if (!(p.eta >= 0.0)) throw InputError(where + "rolling coefficient eta must be >= 0 m");
    if (!(p.kr >= 0.0) || !(p.c_r >= 0.0)) throw InputError(where + "rolling kr and c_r must be >= 0");
    if (!(p.jn >= 0.0)) throw InputError(where + "J_n must be >= 0");
    if (!p.bardet_huang && p.eta > 0.0 && !(p.kr > 0.0))
      throw InputError(where + "rolling kr must be > 0 N m/rad when not from Bardet-Huang");
  }
  static constexpr bool kActive = true;
  static constexpr bool kNeedsRollingVelocity = false;
  static constexpr bool kNeedsEffectiveRadius = false;

  static double stiffness(const Params& p, double fn, const ContactInput& in) {
    return p.bardet_huang ? 2.0 * in.r_min * std::fabs(fn) * p.jn : p.kr;
  }
  // The capped spring of core/contact_law.h (capped_spring: the spring
  // slips only as far as its own moment exceeds the limit, the dashpot acts
  // with what the limit leaves). The spring is kept as an angle, theta_el,
  // because Bardet-Huang's k follows f_n: the trial moment is formed here
  // and passed as the old spring with no increment. Without C_r (001) this
  // is the elastic-perfectly-plastic spring it always was.
  static RollingResult eval(const Params& p, History& h, double fn, const ContactInput& in) {
    const double k = stiffness(p, fn, in);
    const double dtheta = in.w_rel * in.dt;
    const double m_old = -k * h.theta_el;
    const double trial = h.theta_el + dtheta;  // rad
    const double m_trial = -k * trial;         // N m
    const double limit = p.eta * std::fabs(fn);  // N m
    // C_r left to the implicit phase (ContactInput::implicit_moment_dashpot).
    const double c_r = in.implicit_moment_dashpot ? 0.0 : p.c_r;  // N m s/rad
    const CappedSpring c = capped_spring(m_trial, k, 0.0, -c_r * in.w_rel, limit);
    RollingResult r;
    r.m_limit = limit;
    if (c.spring != m_trial) {  // slipped (k > 0: with k = 0 the trial moment is 0)
      h.theta_el = -c.spring / k;
      r.work_plastic = -0.5 * (m_old + c.spring) * (trial - h.theta_el);
    } else {
      h.theta_el = trial;
    }
    r.work_visc = -c.dash * dtheta;
    r.m = c.total;
    return r;
  }
  static double energy(const Params& p, const History& h, double fn, const ContactInput& in) {
    return 0.5 * stiffness(p, fn, in) * h.theta_el * h.theta_el;
  }
  static double rotational_stiffness(const Params& p, double fn, const ContactInput& in) { return stiffness(p, fn, in); }
  static double rotational_damping(const Params& p, double, const ContactInput&) { return p.c_r; }
  static double tangential_stiffness(const Params&) { return 0.0; }
  static double moment_dashpot(const Params& p) { return p.c_r; }
};

// ---------------------------------------------------------------------------
// PFC rolling resistance linear model (002 App. B; 004 Eq. 1):
//   dM_k = -k_r dtheta_r,  |M_k| <= M* = mu_r * L * F_n,
//   M_d = -C_r dtheta_r/dt only while |M_k| < M*,  C_r = 2 eta_r sqrt(I_r k_r)
// k_r = kr if given, else kr_factor * k_s * R^2 with R = R-bar = r1 r2/(r1 + r2)
// (002: k_r = k_s R_r; wall: R = the disc's radius). The limit arm L is
// arm * R: arm = 1 in PFC (M* = mu_r R-bar F_n), arm = 0.05 for 004's
// l = 0.05 r.
struct RRLinearRolling {
  static constexpr std::array<const char*, 2> kNames{"rrlinear", "moment_transfer"};
  struct Params {
    double kr = 0.0;          // N m/rad; 0: kr_factor * ks * R^2
    double kr_factor = 1.0;   // -, beta in k_r = beta k_s R^2
    double ks = 0.0;          // N/m, the tangential stiffness the default k_r is built from (complete())
    double mu_r = 0.0;        // -, rolling resistance coefficient
    double arm = 1.0;         // -, limit arm L = arm * R-bar
    double eta_r = 0.0;       // -, rolling damping ratio
    auto fields() {
      auto& [a, b, c, d, e, f] = *this;
      return std::tie(a, b, c, d, e, f);
    }
  };
  struct History {
    double m = 0.0;  // N m, M_k
    auto fields() {
      auto& [a] = *this;
      return std::tie(a);
    }
  };
  static constexpr std::array<NumberKey<Params>, 5> kNumbers{{
      {"mu_r", &Params::mu_r, KeyRange::non_negative(), "-",
       "rolling resistance coefficient, M* = mu_r L F_n (002 App. B; 004 Eq. 1; 000's eta_r)", 0.0, false, 0.1},
      {"kr", &Params::kr, KeyRange::non_negative(), "N m/rad", "rolling stiffness; 0: kr_factor k_s Rbar^2", 0.0,
       false, 0.0},
      {"kr_factor", &Params::kr_factor, KeyRange::non_negative(), "-",
       "beta in k_r = beta k_s Rbar^2 (002 App. B: 1; 004: 1; 000's beta_r)", 1.0, false, 1.0},
      {"rolling_arm", &Params::arm, KeyRange::positive(), "-",
       "limit arm L / Rbar (1 in PFC, 002; 0.05 for 004's l = 0.05 r)", 1.0, false, 1.0},
      {"rolling_damping", &Params::eta_r, KeyRange::unit_open(), "-", "rolling critical-damping ratio eta_r", 0.0,
       false, 0.0},
  }};
  static constexpr std::array<SwitchKey<Params>, 0> kSwitches{};
  template <class TangentialParams>
  static void complete(Params& p, const TangentialParams& t) {
    p.ks = t.ks;
  }
  static void validate(const Params& p, const std::string& where) {
    if (!(p.mu_r >= 0.0)) throw InputError(where + "rolling friction mu_r must be >= 0");
    if (!(p.kr >= 0.0) || !(p.kr_factor >= 0.0) || !(p.ks >= 0.0))
      throw InputError(where + "rolling stiffness must be >= 0");
    if (!(p.arm > 0.0)) throw InputError(where + "rolling limit arm must be > 0");
    if (!(p.eta_r >= 0.0 && p.eta_r < 1.0)) throw InputError(where + "rolling damping ratio must be in [0, 1)");
    if (p.mu_r > 0.0 && !(p.kr > 0.0) && !(p.kr_factor * p.ks > 0.0))
      throw InputError(where + "rolling stiffness is 0 (kr = 0 and kr_factor * ks = 0) with mu_r > 0");
  }
  static constexpr bool kActive = true;
  static constexpr bool kNeedsRollingVelocity = false;
  static constexpr bool kNeedsEffectiveRadius = true;

  static double stiffness(const Params& p, const ContactInput& in) {
    return p.kr > 0.0 ? p.kr : p.kr_factor * p.ks * in.r_eff * in.r_eff;
  }
  static RollingResult eval(const Params& p, History& h, double fn, const ContactInput& in) {
    const double k = stiffness(p, in);
    const double dtheta = in.w_rel * in.dt;
    const double m_old = h.m;
    // 002 Eqs. 18-20: the spring alone is capped; the dashpot acts only
    // while the spring is below the limit.
    const CappedSpring c = capped_spring(h.m, k, dtheta, 0.0, p.mu_r * p.arm * in.r_eff * std::fabs(fn));
    const double dash = (!c.capped && p.eta_r > 0.0) ? -2.0 * p.eta_r * std::sqrt(k / in.inv_i_sum) * in.w_rel : 0.0;
    h.m = c.spring;
    RollingResult r;
    r.m = c.spring + dash;
    r.work_plastic = -0.5 * (m_old + c.spring) * c.plastic;
    r.work_visc = -dash * dtheta;
    return r;
  }
  static double energy(const Params& p, const History& h, double, const ContactInput& in) {
    const double k = stiffness(p, in);
    return k > 0.0 ? 0.5 * h.m * h.m / k : 0.0;
  }
  static double rotational_stiffness(const Params& p, double, const ContactInput& in) { return stiffness(p, in); }
  static double rotational_damping(const Params& p, double, const ContactInput& in) {
    return p.eta_r > 0.0 ? 2.0 * p.eta_r * std::sqrt(stiffness(p, in) / in.inv_i_sum) : 0.0;
  }
  static double tangential_stiffness(const Params&) { return 0.0; }
};

// ---------------------------------------------------------------------------
// 003's model (Eq. 1, Tables 1-2): besides the sliding force (the
// Tangential part), a rolling friction force and a rolling moment,
//   f_r = min(k_r U_r + c_r dU_r/dt, mu_r |f_n|)
//   M_r = -min(k_theta theta_r + c_theta dtheta_r/dt, mu_theta r |f_n|)
// each capped in magnitude with its sign kept, the springs incremental.
// U_r = integral of the rolling velocity v_r, theta_r = integral of w_r
// (core/kinematics.h); f_r opposes U_r as the sliding force opposes U_s
// (f = -k U). r is the smaller radius of the pair. Table 2's values are
// absolute (k_r in N/m, c_r in N s/m, k_theta in N m/rad, c_theta in
// N m s/rad).
//
// How f_r acts. Eq. 1 adds f_r to the tangential contact force. A force at
// the contact does work only on slip (f_r v_s): in pure rolling f_r would
// do no work while its spring stores k_r U_r^2 / 2, energy no motion paid
// for (we saw it as a persistent vibration of a consolidated specimen,
// unbalanced-force ratio stuck near 0.1). 003 wants the opposite: f_r is
// there to dissipate "under steady pure rolling". So shearband applies f_r
// as the generalised force conjugate to v_r, whose power is f_r v_r: with
// v_r = (u_A + u_B)/2, u_A = rho_A (Omega - w_A), u_B = -rho_B (Omega - w_B),
//   torque on A: -rho_A f_r / 2,   torque on B: +rho_B f_r / 2,
//   force on B's centre: (rho_A - rho_B) f_r / (2 d) t, the opposite on A's;
//   wall (A): force f_r/2 t on B's centre, torque rho_B f_r / 2 on B.
// For equal discs this is a rolling moment R-bar f_r with R-bar = rho/2, the
// RRLCM's form (k_r R-bar^2, limit mu_r R-bar f_n): the two readings of
// "rolling resistance" meet.
//
// f_r_tangential = true (issue 13): Eq. 1 as written instead, f_t = f_s +
// f_r, f_r added to the tangential force at the contact point, so a force
// on both centres (equal and opposite) with the torques of a force at the
// contact, and a share of the grain-average stress through the branch
// vectors (it is in ContactOutput::ft, so in the records). The same spring,
// dashpot and cap (capped_spring), the same U_r. What it does is the
// reason the default is the other form: it does work f_r v_s, none in pure
// rolling, and for equal discs it does not resist the relative rotation at
// all (its torques on A and B, -rho f_r each, are equal: it turns the pair
// together and pushes the centres apart along t). The ledger is kept with
// the work f_r actually does, through the slip (eval); the spring's energy
// that no work paid for is booked as negative rolling dissipation.
struct RollingFrictionRolling {
  static constexpr std::array<const char*, 1> kNames{"rolling_friction"};
  struct Params {
    double k_r = 0.0;       // N/m
    double c_r = 0.0;       // N s/m
    double mu_r = 0.0;      // -, rolling friction coefficient
    double k_theta = 0.0;   // N m/rad
    double c_theta = 0.0;   // N m s/rad
    double mu_theta = 0.0;  // -, rolling friction moment coefficient
    bool f_r_tangential = false;  // true: f_r in f_t at the contact point (003 Eq. 1 as written); false: conjugate to v_r
    auto fields() {
      auto& [a, b, c, d, e, f, g] = *this;
      return std::tie(a, b, c, d, e, f, g);
    }
  };
  struct History {
    double fr = 0.0;  // N, rolling friction spring force along t
    double m = 0.0;   // N m, moment spring
    auto fields() {
      auto& [a, b] = *this;
      return std::tie(a, b);
    }
  };
  // Examples: Table 2's "rolling resistance 1" row without its two dashpots
  // (cases/app/bench.cpp says why).
  static constexpr std::array<NumberKey<Params>, 6> kNumbers{{
      {"k_r", &Params::k_r, KeyRange::non_negative(), "N/m", "rolling friction stiffness (003 Eq. 1, Table 2)", 0.0,
       false, 1e6},
      {"c_r", &Params::c_r, KeyRange::non_negative(), "N s/m", "rolling friction damping (003 Table 2)", 0.0, false,
       0.0},
      {"mu_r", &Params::mu_r, KeyRange::non_negative(), "-", "rolling friction coefficient (003 Table 2)", 0.0, false,
       0.1},
      {"k_theta", &Params::k_theta, KeyRange::non_negative(), "N m/rad", "rolling moment stiffness (003 Table 2)", 0.0,
       false, 2.5},
      {"c_theta", &Params::c_theta, KeyRange::non_negative(), "N m s/rad", "rolling moment damping (003 Table 2)", 0.0,
       false, 0.0},
      {"mu_theta", &Params::mu_theta, KeyRange::non_negative(), "-", "rolling friction moment coefficient (003 Table 2)",
       0.0, false, 0.1},
  }};
  static constexpr std::array<SwitchKey<Params>, 1> kSwitches{{
      {"f_r_tangential", &Params::f_r_tangential,
       "f_r added to the tangential force at the contact point, 003 Eq. 1 as written (f_t = f_s + f_r); "
       "false: f_r conjugate to the rolling velocity (torques -/+ rho f_r / 2)",
       false},
  }};
  static void validate(const Params& p, const std::string& where) {
    if (!(p.k_r >= 0.0) || !(p.c_r >= 0.0) || !(p.mu_r >= 0.0) || !(p.k_theta >= 0.0) || !(p.c_theta >= 0.0) ||
        !(p.mu_theta >= 0.0))
      throw InputError(where + "rolling friction stiffnesses, dampings and coefficients must be >= 0");
  }
  static constexpr bool kActive = true;
  static constexpr bool kNeedsRollingVelocity = true;
  static constexpr bool kNeedsEffectiveRadius = false;

  static RollingResult eval(const Params& p, History& h, double fn, const ContactInput& in) {
    // The force's spring in lane 0, the moment's in lane 1 (capped_springs).
    using Lanes = Eigen::Array2d;
    const Lanes rate(in.vr, in.w_rel);  // m/s, rad/s
    const Lanes inc = rate * in.dt;     // m, rad
    const double du = inc[0], dtheta = inc[1];
    const double f_old = h.fr, m_old = h.m;
    const Lanes limit = Lanes(p.mu_r, p.mu_theta * in.r_min) * std::fabs(fn);  // N, N m
    const double m_limit = limit[1];
    // c_theta left to the implicit phase (ContactInput::implicit_moment_dashpot).
    const double c_theta = in.implicit_moment_dashpot ? 0.0 : p.c_theta;  // N m s/rad
    const auto [f, m] = capped_springs({h.fr, h.m}, {p.k_r, p.k_theta}, inc, -Lanes(p.c_r, c_theta) * rate, limit);
    h.fr = f.spring;
    h.m = m.spring;
    RollingResult r;
    r.m_limit = m_limit;
    r.fr = f.total;
    r.m = m.total;
    r.work_plastic = -0.5 * (f_old + f.spring) * f.plastic - 0.5 * (m_old + m.spring) * m.plastic;
    r.work_visc = -f.dash * du - m.dash * dtheta;
    if (p.f_r_tangential) {
      // At the contact point f_r does work through the slip, f_r v_s dt,
      // not f_r v_r dt (the conjugate form's). The spring still stores
      // -<f> (du - plastic) and the dashpot's force is f.dash, so: the
      // dashpot dissipates -f.dash ds, and the rest of -<f> ds that the
      // spring did not store is booked with the plastic part, -<f>
      // (plastic + ds - du). In pure rolling (ds = 0) that is <f> (du -
      // plastic) = -(the spring's gain): negative, energy the law made.
      const double ds = in.vs * in.dt;  // m
      r.work_plastic -= 0.5 * (f_old + f.spring) * (ds - du);
      r.work_visc += f.dash * (du - ds);
    }
    return r;
  }
  // Whether the composed law adds f_r to f_t (ContactLaw::eval) instead of
  // returning it as the generalised force of v_r.
  static bool acts_tangentially(const Params& p) { return p.f_r_tangential; }
  static double energy(const Params& p, const History& h, double, const ContactInput&) {
    return (p.k_r > 0.0 ? 0.5 * h.fr * h.fr / p.k_r : 0.0) + (p.k_theta > 0.0 ? 0.5 * h.m * h.m / p.k_theta : 0.0);
  }
  // f_r's spring acts through torques rho f_r / 2: k_r rho^2 / 4 per body.
  // At the contact point (f_r_tangential) it is a tangential force spring
  // instead: k_r and c_r join k_s and c_s (tangential_stiffness,
  // tangential_damping), which the step estimate also takes with the arm
  // rho^2 for the rotation (core/world_time_step.cpp). Both bound what it
  // does: its force follows U_r, whose rate is at most rho w / 2 per body
  // (v_c . t / 2 on a wall), and acts with the arm rho.
  static double rotational_stiffness(const Params& p, double, const ContactInput& in) {
    return p.f_r_tangential ? p.k_theta : p.k_theta + 0.25 * p.k_r * in.r_min * in.r_min;
  }
  static double rotational_damping(const Params& p, double, const ContactInput& in) {
    return p.f_r_tangential ? p.c_theta : p.c_theta + 0.25 * p.c_r * in.r_min * in.r_min;
  }
  static double tangential_stiffness(const Params& p) { return p.f_r_tangential ? p.k_r : 0.0; }
  static double tangential_damping(const Params& p) { return p.f_r_tangential ? p.c_r : 0.0; }
  // c_theta, 003 Table 2's stiff dashpot (1 N m s/rad on 5 mm discs: C dt / I
  // ~ 20 at the springs' step), is the one the implicit phase can take.
  static double moment_dashpot(const Params& p) { return p.c_theta; }
};

using IwashitaOdaLaw = ContactLaw<LinearNormal, CoulombTangential, IwashitaOdaRolling>;
using RRLinearLaw = ContactLaw<LinearNormal, CoulombTangential, RRLinearRolling>;
using RollingFrictionLaw = ContactLaw<LinearNormal, CoulombTangential, RollingFrictionRolling>;

}  // namespace sb
