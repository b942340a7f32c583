// The shearing stage of the biaxial test (stage 4 of biaxial_run.cpp):
// the references at its start, one record per record_every steps (a row of
// series.csv, the outputs, the track), the loop to the final strain, and
// the summary. Split from biaxial_run.cpp.
#include "analysis/critical_state.h"
#include "analysis/series.h"
#include "cases/outputs/biaxial_series.h"
#include "cases/outputs/checkpoint_json.h"
#include "cases/outputs/output.h"
#include "cases/outputs/progress.h"
#include "cases/outputs/state_hash.h"
#include "cases/protocols/biaxial_run.h"
#include "cases/protocols/stop_request.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <sstream>
#include <variant>

namespace sb::cases {

namespace {

// The strain rate from a target inertial number I = eps_dot d50
// sqrt(rho / p) (002 Eq. 2) takes p at least this: a specimen that carries
// no stress yet still gets a finite rate.
constexpr double kMinPressureForRate = 1.0;  // Pa

// The largest unbalanced ratio is taken once half the ramp is done: the
// platens' start shakes the specimen, which is not the quasi-static state
// the figure is meant to vouch for.
constexpr double kUnbalancedFromRamp = 0.5;  // - of shear.ramp_strain

// The residual state: the mean over the records of the last 10% of the
// final axial strain.
constexpr double kResidualFrom = 0.9;  // - of shear.final_strain

// 002 §5 turning points count when they exceed three times the series' own
// record-to-record noise (analysis/series.h noise_level): small specimens
// fluctuate by percents of p.
constexpr double kTurnOverNoise = 3.0;  // -

// Quasi-static or not (summary.json "quasi_static", and a warning on
// stderr). The inertial number I = eps_dot d50 sqrt(rho / p) (002 Eq. 2)
// must stay below 1e-3, 002 §2's limit for a quasi-static test (after da
// Cruz et al. 2005: the stress ratio then depends on I by less than ~1%).
// The unbalanced-force ratio (mean |net force| over mean contact force)
// must stay below 0.05, five times the 0.01 that preparation ends at: a
// dense specimen sheared quasi-statically keeps 0.01-0.035 (the quick case
// at I = 7.5e-4); above it the grains' accelerations carry a visible part
// of the forces. Both are counted from half the ramp on, like the largest
// unbalanced ratio.
constexpr double kQuasiStaticInertial = 1e-3;    // -
constexpr double kQuasiStaticUnbalanced = 0.05;  // -

// How often (steps) the loop offers a progress line; the line itself comes
// at most every output.progress_every seconds (cases/outputs/progress.h).
constexpr std::int64_t kProgressEverySteps = 512;

// The imperfections as circles (a polygon: the circle about its vertices'
// mean through its farthest vertex), for "does the band pass through them".
std::vector<Circle> region_circles(const BiaxialCase& c) {
  std::vector<Circle> regions;
  for (const Region& r : c.hex.regions) {
    if (r.shape == Region::Shape::circle) {
      regions.push_back(r.circle);
      continue;
    }
    Vec2 centre(0.0, 0.0);
    for (const Vec2& v : r.polygon) centre += v / static_cast<double>(r.polygon.size());
    double rad = 0.0;
    for (const Vec2& v : r.polygon) rad = std::max(rad, (v - centre).norm());
    regions.push_back({centre, rad});
  }
  return regions;
}

}  // namespace

// What the records of a shear keep: the peaks, the per-record track for the
// residual state and the critical-state measures (002 §5-6), and the
// largest inertial number and unbalanced ratio.
struct BiaxialRun::ShearTrack {
  double peak_q = -std::numeric_limits<double>::infinity();  // Pa
  double peak_q_strain = 0.0;                                 // -
  double peak_ratio = -std::numeric_limits<double>::infinity();  // -
  double peak_ratio_strain = 0.0;                                // -
  double max_inertial = 0.0, max_unbalanced = 0.0;               // -
  std::vector<double> axial, p, q, ratio, ev, porosity, fabric;  // -, Pa, Pa, -, -, -, -
  std::vector<double> inertial, unbalanced;                       // -, per record (0 before half the ramp)
  World::DampedInertia raised;  // the most raised at any record (core/world_time_step.cpp, "Dashpots")

  void add(const State& s, double axial_strain, double volumetric_strain, double ramp_strain) {
    if (s.stress.q > peak_q) {
      peak_q = s.stress.q;
      peak_q_strain = axial_strain;
    }
    if (s.stress.stress_ratio > peak_ratio) {
      peak_ratio = s.stress.stress_ratio;
      peak_ratio_strain = axial_strain;
    }
    axial.push_back(axial_strain);
    p.push_back(s.stress.p);
    q.push_back(s.stress.q);
    ratio.push_back(s.stress.stress_ratio);
    ev.push_back(volumetric_strain);
    porosity.push_back(s.porosity);
    fabric.push_back(s.fabric_deviator);
    max_inertial = std::max(max_inertial, s.inertial);
    const bool past_ramp = axial_strain > kUnbalancedFromRamp * ramp_strain;
    if (past_ramp) max_unbalanced = std::max(max_unbalanced, s.unbalanced);
    inertial.push_back(past_ramp ? s.inertial : 0.0);
    unbalanced.push_back(past_ramp ? s.unbalanced : 0.0);
  }
  void add(const World::DampedInertia& d) {
    raised.translational = std::max(raised.translational, d.translational);
    raised.rotational = std::max(raised.rotational, d.rotational);
    raised.max_mass_factor = std::max(raised.max_mass_factor, d.max_mass_factor);
    raised.max_inertia_factor = std::max(raised.max_inertia_factor, d.max_inertia_factor);
  }
};

// The state of a shear in progress.
struct BiaxialRun::Shearing {
  Shearing(const BiaxialCase& c, const RunOptions& opts)
      : outputs(c.outputs, opts.out, c.info), progress(opts.quiet, c.output.progress_every) {}
  // The energy ledger opens at the reference step, so the first row of
  // series.csv already holds E_0 (stored and kinetic energy at the start).
  EnergyLedger ledger;
  BiaxialOutputs outputs;
  SeriesWriter series;
  Progress progress;
  State s0;    // at the start of shearing
  State last;  // at the last record
  ShearTrack track;
  double axial = 0.0;            // -, axial strain now
  std::int64_t start_step = 0;   // the step index at the first shearing step
  // The platens' mean axial force every step and at the records: a peak
  // the records miss (one every output.record_every steps) shows as the
  // first above the second (peak_between_records in shear_summary).
  double platen_force_peak = 0.0;           // N, every step
  double platen_force_peak_strain = 0.0;    // -
  double platen_force_peak_recorded = 0.0;  // N, at the records
};

namespace {

// A record interval whose records see a platen force peak this much below
// the every-step one is reported (summary.json peak_between_records) and
// warned about. Where the force peaks with the stress (003's lattices) the
// reported peak is then low by about as much: a record every 2000 steps at
// I = 1e-3 missed 23%. Where the force still rises at the end (001's
// membrane specimen, 1.5% between records at 9.4%) it is the series'
// extremes that are missed, not the peak of summary.json; the warning says
// both. 1%: issue 14's "within 1% of converged".
constexpr double kPeakMissedShare = 0.01;  // -

}  // namespace

nlohmann::json BiaxialRun::shear() {
  Shearing sh(c_, opts_);
  if (!shear_resume_.is_null()) {
    restore_shear(sh, shear_resume_);  // a checkpoint's (biaxial_checkpoint.cpp)
    shear_resume_ = nullptr;
  } else {
    begin_shear(sh);
    record(sh);
    sh.start_step = world_.step_index();
  }
  shear_steps(sh);
  sh.series.commit();
  return shear_summary(sh);
}

// References at the start of shearing: the ledger and the reference state
// (contacts recorded at this step), h0, a0, w0, the strain rate; then the
// outputs and series.csv with its header.
void BiaxialRun::begin_shear(Shearing& sh) {
  // The stored energy is read at the records only (step_recording), by the
  // ledger and by nothing else while the dissipation maps track work.
  world_.elastic_energy_every_step(false);
  if (c_.energy) world_.track_work(true);
  step_recording();
  if (c_.energy) sh.ledger.add(world_.step_work());
  sh.s0 = measure();
  const State& s0 = sh.s0;
  h0_ = s0.height;
  a0_ = s0.area;
  w0_ = s0.width;
  strain_rate_ = c_.shear.strain_rate > 0.0 ? c_.shear.strain_rate
                                            : c_.shear.inertial_number / c_.d50 *
                                                  std::sqrt(std::max(s0.stress.p, kMinPressureForRate) / c_.density);
  ramp_time_ = c_.shear.ramp_strain / strain_rate_;
  shear_t0_ = world_.time();
  shearing_ = true;

  double friction = 0.0;
  std::visit([&friction](const auto& t) { friction = t.at(kGrain, kGrain).tangential.mu; }, c_.law);
  sh.outputs.begin(world_, specimen_.grains, friction, region_circles(c_));
  std::vector<std::string> columns = series_header(c_.energy);
  const auto extra = sh.outputs.columns();
  columns.insert(columns.end(), extra.begin(), extra.end());
  sh.series = SeriesWriter(opts_.out / "series.csv", columns);
  sh.last = s0;
}

SeriesRow BiaxialRun::series_row(const State& s, double axial, const EnergyLedger& ledger) const {
  SeriesRow r;
  r.step = static_cast<double>(world_.step_index());
  r.time = world_.time() - shear_t0_;
  r.axial_strain = axial;
  r.lateral_strain = (w0_ - s.width) / w0_;
  r.volumetric_strain = (a0_ - s.area) / a0_;
  r.sxx = s.stress.sigma(0, 0);
  r.syy = s.stress.sigma(1, 1);
  r.sxy = s.stress.sigma(0, 1);
  r.sigma1 = s.stress.sigma1;
  r.sigma3 = s.stress.sigma3;
  r.q = s.stress.q;
  r.p = s.stress.p;
  r.stress_ratio = s.stress.stress_ratio;
  r.sigma_axial_platen = s.sigma_platen;
  r.sigma_lateral_boundary = s.sigma_lateral;
  r.porosity = s.porosity;
  r.void_ratio = s.porosity / (1.0 - s.porosity);
  r.coordination = s.coordination;
  r.inertial_number = s.inertial;
  r.unbalanced_ratio = s.unbalanced;
  r.energy = ledger;
  r.wall_s = wall_time();
  r.sxx_pp = s.stress_pp.sigma(0, 0);
  r.syy_pp = s.stress_pp.sigma(1, 1);
  r.sxy_pp = s.stress_pp.sigma(0, 1);
  return r;
}

// One record (contacts recorded at this step): a row of series.csv with
// the outputs' columns, and the track.
void BiaxialRun::record(Shearing& sh) {
  sh.platen_force_peak_recorded = std::max(sh.platen_force_peak_recorded, platen_force());
  const State s = measure();
  sh.last = s;
  std::vector<double> row = series_values(series_row(s, sh.axial, sh.ledger), c_.energy);
  const auto values = sh.outputs.record(world_, sh.axial, s.stress.q, s.stress.stress_ratio);
  row.insert(row.end(), values.begin(), values.end());
  sh.series.row(row);
  sh.track.add(s, sh.axial, (a0_ - s.area) / a0_, c_.shear.ramp_strain);
  sh.track.add(world_.damped_inertia());
}

namespace {

// The axial-strain ranges [from, to] of the runs of records whose value
// exceeds `limit`, and the largest value.
nlohmann::json ranges_above(const std::vector<double>& strain, const std::vector<double>& value, double limit) {
  nlohmann::json ranges = nlohmann::json::array();
  const double largest = value.empty() ? 0.0 : *std::max_element(value.begin(), value.end());
  std::size_t i = 0;
  while (i < value.size()) {
    if (!(value[i] > limit)) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < value.size() && value[i] > limit) ++i;
    ranges.push_back({strain[start], strain[i - 1]});
  }
  return {{"limit", limit}, {"max", largest}, {"axial_strain_ranges", ranges}};
}

std::string describe_ranges(const char* what, const nlohmann::json& r) {
  std::ostringstream m;
  m << what << " above " << r["limit"].get<double>() << " (max " << std::setprecision(3) << r["max"].get<double>()
    << ") at axial strain" << std::fixed << std::setprecision(2);
  for (const auto& range : r["axial_strain_ranges"])
    m << " " << 100 * range[0].get<double>() << "-" << 100 * range[1].get<double>() << "%";
  return m.str();
}

}  // namespace

// summary.json "quasi_static" (thresholds at kQuasiStaticInertial): the
// strain ranges where the run was not, and one warning line on stderr.
nlohmann::json BiaxialRun::quasi_static_report(const ShearTrack& track) const {
  const nlohmann::json inertial = ranges_above(track.axial, track.inertial, kQuasiStaticInertial);
  const nlohmann::json unbalanced = ranges_above(track.axial, track.unbalanced, kQuasiStaticUnbalanced);
  const bool ok = inertial["axial_strain_ranges"].empty() && unbalanced["axial_strain_ranges"].empty();
  if (!ok) {
    // Appended piece by piece: g++ 12 warns (-Wstringop-overflow, a false
    // positive) on " " + std::string + ";" here.
    std::string m = "warning: the shearing was not quasi-static:";
    for (const auto& [what, r] : {std::pair{"inertial number", &inertial}, std::pair{"unbalanced-force ratio", &unbalanced}})
      if (!(*r)["axial_strain_ranges"].empty()) {
        m += ' ';
        m += describe_ranges(what, *r);
        m += ';';
      }
    m += " lower shear.inertial_number (or shear.strain_rate) for a quasi-static answer (summary.json \"quasi_static\")";
    std::fprintf(stderr, "%s\n", m.c_str());
  }
  return {{"ok", ok}, {"inertial_number", inertial}, {"unbalanced_ratio", unbalanced}};
}

// Steps to the final axial strain, a record every output.record_every
// steps, and one last recorded step at the end.
void BiaxialRun::shear_steps(Shearing& sh) {
  const std::int64_t every = c_.output.record_every;
  while (sh.axial < c_.shear.final_strain) {
    const bool rec = (world_.step_index() + 1 - sh.start_step) % every == 0;
    if (rec) {
      world_.record_contacts_next_step();
      world_.measure_elastic_next_step();
    }
    world_.step();
    if (c_.energy) sh.ledger.add(world_.step_work());
    const double h = y_top() - y_bottom();
    sh.axial = (h0_ - h) / h0_;
    current_rate_ = (world_.walls().vel[static_cast<std::size_t>(box().bottom)].y() -
                     world_.walls().vel[static_cast<std::size_t>(box().top)].y()) /
                    h0_;
    if (const double f = platen_force(); f > sh.platen_force_peak) {
      sh.platen_force_peak = f;
      sh.platen_force_peak_strain = sh.axial;
    }
    if (rec) record(sh);
    if (world_.step_index() % kProgressEverySteps == 0) {
      std::ostringstream m;
      m << "axial strain " << 100 * sh.axial << "%, q " << sh.last.stress.q / 1e3 << " kPa";
      sh.progress.update("shear", sh.axial / c_.shear.final_strain, world_.step_index(), m.str());
    }
    // After the step and its record: a checkpoint holds whole steps.
    const bool stop = stop_requested(world_.step_index());
    if (stop || checkpoint_due(world_.step_index() - sh.start_step)) {
      const nlohmann::json state = shear_state(sh);
      if (stop) {
        sh.series.copy_to_final();  // series.csv: the records so far, complete
        stop_on_request(&state);
      }
      write_checkpoint(&state);
    }
  }
  world_.record_contacts_next_step();
  world_.measure_elastic_next_step();
  world_.step();
  if (c_.energy) sh.ledger.add(world_.step_work());
  sh.axial = (h0_ - (y_top() - y_bottom())) / h0_;
  record(sh);
}

// summary.json's shearing part: peak, residual, initial and final states,
// 002 §5's turning point, counts, the state hash, the outputs' part and
// the energy ledger.
nlohmann::json BiaxialRun::shear_summary(Shearing& sh) {
  const ShearTrack& track = sh.track;
  const State& s0 = sh.s0;
  const State& last = sh.last;
  const double axial = sh.axial;
  std::vector<std::size_t> tail;  // the records of the residual state
  for (std::size_t i = 0; i < track.axial.size(); ++i)
    if (track.axial[i] > kResidualFrom * c_.shear.final_strain) tail.push_back(i);
  double res_q = 0.0, res_ratio = 0.0, res_por = 0.0;
  for (const std::size_t i : tail) {
    res_q += track.q[i] / static_cast<double>(tail.size());
    res_ratio += track.ratio[i] / static_cast<double>(tail.size());
    res_por += track.porosity[i] / static_cast<double>(tail.size());
  }
  nlohmann::json j;
  j["peak"] = {{"q", track.peak_q},
               {"axial_strain_at_peak_q", track.peak_q_strain},
               {"stress_ratio", track.peak_ratio},
               {"axial_strain_at_peak_stress_ratio", track.peak_ratio_strain}};
  j["residual"] = {{"q", res_q}, {"stress_ratio", res_ratio}, {"porosity", res_por}, {"rows", tail.size()}};
  // Did the records see the peak? The platens' force is known every step.
  const double missed = sh.platen_force_peak > 0.0 ? 1.0 - sh.platen_force_peak_recorded / sh.platen_force_peak : 0.0;
  j["peak_between_records"] = {{"platen_force_peak_n", sh.platen_force_peak},
                               {"axial_strain", sh.platen_force_peak_strain},
                               {"platen_force_peak_recorded_n", sh.platen_force_peak_recorded},
                               {"missed_share", missed},
                               {"missed", missed > kPeakMissedShare}};
  if (missed > kPeakMissedShare)
    std::fprintf(stderr,
                 "warning: between records the platens' axial force rose to %.4g N (axial strain %.3g%%), %.3g%% "
                 "above the highest recorded (%.4g N): the records miss that much of the force's extremes, and of "
                 "the peak if it lies there; lower output.record_every (now %lld steps) to see it\n",
                 sh.platen_force_peak, 100.0 * sh.platen_force_peak_strain, 100.0 * missed / (1.0 - missed),
                 sh.platen_force_peak_recorded, static_cast<long long>(c_.output.record_every));
  j["initial"] = {{"porosity", s0.porosity}, {"coordination", s0.coordination}, {"sxx", s0.stress.sigma(0, 0)},
                  {"syy", s0.stress.sigma(1, 1)}, {"width", s0.width}, {"height", s0.height}};
  j["final"] = {{"porosity", last.porosity},
                {"axial_strain", axial},
                {"q", last.stress.q},
                {"coordination", last.coordination},
                {"p", last.stress.p},
                {"void_ratio", last.porosity / (1.0 - last.porosity)},
                {"stress_ratio", last.stress.stress_ratio},
                {"fabric_deviator", last.fabric_deviator}};
  j["initial"]["p"] = s0.stress.p;
  j["initial"]["void_ratio"] = s0.porosity / (1.0 - s0.porosity);
  j["initial"]["fabric_deviator"] = s0.fabric_deviator;
  // 002 §5: the phase transformation of a constant-volume run (dp = 0, the
  // first minimum of p) and the characteristic state of a drained one
  // (d eps_v = 0, the first maximum of the contraction), with the state
  // there.
  auto state_at = [&track](const TurningPoint& t) {
    const auto i = static_cast<std::size_t>(t.index);
    return nlohmann::json{{"axial_strain", t.x},
                          {"p", track.p[i]},
                          {"q", track.q[i]},
                          {"stress_ratio", track.ratio[i]},
                          {"void_ratio", track.porosity[i] / (1.0 - track.porosity[i])},
                          {"volumetric_strain", track.ev[i]},
                          {"fabric_deviator", track.fabric[i]}};
  };
  if (c_.shear.mode == ShearMode::kConstantVolume) {
    const double tol = kTurnOverNoise * noise_level(track.p);
    const auto pt = phase_transformation(track.axial, track.p, tol);
    j["phase_transformation"] = pt ? state_at(*pt) : nlohmann::json(nullptr);
    j["phase_transformation_tolerance_pa"] = tol;
  } else {
    const double tol = kTurnOverNoise * noise_level(track.ev);
    const auto cs = characteristic_state(track.axial, track.ev, tol);
    j["characteristic_state"] = cs ? state_at(*cs) : nlohmann::json(nullptr);
    j["characteristic_state_tolerance"] = tol;
  }
  j["strain_rate"] = strain_rate_;
  j["max_inertial_number"] = track.max_inertial;
  j["max_unbalanced_ratio"] = track.max_unbalanced;
  j["quasi_static"] = quasi_static_report(track);
  j["damped_inertia"] = {{"bodies_mass_raised", track.raised.translational},
                         {"bodies_inertia_raised", track.raised.rotational},
                         {"max_mass_factor", track.raised.max_mass_factor},
                         {"max_inertia_factor", track.raised.max_inertia_factor}};
  // Scaling changes the bodies' inertia (README.md "Dashpots and the time
  // step"): say so where the user looks, not only in the summary.
  if (track.raised.translational > 0 || track.raised.rotational > 0)
    std::fprintf(stderr,
                 "warning: world.scale_damped_inertia raised the mass of %lld and the inertia of %lld bodies (up to "
                 "x%.3g and x%.3g) to keep the springs' step: check the answer against world.implicit_dashpots or "
                 "the explicit step before reporting it\n",
                 static_cast<long long>(track.raised.translational), static_cast<long long>(track.raised.rotational),
                 track.raised.max_mass_factor, track.raised.max_inertia_factor);
  if (world_.settings().implicit_dashpots) {
    // How the moment dashpots were solved, over the whole run (core/world_dashpots.cpp).
    const StepProfile& p = world_.profile();
    const double steps = static_cast<double>(std::max<std::int64_t>(p.steps, 1));
    j["implicit_dashpots"] = {
        {"rows_per_step", static_cast<double>(p.dashpot_rows) / steps},
        {"held_at_cap_share", p.dashpot_rows > 0 ? static_cast<double>(p.dashpot_rows_held) / static_cast<double>(p.dashpot_rows) : 0.0},
        {"solves_per_step", static_cast<double>(p.dashpot_passes) / steps},
        {"iterations_per_step", static_cast<double>(p.dashpot_iterations) / steps},
        {"seconds", p.implicit_dashpots}};
  }
  j["steps"] = world_.step_index();
  j["shear_steps"] = world_.step_index() - sh.start_step;
  j["dt"] = world_.dt();
  j["grains"] = specimen_.grains.size();
  j["bodies"] = world_.bodies().size();
  j["state_hash"] = hex(state_hash(world_));
  sh.outputs.finish(world_, axial, j);
  if (c_.energy) {
    nlohmann::json e;
    for (const auto& f : energy_fields()) e[f.name] = sh.ledger.*f.value;
    e["E_0"] = sh.ledger.E_0;
    e["balance"] = sh.ledger.balance();
    j["energy"] = e;
  }
  return j;
}

// --- the shearing state of a run checkpoint (biaxial_checkpoint.cpp) ---------

namespace {

nlohmann::json state_json(const BiaxialRun::State& s) {
  return {s.height, s.width, s.area, checkpoint::of(s.stress), checkpoint::of(s.stress_pp), s.sigma_platen,
          s.sigma_lateral, s.porosity, s.coordination, s.unbalanced, s.inertial, s.fabric_deviator};
}
BiaxialRun::State state_of(const nlohmann::json& j) {
  BiaxialRun::State s;
  s.height = j.at(0).get<double>();
  s.width = j.at(1).get<double>();
  s.area = j.at(2).get<double>();
  s.stress = checkpoint::stress(j.at(3));
  s.stress_pp = checkpoint::stress(j.at(4));
  s.sigma_platen = j.at(5).get<double>();
  s.sigma_lateral = j.at(6).get<double>();
  s.porosity = j.at(7).get<double>();
  s.coordination = j.at(8).get<double>();
  s.unbalanced = j.at(9).get<double>();
  s.inertial = j.at(10).get<double>();
  s.fabric_deviator = j.at(11).get<double>();
  return s;
}

}  // namespace

// Everything shear_steps() and shear_summary() read that the world does
// not hold: the runner's shearing members, the references, the ledger, the
// track of the records, the peaks, how far series.csv got, the outputs'
// accumulators and saved states.
nlohmann::json BiaxialRun::shear_state(const Shearing& sh) const {
  const ShearTrack& t = sh.track;
  nlohmann::json track = {{"peak_q", t.peak_q},
                          {"peak_q_strain", t.peak_q_strain},
                          {"peak_ratio", t.peak_ratio},
                          {"peak_ratio_strain", t.peak_ratio_strain},
                          {"max_inertial", t.max_inertial},
                          {"max_unbalanced", t.max_unbalanced},
                          {"axial", t.axial},
                          {"p", t.p},
                          {"q", t.q},
                          {"ratio", t.ratio},
                          {"ev", t.ev},
                          {"porosity", t.porosity},
                          {"fabric", t.fabric},
                          {"inertial", t.inertial},
                          {"unbalanced", t.unbalanced},
                          {"raised", {t.raised.translational, t.raised.rotational, t.raised.max_mass_factor,
                                      t.raised.max_inertia_factor}}};
  return {{"runner",
           {{"side_integral", {side_integral_[0], side_integral_[1]}},
            {"strain_rate", strain_rate_},
            {"current_rate", current_rate_},
            {"ramp_time", ramp_time_},
            {"shear_t0", shear_t0_},
            {"h0", h0_},
            {"a0", a0_},
            {"w0", w0_}}},
          {"ledger", checkpoint::of(sh.ledger)},
          {"s0", state_json(sh.s0)},
          {"last", state_json(sh.last)},
          {"track", track},
          {"axial", sh.axial},
          {"start_step", sh.start_step},
          {"platen_force_peak", {sh.platen_force_peak, sh.platen_force_peak_strain, sh.platen_force_peak_recorded}},
          {"series", {{"bytes", sh.series.bytes_written()}, {"rows", sh.series.rows()}, {"columns", sh.series.columns()}}},
          {"outputs", sh.outputs.checkpoint()}};
}

void BiaxialRun::restore_shear(Shearing& sh, const nlohmann::json& j) {
  const nlohmann::json& r = j.at("runner");
  side_integral_[0] = r.at("side_integral").at(0).get<double>();
  side_integral_[1] = r.at("side_integral").at(1).get<double>();
  strain_rate_ = r.at("strain_rate").get<double>();
  current_rate_ = r.at("current_rate").get<double>();
  ramp_time_ = r.at("ramp_time").get<double>();
  shear_t0_ = r.at("shear_t0").get<double>();
  h0_ = r.at("h0").get<double>();
  a0_ = r.at("a0").get<double>();
  w0_ = r.at("w0").get<double>();
  shearing_ = true;
  sh.ledger = checkpoint::ledger(j.at("ledger"));
  sh.s0 = state_of(j.at("s0"));
  sh.last = state_of(j.at("last"));
  const nlohmann::json& t = j.at("track");
  ShearTrack& k = sh.track;
  k.peak_q = t.at("peak_q").get<double>();
  k.peak_q_strain = t.at("peak_q_strain").get<double>();
  k.peak_ratio = t.at("peak_ratio").get<double>();
  k.peak_ratio_strain = t.at("peak_ratio_strain").get<double>();
  k.max_inertial = t.at("max_inertial").get<double>();
  k.max_unbalanced = t.at("max_unbalanced").get<double>();
  for (auto [name, v] : {std::pair{"axial", &k.axial}, std::pair{"p", &k.p}, std::pair{"q", &k.q},
                         std::pair{"ratio", &k.ratio}, std::pair{"ev", &k.ev}, std::pair{"porosity", &k.porosity},
                         std::pair{"fabric", &k.fabric}, std::pair{"inertial", &k.inertial},
                         std::pair{"unbalanced", &k.unbalanced}})
    *v = t.at(name).get<std::vector<double>>();
  const nlohmann::json& raised = t.at("raised");
  k.raised = {raised.at(0).get<Index>(), raised.at(1).get<Index>(), raised.at(2).get<double>(), raised.at(3).get<double>()};
  sh.axial = j.at("axial").get<double>();
  sh.start_step = j.at("start_step").get<std::int64_t>();
  const nlohmann::json& pk = j.at("platen_force_peak");
  sh.platen_force_peak = pk.at(0).get<double>();
  sh.platen_force_peak_strain = pk.at(1).get<double>();
  sh.platen_force_peak_recorded = pk.at(2).get<double>();
  const nlohmann::json& series = j.at("series");
  sh.series = SeriesWriter::reopen(opts_.out / "series.csv", series.at("columns").get<std::vector<std::string>>(),
                                   series.at("bytes").get<std::uint64_t>(), series.at("rows").get<std::size_t>());
  // begin_shear()'s world settings, which the checkpoint's world keeps
  // (elastic energy at the records only, work tracked with the ledger).
  world_.elastic_energy_every_step(false);
  if (c_.energy) world_.track_work(true);
  sh.outputs.resume(world_, j.at("outputs"), region_circles(c_));
}

}  // namespace sb::cases
