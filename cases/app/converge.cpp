#include "cases/app/converge.h"

#include "analysis/convergence.h"
#include "cases/app/converge_plot.h"
#include "cases/app/run.h"
#include "cases/input/case_reader.h"
#include "cases/outputs/output.h"
#include "cases/outputs/outputs_csv.h"
#include "core/errors.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>

namespace sb::cases {

namespace fs = std::filesystem;

namespace {

// The knobs whose most accurate end is known: a smaller inertial number is
// closer to the quasi-static limit (002 §3: I < 1e-3), a smaller step
// safety factor a smaller step, a smaller recording interval a finer
// curve, less local damping less artificial dissipation (PFC2D's alpha is
// not in the physics of 001 Table 2's grains, only in the solver); a larger
// specimen is closer to the representative volume.
struct KnownDirection {
  const char* key;
  bool smallest;  // the smallest value is the most accurate (else the largest)
};
constexpr KnownDirection kKnownDirections[] = {{"shear.inertial_number", true},
                                               {"world.dt_safety", true},
                                               {"output.record_every", true},
                                               {"world.local_damping", true},
                                               {"specimen.count", false}};

std::optional<double> as_number(const std::string& s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::string key_of(const std::string& assignment) { return assignment.substr(0, assignment.find('=')); }

CaseReader load(const std::string& case_file, const std::vector<std::string>& sets, const Knob& knob,
                const std::string& value) {
  auto r = CaseReader::from_file(case_file);
  for (const auto& s : sets) r.set(s);
  // A ladder of inertial numbers keeps the axial strain between records
  // the case's own: output.record_every scaled by I_case / I. With a fixed
  // interval a faster run records more strain apart, and at 0.5% of strain
  // between records (003's lattice at I = 1e-3) the records missed the
  // peak by 20% (cases/convergence/README.md).
  if (knob.key == "shear.inertial_number") {
    const auto every = r.table().at_path("output.record_every").value<std::int64_t>();
    const auto i_case = r.table().at_path("shear.inertial_number").value<double>();
    const auto i_run = as_number(value);
    if (every && i_case && i_run && *i_run > 0.0)
      r.set("output.record_every=" +
            std::to_string(std::max<std::int64_t>(1, std::llround(static_cast<double>(*every) * *i_case / *i_run))));
  }
  r.set(knob.key + "=" + value);
  return r;
}

template <class T>
T summary_value(const nlohmann::json& j, const fs::path& file, std::initializer_list<const char*> path) {
  const nlohmann::json* at = &j;
  std::string name;
  for (const char* p : path) {
    if (!name.empty()) name += '.';
    name += p;
    if (!at->is_object() || !at->contains(p)) throw CaseError(file.string() + ": no " + name);
    at = &(*at)[p];
  }
  // A number written as null (NaN in the run) reads back as NaN.
  if constexpr (std::is_floating_point_v<T>)
    if (at->is_null()) return std::nan("");
  return at->get<T>();
}

}  // namespace

Knob parse_knob(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError("converge --knob '" + text + "': expected key=v1,v2,... (e.g. shear.inertial_number=1e-3,1e-4)");
  Knob k;
  k.key = text.substr(0, eq);
  std::stringstream values(text.substr(eq + 1));
  std::string v;
  std::set<std::string> seen;
  while (std::getline(values, v, ',')) {
    if (v.empty()) throw CaseError("converge --knob " + k.key + ": an empty value in '" + text + "'");
    if (v.find_first_of("/\\") != std::string::npos || v == "." || v == "..")
      throw CaseError("converge --knob " + k.key + ": value '" + v + "' cannot name its run's folder");
    if (!seen.insert(v).second) throw CaseError("converge --knob " + k.key + ": value '" + v + "' is given twice");
    k.values.push_back(v);
  }
  if (text.back() == ',') throw CaseError("converge --knob " + k.key + ": an empty value in '" + text + "'");
  if (k.values.size() < 2)
    throw CaseError("converge --knob " + k.key + ": a ladder needs at least 2 values, got " +
                    std::to_string(k.values.size()));
  // The same number written twice ("1e-3" and "0.001") is the same run.
  for (std::size_t i = 0; i < k.values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const auto a = as_number(k.values[i]), b = as_number(k.values[j]);
      if (a && b && *a == *b)
        throw CaseError("converge --knob " + k.key + ": values '" + k.values[j] + "' and '" + k.values[i] +
                        "' are the same number");
    }
  return k;
}

void check_ladder(const std::string& case_file, const std::vector<std::string>& sets, const Knob& knob) {
  for (const auto& s : sets)
    if (key_of(s) == knob.key)
      throw CaseError("converge: " + knob.key + " is both the knob and a --set override (" + s + ")");
  for (const std::string& v : knob.values) {
    try {
      auto r = load(case_file, sets, knob, v);
      check_case(r);
    } catch (const CaseError& e) {
      throw CaseError("converge --knob " + knob.key + ", value '" + v + "': " + e.what());
    } catch (const InputError& e) {
      throw CaseError("converge --knob " + knob.key + ", value '" + v + "': invalid input: " + e.what());
    }
  }
}

ReferenceChoice choose_reference(const Knob& knob, const std::string& reference) {
  if (!reference.empty()) {
    const auto want = as_number(reference);
    for (std::size_t i = 0; i < knob.values.size(); ++i) {
      const auto v = as_number(knob.values[i]);
      if (knob.values[i] == reference || (want && v && *want == *v))
        return {i, knob.key + " = " + knob.values[i] + " (given with --reference)"};
    }
    throw CaseError("converge --reference " + reference + ": not one of the values of --knob " + knob.key);
  }
  for (const KnownDirection& d : kKnownDirections) {
    if (knob.key != d.key) continue;
    std::size_t best = 0;
    double best_v = 0.0;
    for (std::size_t i = 0; i < knob.values.size(); ++i) {
      const auto v = as_number(knob.values[i]);
      if (!v) throw CaseError("converge --knob " + knob.key + ": value '" + knob.values[i] + "' is not a number");
      if (i == 0 || (d.smallest ? *v < best_v : *v > best_v)) best = i, best_v = *v;
    }
    return {best, knob.key + " = " + knob.values[best] + " (the " + (d.smallest ? "smallest" : "largest") +
                      " value: the most accurate end for this knob)"};
  }
  throw CaseError("converge --knob " + knob.key +
                  ": which end of the ladder is most accurate is not known for this key; give --reference <value>");
}

RunMeasures read_run(const fs::path& dir) {
  const fs::path summary_file = dir / "summary.json", series_file = dir / "series.csv";
  if (!fs::is_regular_file(summary_file)) throw CaseError(summary_file.string() + ": missing");
  if (!fs::is_regular_file(series_file)) throw CaseError(series_file.string() + ": missing");
  const nlohmann::json s = read_json(summary_file);
  RunMeasures m;
  m.wall_s = summary_value<double>(s, summary_file, {"wall_s"});
  m.steps = summary_value<std::int64_t>(s, summary_file, {"steps"});
  m.dt = summary_value<double>(s, summary_file, {"dt"});
  m.quasi_static = summary_value<bool>(s, summary_file, {"quasi_static", "ok"});
  m.peak_stress_ratio = summary_value<double>(s, summary_file, {"peak", "stress_ratio"});
  m.strain_at_peak = summary_value<double>(s, summary_file, {"peak", "axial_strain_at_peak_stress_ratio"});
  m.residual_stress_ratio = summary_value<double>(s, summary_file, {"residual", "stress_ratio"});
  if (const auto b = s.find("peak_between_records"); b != s.end() && b->contains("missed_share"))
    m.peak_missed_share = (*b)["missed_share"].get<double>();
  if (const auto b = s.find("shear_band"); b != s.end() && b->contains("bands") && !(*b)["bands"].empty())
    m.band_angle_deg = (*b)["bands"][0].at("angle_deg").get<double>();
  const CsvTable t = read_csv(series_file);
  for (const char* c : {"axial_strain", "stress_ratio"})
    if (!t.has(c)) throw CaseError(series_file.string() + ": no column '" + c + "'");
  m.axial_strain = t.column("axial_strain");
  m.stress_ratio = t.column("stress_ratio");
  return m;
}

RunErrors errors_against(const RunMeasures& run, const RunMeasures& ref) {
  RunErrors e;
  e.peak_stress_ratio = relative_error(run.peak_stress_ratio, ref.peak_stress_ratio);
  e.strain_at_peak = relative_error(run.strain_at_peak, ref.strain_at_peak);
  e.residual_stress_ratio = relative_error(run.residual_stress_ratio, ref.residual_stress_ratio);
  e.curve_l2 = curve_l2_difference(run.axial_strain, run.stress_ratio, ref.axial_strain, ref.stress_ratio);
  e.band_angle_deg = std::fabs(run.band_angle_deg - ref.band_angle_deg);  // NaN if either is
  return e;
}

ConvergeResult run_converge(const ConvergeOptions& o) {
  check_ladder(o.case_file, o.sets, o.knob);
  ConvergeResult result;
  result.reference = choose_reference(o.knob, o.reference);
  std::vector<RunMeasures> measures;
  for (std::size_t i = 0; i < o.knob.values.size(); ++i) {
    const std::string& v = o.knob.values[i];
    const fs::path dir = o.out / "runs" / v;
    if (!o.quiet)
      std::fprintf(stderr, "converge: %s = %s (%zu of %zu) -> %s\n", o.knob.key.c_str(), v.c_str(), i + 1,
                   o.knob.values.size(), dir.c_str());
    auto r = load(o.case_file, o.sets, o.knob, v);
    run_case(r, {dir, true});
    measures.push_back(read_run(dir));
  }
  const RunMeasures& ref = measures[result.reference.index];
  for (std::size_t i = 0; i < measures.size(); ++i)
    result.rows.push_back({o.knob.values[i], measures[i], errors_against(measures[i], ref)});
  fs::create_directories(o.out);
  write_atomic(o.out / "converge.csv", converge_csv(o.knob.key, result));
#ifdef SHEARBAND_HAVE_RENDER
  draw_converge_plot(o.out / "converge.png", fs::path(o.case_file).stem().string(), o.knob.key, result);
#endif
  return result;
}

std::string converge_csv(const std::string& key, const ConvergeResult& r) {
  std::string s =
      "knob,value,wall_s,steps,dt,err_peak_stress_ratio,err_strain_at_peak,err_residual_stress_ratio,"
      "err_curve_l2,quasi_static_ok,peak_stress_ratio,strain_at_peak,residual_stress_ratio,reference,"
      "err_band_angle_deg,band_angle_deg,peak_missed_share\n";
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const ConvergeRow& row = r.rows[i];
    const RunMeasures& m = row.measures;
    const RunErrors& e = row.errors;
    s += key + "," + row.value + "," + format_double(m.wall_s) + "," + std::to_string(m.steps) + "," +
         format_double(m.dt) + "," + format_double(e.peak_stress_ratio) + "," + format_double(e.strain_at_peak) +
         "," + format_double(e.residual_stress_ratio) + "," + format_double(e.curve_l2) + "," +
         (m.quasi_static ? "1" : "0") + "," + format_double(m.peak_stress_ratio) + "," +
         format_double(m.strain_at_peak) + "," + format_double(m.residual_stress_ratio) + "," +
         (i == r.reference.index ? "1" : "0") + "," + format_double(e.band_angle_deg) + "," +
         format_double(m.band_angle_deg) + "," + format_double(m.peak_missed_share) + "\n";
  }
  return s;
}

std::string converge_table(const std::string& key, const ConvergeResult& r) {
  std::string s = "reference: " + r.reference.why + "\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-12s %9s %10s %9s %8s %9s %9s %9s %9s %5s %8s\n", key.substr(key.rfind('.') + 1).c_str(),
                "wall_s", "steps", "dt_s", "peak", "e_peak", "e_strain", "e_resid", "e_curve", "qs", "e_band");
  s += line;
  for (const ConvergeRow& row : r.rows) {
    const RunMeasures& m = row.measures;
    const RunErrors& e = row.errors;
    std::snprintf(line, sizeof line, "%-12s %9.2f %10lld %9.3g %8.4f %9s %9s %9s %9s %5s %8s\n", row.value.c_str(),
                  m.wall_s, static_cast<long long>(m.steps), m.dt, m.peak_stress_ratio,
                  format_number("%.3g", e.peak_stress_ratio).c_str(), format_number("%.3g", e.strain_at_peak).c_str(),
                  format_number("%.3g", e.residual_stress_ratio).c_str(), format_number("%.3g", e.curve_l2).c_str(),
                  m.quasi_static ? "ok" : "no",
                  std::isnan(e.band_angle_deg) ? "-" : format_number("%.2g", e.band_angle_deg).c_str());
    s += line;
  }
  return s;
}

}  // namespace sb::cases
