// The contact laws a scene can choose, and their per-material-pair tables.
//
// A scene picks one law for all its contacts (README.md "Design": one instantiation,
// chosen once); the parameters vary per pair of materials (grain-grain,
// grain-wall, grain-membrane, ...) through a small table looked up in the
// contact loop. The run-time choice is a std::variant visited once per step,
// outside the contact loop.
#pragma once

#include "core/contact_law.h"
#include "core/errors.h"
#include "core/rolling_laws.h"

#include <string>
#include <variant>
#include <vector>

namespace sb {

template <class Law>
struct LawTable {
  using LawType = Law;
  using Params = typename Law::Params;
  int n_materials = 1;
  std::vector<Params> params;  // [a * n_materials + b], symmetric

  LawTable() : params(1) {}
  LawTable(int n, const Params& fill) : n_materials(n), params(static_cast<std::size_t>(n * n), fill) {}
  const Params& at(int a, int b) const { return params[static_cast<std::size_t>(a * n_materials + b)]; }
  void set(int a, int b, const Params& p) {
    if (a < 0 || b < 0 || a >= n_materials || b >= n_materials)
      throw InputError("contact table: material index out of range");
    params[static_cast<std::size_t>(a * n_materials + b)] = p;
    params[static_cast<std::size_t>(b * n_materials + a)] = p;
  }
};

// The one list of the laws a scene can choose. Everything else follows
// from it: the variant below, the case file's contact.law names (each law's
// Rolling::kNames), the keys the case reader reads (each part's kNumbers,
// kSwitches), validation, the checkpoint's field lists (each part's
// Params::fields(), History::fields()), the benchmark's --law and its
// parameters (the keys' examples). A new law is a new rolling part in
// core/rolling_laws.h and one more entry here.
template <class... L>
struct LawList {
  using Table = std::variant<LawTable<L>...>;
  // Calls f.template operator()<Law>() for each law, in order.
  template <class F>
  static void each(F&& f) {
    (f.template operator()<L>(), ...);
  }
};
using Laws = LawList<LinearLaw, IwashitaOdaLaw, RRLinearLaw, RollingFrictionLaw>;
using AnyLawTable = Laws::Table;

// Every contact.law name, in list order (a law may have several).
inline std::vector<std::string> law_names() {
  std::vector<std::string> names;
  Laws::each([&]<class L>() {
    for (const char* n : L::kNames) names.emplace_back(n);
  });
  return names;
}
// The names of the law a table holds: "rrlinear (or moment_transfer)".
inline std::string law_label(const AnyLawTable& t) {
  return std::visit(
      [](const auto& table) {
        using L = typename std::decay_t<decltype(table)>::LawType;
        std::string s = L::kNames[0];
        for (std::size_t i = 1; i < L::kNames.size(); ++i) s += (i == 1 ? " (or " : ", ") + std::string(L::kNames[i]);
        return L::kNames.size() > 1 ? s + ")" : s;
      },
      t);
}
// Calls f.template operator()<Law>() for the law named `name`; false if no
// law has that name.
template <class F>
bool with_law_named(const std::string& name, F&& f) {
  bool found = false;
  Laws::each([&]<class L>() {
    for (const char* n : L::kNames)
      if (!found && name == n) {
        found = true;
        f.template operator()<L>();
      }
  });
  return found;
}

// PFC2D's series rule for per-body stiffnesses: k = k1*k2/(k1 + k2).
inline double series_stiffness(double k1, double k2) { return k1 * k2 / (k1 + k2); }

// Stiffnesses of a pair, for the time-step estimate.
struct PairStiffness {
  double kn = 0.0;  // N/m
  double ks = 0.0;  // N/m
  double kr = 0.0;  // N m/rad (rolling), 0 if none
  double cn = 0.0;  // N s/m, normal dashpot
  double cs = 0.0;  // N s/m, tangential dashpot
  double cr = 0.0;  // N m s/rad, rolling dashpots
};

// in: the contact's geometry (r_eff, r_min) and masses (inv_m_sum,
// inv_i_sum); fn: its normal force.
template <class Law>
PairStiffness stiffness_of(const typename Law::Params& p, double fn, const ContactInput& in) {
  using R = typename Law::RollingPart;
  PairStiffness k{p.normal.kn, p.tangential.ks, 0.0, Law::NormalPart::damping(p.normal, in.inv_m_sum),
                  Law::TangentialPart::damping(p.tangential, in.inv_m_sum), 0.0};
  if constexpr (R::kActive) {
    k.ks += R::tangential_stiffness(p.rolling);
    if constexpr (requires { R::tangential_damping(p.rolling); }) k.cs += R::tangential_damping(p.rolling);
    k.kr = R::rotational_stiffness(p.rolling, fn, in);
    k.cr = R::rotational_damping(p.rolling, fn, in);
  }
  return k;
}

// Rejects parameters no run can use (InputError naming the pair).
template <class Law>
void validate(const LawTable<Law>& t) {
  for (int a = 0; a < t.n_materials; ++a)
    for (int b = 0; b < t.n_materials; ++b) {
      const auto& p = t.at(a, b);
      Law::validate(p, "contact law, materials (" + std::to_string(a) + ", " + std::to_string(b) + "): ");
    }
}

}  // namespace sb
