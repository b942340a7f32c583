// `shearband stability [--fast] [--out table.md]`: deliberately hard scenes
// (issue 14), each run at the engine's own time step, and what became of
// each: run stably with its energy ledger balanced, or stopped, before
// running or as soon as the trouble showed, with a message naming the cause
// and the fix (README.md "Design: Principles": stability is measured, bad
// input gets a clear error). The scenes are in stability_scenes.cpp;
// cases/verification/stability.md holds the table and what each row shows.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sb::cases {

struct StabilityOptions {
  bool fast = false;  // the small sizes ctest runs (tests/test_stability.cpp)
  std::string out;    // also write the table here ("": stdout only)
};

// A run counts as stable when its ledger's balance stays below this share
// of the energy put in (boundary and body work plus the energy present when
// tracking began): contacts that form and break cost the ledger a little
// (core/energy_ledger.h), an instability a lot.
inline constexpr double kStableResidual = 0.01;  // -

// What one scene did.
struct SceneOutcome {
  std::string name;        // short, as the table names it
  std::string what;        // the scene in one line, with its source
  bool stopped = false;    // an InputError, InstabilityError or CaseError ended it
  std::int64_t steps = 0;  // steps taken (0: stopped before the first)
  double dt_ratio = 0.0;   // -, dt / critical-step estimate at the end (0: no step was chosen)
  double residual = -1.0;  // -, |ledger balance| / energy put in (< 0: no ledger ran)
  double residual_signed = 0.0;  // -, the ledger balance / energy put in: > 0 energy lost, < 0 energy made
  // The residual of a twin run where the scene's ledger cannot balance by
  // construction (a law whose stored energy changes without work, the
  // rolling-arm scene's Bardet-Huang k_r), run without that term (< 0: none).
  double twin_residual = -1.0;
  bool negative_dissipation = false;  // a dissipation of the ledger came out below -kStableResidual of the input
  std::string diagnosis;   // the error's message when stopped; otherwise what the engine adapted, if anything
  // Stable: not stopped, no dissipation negative, and a balanced ledger, or
  // one that loses energy (an instability makes it) whose twin balances.
  bool stable() const {
    if (stopped || negative_dissipation || !(residual >= 0.0)) return false;
    if (residual < kStableResidual) return true;
    return residual_signed > 0.0 && twin_residual >= 0.0 && twin_residual < kStableResidual;
  }
};

// Every scene, in the order of issue 14.
std::vector<SceneOutcome> run_stability(bool fast);

// The outcomes as a Markdown table, one row per scene.
std::string stability_table(const std::vector<SceneOutcome>& outcomes);

// The command: runs, prints the table, writes it to o.out if given.
// Returns 0 when every scene was stable or stopped with a diagnosis.
int stability_command(const StabilityOptions& o);

}  // namespace sb::cases
