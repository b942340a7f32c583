// The stability command's runner and table (stability.h); the scenes are
// in stability_scenes.cpp.
#include "cases/app/stability.h"

#include "cases/app/stability_scenes.h"
#include "cases/input/case_reader.h"
#include "cases/outputs/output.h"
#include "core/energy_ledger.h"
#include "core/errors.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>

namespace sb::cases {

namespace {

// --fast: the sizes ctest runs, about 100 bodies and 2,000 steps a scene;
// the full run four times the bodies and steps.
constexpr SceneSize kFast{10, 10, 2000};
constexpr SceneSize kFull{20, 20, 8000};

// A table cell holds no '|' or line break.
std::string cell(std::string s) {
  for (char& c : s)
    if (c == '|' || c == '\n') c = c == '|' ? '/' : ' ';
  return s;
}

}  // namespace

void run_tracked(SceneOutcome& o, const SceneSize& size, const std::function<SceneWorld()>& build) {
  std::unique_ptr<World> w;
  auto stop = [&](const char* kind, const std::exception& e) {
    o.stopped = true;
    o.diagnosis = std::string(kind) + e.what();
  };
  try {
    SceneWorld s = build();
    w = std::move(s.world);
    if (s.prepare) s.prepare(*w);
    w->track_work(true);
    EnergyLedger ledger;
    for (std::int64_t i = 0; i < size.steps; ++i) {
      w->step();
      ledger.add(w->step_work());
    }
    // The energy put in: boundary and body work, and what the scene held
    // when tracking began (a prepared packing's springs and motion).
    const double in = ledger.W_boundary + ledger.W_body + ledger.E_0;  // J
    o.residual_signed = in > 0.0 ? ledger.balance() / in : (ledger.balance() == 0.0 ? 0.0 : ledger.balance() * INFINITY);
    o.residual = std::fabs(o.residual_signed);
    // A balanced ledger can still hide energy made from nothing: a
    // dissipation that came out negative (a spring given energy no motion
    // paid for, booked as negative plastic work) balances it exactly.
    o.negative_dissipation = false;
    std::ostringstream neg;
    const double tol = kStableResidual * in;  // J
    for (const auto& [name, value] : {std::pair<const char*, double>{"D_slip", ledger.D_slip},
                                      {"D_roll", ledger.D_roll},
                                      {"D_damp", ledger.D_damp},
                                      {"D_visc", ledger.D_visc}})
      if (value < -tol) {
        o.negative_dissipation = true;
        neg << (neg.tellp() > 0 ? ", " : "") << name << " = " << format_number("%.3g", value) << " J";
      }
    std::vector<std::string> notes;
    if (o.negative_dissipation)
      notes.push_back("energy made from nothing: " + neg.str() + " (negative dissipation against " + format_number("%.3g", in) +
                      " J put in), a contact law's bookkeeping or update is wrong");
    const World::DampedInertia d = w->damped_inertia();
    if (d.translational + d.rotational > 0) {
      std::ostringstream m;
      m << "ran with raised inertia (dashpots the step cannot carry, core/world_time_step.cpp):";
      if (d.rotational > 0)
        m << " " << d.rotational << " bodies' rotational inertia up to x" << format_number("%.3g", d.max_inertia_factor);
      if (d.translational > 0)
        m << (d.rotational > 0 ? "," : "") << " " << d.translational << " bodies' mass up to x"
          << format_number("%.3g", d.max_mass_factor);
      notes.push_back(m.str());
    }
    if (w->settings().implicit_dashpots && w->profile().steps > 0)
      notes.push_back("moment dashpots solved implicitly (core/world_dashpots.cpp) at dt = " +
                      format_number("%.3g", w->dt()) + " s, " +
                      format_number("%.3g", static_cast<double>(w->profile().dashpot_iterations) /
                                                static_cast<double>(w->profile().steps)) +
                      " solver iterations a step");
    for (const std::string& n : notes) o.diagnosis += (o.diagnosis.empty() ? "" : "; ") + n;
  } catch (const InputError& e) {
    stop("invalid input: ", e);
  } catch (const InstabilityError& e) {
    stop("instability: ", e);
  } catch (const CaseError& e) {
    stop("case error: ", e);
  }
  if (w) {
    o.steps = w->step_index();
    if (w->critical_dt() > 0.0) o.dt_ratio = w->dt() / w->critical_dt();
  }
}

std::vector<SceneOutcome> run_stability(bool fast) {
  const SceneSize size = fast ? kFast : kFull;
  std::vector<SceneOutcome> out;
  for (const Scene& s : stability_scenes()) {
    SceneOutcome o;
    o.name = s.name;
    o.what = s.what;
    s.run(o, size);
    out.push_back(std::move(o));
  }
  return out;
}

std::string stability_table(const std::vector<SceneOutcome>& outcomes) {
  std::ostringstream t;
  t << "| # | scene | result | steps | dt / dt_estimate | energy residual | diagnosis |\n";
  t << "|---|---|---|---|---|---|---|\n";
  int k = 0;
  for (const SceneOutcome& o : outcomes) {
    const std::string result = o.stopped ? (o.steps == 0 ? "stopped before the first step" : "stopped")
                               : o.stable() ? (o.residual < kStableResidual ? "stable" : "stable (see diagnosis)")
                               : o.negative_dissipation ? "ran, energy made from nothing"
                                                        : "ran, ledger not balanced";
    t << "| " << ++k << " | " << cell(o.name) << " | " << result << " | " << o.steps << " | "
      << (o.dt_ratio > 0.0 ? format_number("%.3f", o.dt_ratio) : "-") << " | "
      << (o.residual >= 0.0 ? format_number("%.2e", o.residual) : "-") << " | " << (o.diagnosis.empty() ? "-" : cell(o.diagnosis))
      << " |\n";
  }
  return t.str();
}

int stability_command(const StabilityOptions& opts) {
  const std::vector<SceneOutcome> outcomes = run_stability(opts.fast);
  const std::string table = stability_table(outcomes);
  std::fputs(table.c_str(), stdout);
  if (!opts.out.empty()) write_atomic(opts.out, table);
  for (const SceneOutcome& o : outcomes)
    if (!o.stable() && !(o.stopped && !o.diagnosis.empty())) return 1;
  return 0;
}

}  // namespace sb::cases
