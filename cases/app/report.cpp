#include "cases/app/report.h"

#include "cases/app/compare_plot.h"
#include "cases/input/case_reader.h"
#include "cases/outputs/output.h"
#include "cases/outputs/outputs_csv.h"
#include "cases/outputs/outputs_figures.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace sb::cases {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A paper value and ours "agree" within this relative difference (the
// plain sentence above each set's table; the table gives every difference).
constexpr double kAgreement = 0.10;  // -

struct RunData {
  fs::path dir;
  std::string label;  // the folder's name
  std::string name;   // case name
  std::string set;    // prefix before the first "_"
  json summary;
  json reference;      // [case.reference], or an empty object
  double min_ev = kNaN;  // -, smallest volumetric strain of the series (largest dilation: most negative)
  // The deviator measured on the platens instead of the grains' average:
  // sigma_axial_platen - sigma_lateral_boundary, its largest record (Pa)
  // and where (-).
  double platen_peak_q = kNaN, platen_peak_strain = kNaN;
  // The echoed case keys that can differ between runs of one case (all but
  // the case's own description and references and its outputs), as text.
  std::map<std::string, std::string> settings;
};

// A run that stopped (failure.json, no summary.json): its diagnosis and
// what its partial series reached.
struct StoppedRun {
  std::string label, error;
  double peak_q = kNaN, peak_strain = kNaN, last_strain = kNaN;  // Pa, -, -
};

double number_at(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return kNaN;
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : kNaN;
}

// The run's first band at the state the summary chose, or null.
const json* first_band(const RunData& r) {
  const json& s = r.summary;
  if (!s.contains("shear_band") || !s["shear_band"].contains("bands")) return nullptr;
  const json& b = s["shear_band"]["bands"];
  return b.is_array() && !b.empty() ? &b[0] : nullptr;
}

double onset_of(const RunData& r) { return number_at(r.summary, {"shear_band", "onset", "axial_strain"}); }

// A compared quantity: the [case.reference] key, how ours is read, units.
struct Quantity {
  const char* key;
  const char* label;
  double scale;       // shown value = value * scale
  const char* units;  // of the shown value
  double (*ours)(const RunData&);
};

const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> q = {
      {"peak_q", "peak q", 1e-6, "MPa", [](const RunData& r) { return number_at(r.summary, {"peak", "q"}); }},
      {"axial_strain_at_peak_q", "axial strain at peak q", 100.0, "%",
       [](const RunData& r) { return number_at(r.summary, {"peak", "axial_strain_at_peak_q"}); }},
      {"peak_stress_ratio", "peak t/s", 1.0, "",
       [](const RunData& r) { return number_at(r.summary, {"peak", "stress_ratio"}); }},
      {"residual_q", "residual q", 1e-6, "MPa",
       [](const RunData& r) { return number_at(r.summary, {"residual", "q"}); }},
      {"residual_stress_ratio", "residual t/s", 1.0, "",
       [](const RunData& r) { return number_at(r.summary, {"residual", "stress_ratio"}); }},
      {"band_angle_deg", "band angle to the minor principal direction", 1.0, "\u00b0",
       [](const RunData& r) {
         const json* b = first_band(r);
         return b ? b->at("angle_deg").get<double>() : kNaN;
       }},
      {"band_width_diameters", "band width", 1.0, "d",
       [](const RunData& r) {
         const json* b = first_band(r);
         return b ? b->at("width_diameters").get<double>() : kNaN;
       }},
  };
  return q;
}

// An ordering a case file can state: this case's value above the others'.
struct Ordering {
  const char* key;
  const char* statement;  // "%s is stronger than %s"
  double (*value)(const RunData&);
  bool larger_first;  // true: this case's value is the larger
};

const std::vector<Ordering>& orderings() {
  static const std::vector<Ordering> o = {
      {"peak_q_above", "%s peaks higher (q) than %s", [](const RunData& r) { return number_at(r.summary, {"peak", "q"}); },
       true},
      {"peak_stress_ratio_above", "%s reaches a higher peak t/s than %s",
       [](const RunData& r) { return number_at(r.summary, {"peak", "stress_ratio"}); }, true},
      {"axial_strain_at_peak_above", "%s peaks at a larger axial strain than %s",
       [](const RunData& r) { return number_at(r.summary, {"peak", "axial_strain_at_peak_q"}); }, true},
      {"dilates_more_than", "%s dilates more than %s", [](const RunData& r) { return -r.min_ev; }, true},
      {"band_onset_before", "%s localises earlier than %s", onset_of, false},
  };
  return o;
}

std::string fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "\u2013";
  return format_number(digits == 3 ? "%.3g" : "%.4g", v);
}

std::string pct_diff(double ours, double paper) {
  if (!std::isfinite(ours) || !std::isfinite(paper) || paper == 0.0) return "\u2013";
  char b[32];
  std::snprintf(b, sizeof b, "%+.0f%%", 100.0 * (ours - paper) / std::abs(paper));
  return b;
}

// Every leaf of a json object as "a.b.c" -> its text.
void flatten(const json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten(*it, prefix.empty() ? it.key() : prefix + "." + it.key(), out);
    return;
  }
  out[prefix] = j.is_string() ? j.get<std::string>() : j.dump();
}

void platen_peak(const CsvTable& t, double& q, double& strain) {
  if (!t.has("sigma_axial_platen") || !t.has("sigma_lateral_boundary") || !t.has("axial_strain")) return;
  const auto a = t.column("sigma_axial_platen"), l = t.column("sigma_lateral_boundary"), ea = t.column("axial_strain");
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::isnan(q) || a[i] - l[i] > q) {
      q = a[i] - l[i];
      strain = ea[i];
    }
}

std::string run_label(const fs::path& dir) {
  std::string label = fs::path(dir).lexically_normal().filename().string();
  if (label.empty()) label = fs::path(dir).lexically_normal().parent_path().filename().string();
  return label;
}

RunData load_run(const fs::path& dir) {
  RunData r;
  r.dir = dir;
  r.label = run_label(dir);
  const fs::path s = dir / "summary.json";
  if (!fs::exists(s)) throw CaseError("report: " + s.string() + ": not found (is " + dir.string() + " a finished run?)");
  r.summary = read_json(s);
  if (!r.summary.contains("peak") || !r.summary.contains("case"))
    throw CaseError("report: " + s.string() + ": not a biaxial run's summary (no \"peak\" or \"case\")");
  r.name = r.summary["case"]["case"].value("name", r.label);
  r.set = r.name.substr(0, r.name.find('_'));
  r.reference = r.summary["case"]["case"].value("reference", json::object());
  std::map<std::string, std::string> echo;
  flatten(r.summary["case"], "", echo);
  for (const auto& [k, v] : echo)
    if (k.rfind("case.", 0) != 0 && k.rfind("fields.", 0) != 0 && k.rfind("figures.", 0) != 0) r.settings[k] = v;
  const fs::path series = dir / "series.csv";
  if (fs::exists(series)) {
    const CsvTable t = read_csv(series);
    if (t.has("volumetric_strain")) {
      const auto ev = t.column("volumetric_strain");
      if (!ev.empty()) r.min_ev = *std::min_element(ev.begin(), ev.end());
    }
    platen_peak(t, r.platen_peak_q, r.platen_peak_strain);
  }
  return r;
}

StoppedRun load_stopped(const fs::path& dir, const std::string& label) {
  StoppedRun s;
  s.label = label;
  const json f = read_json(dir / "failure.json");
  s.error = f.value("error", std::string("(no diagnosis)"));
  const fs::path partial = dir / "series.csv.partial";
  if (fs::exists(partial)) {
    try {
      const CsvTable t = read_csv(partial);
      if (t.has("q") && t.has("axial_strain") && !t.rows.empty()) {
        const auto q = t.column("q"), ea = t.column("axial_strain");
        const auto i = static_cast<std::size_t>(std::max_element(q.begin(), q.end()) - q.begin());
        s.peak_q = q[i];
        s.peak_strain = ea[i];
        s.last_strain = ea.back();
      }
    } catch (const std::exception&) {
      // A partial series cut in the middle of a line: no numbers.
    }
  }
  return s;
}

std::string link(const fs::path& from_dir, const fs::path& file) {
  // Lexically, not through symbolic links: a runs folder linked into the
  // checkout is linked to as the reader sees it.
  return fs::absolute(file).lexically_normal().lexically_relative(fs::absolute(from_dir).lexically_normal()).generic_string();
}

// The keys whose values differ between the runs of one case. For pairing
// runs of two cases (same_settings) the final strain is left out: a
// shorter run shares the peak of a longer one.
std::set<std::string> variant_keys(const std::vector<const RunData*>& group, bool with_final_strain = true) {
  std::set<std::string> keys;
  for (const RunData* f : group)
    for (const auto& [k, v] : f->settings)
      for (const RunData* g : group)
        if (!g->settings.count(k) || g->settings.at(k) != v) keys.insert(k);
  if (!with_final_strain) keys.erase("shear.axial_strain");
  return keys;
}

// A setting's value as text, "(default)" where the run's echo lacks it.
std::string setting(const RunData& r, const std::string& key) {
  const auto it = r.settings.find(key);
  return it == r.settings.end() ? "(default)" : it->second;
}

// The run of `others` (another case) made at r's settings: equal values on
// the loading rate and on every key that varies within either case's runs
// (a key absent from a run's echo is its default). Null when there is none.
const RunData* same_settings(const RunData& r, const std::vector<const RunData*>& mine,
                             const std::vector<const RunData*>& others) {
  // The loading rate always: a case run once at one rate and another run
  // once at another are not a pair.
  std::set<std::string> keys = {"shear.inertial_number", "shear.strain_rate"};
  for (const auto& k : variant_keys(mine, false)) keys.insert(k);
  for (const auto& k : variant_keys(others, false)) keys.insert(k);
  for (const RunData* o : others) {
    const bool same = std::all_of(keys.begin(), keys.end(),
                                  [&](const std::string& k) { return setting(r, k) == setting(*o, k); });
    if (same) return o;
  }
  return nullptr;
}

void runs_table(std::ostream& md, const std::vector<const RunData*>& runs) {
  md << "| run | case | I | wall (s) | peak q (MPa) | at axial strain (%) | on the platens: peak q (MPa), at (%) | peak t/s "
        "| residual t/s | band: angle (\u00b0), width (d) | onset (%) | quasi-static |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RunData* r : runs) {
    const json& s = r->summary;
    const json* b = first_band(*r);
    std::string band = "none found";
    if (!s.contains("shear_band")) band = "not measured";
    if (b) band = fmt(b->at("angle_deg").get<double>()) + ", " + fmt(b->at("width_diameters").get<double>());
    const json& qs = s.contains("quasi_static") ? s["quasi_static"] : json();
    std::string quasi = "\u2013";
    if (qs.is_object() && qs.contains("ok")) quasi = qs["ok"].get<bool>() ? "yes" : "no";
    md << "| " << r->label << " | " << r->name << " | " << fmt(number_at(s, {"case", "shear", "inertial_number"}))
       << " | " << fmt(number_at(s, {"wall_s"}), 4) << " | " << fmt(1e-6 * number_at(s, {"peak", "q"}))
       << " | " << fmt(100.0 * number_at(s, {"peak", "axial_strain_at_peak_q"})) << " | "
       << fmt(1e-6 * r->platen_peak_q) << ", " << fmt(100.0 * r->platen_peak_strain) << " | "
       << fmt(number_at(s, {"peak", "stress_ratio"})) << " | " << fmt(number_at(s, {"residual", "stress_ratio"}))
       << " | " << band << " | " << fmt(100.0 * onset_of(*r)) << " | " << quasi << " |\n";
  }
}

}  // namespace

std::string write_report(const ReportOptions& o) {
  if (o.runs.empty()) throw CaseError("report: give at least one run directory");
  if (o.out.empty()) throw CaseError("report: --out <dir> is required");
  std::vector<RunData> runs;
  std::vector<StoppedRun> stopped;
  for (const auto& d : o.runs) {
    if (!fs::exists(fs::path(d) / "summary.json") && fs::exists(fs::path(d) / "failure.json"))
      stopped.push_back(load_stopped(d, run_label(d)));
    else
      runs.push_back(load_run(d));
  }
  const fs::path out(o.out);
  fs::create_directories(out);

  std::map<std::string, std::vector<const RunData*>> sets;
  for (const RunData& r : runs) sets[r.set].push_back(&r);
  std::map<std::string, std::vector<const RunData*>> by_name;
  for (const RunData& r : runs) by_name[r.name].push_back(&r);

  std::ostringstream md;
  md << "# " << o.title << "\n\n";
  md << "Written by `" << code_version() << " report` from " << runs.size()
     << " finished runs. Numbers are the runs' own `summary.json`; the papers' values are those the case files "
        "give in `[case.reference]`, with their figure or table. A difference is ours minus the paper's, relative "
        "to the paper's. Band angles are measured from the minor principal stress direction (horizontal), folded "
        "into [0\u00b0, 90\u00b0]; widths are full widths at half maximum of the effective strain across the band, "
        "in median grain diameters; the onset is the axial strain at which the top 10% of grains first carry 30% "
        "of the effective strain.\n\n";

  for (const auto& [set, members] : sets) {
    md << "## " << set << "\n\n### Runs\n\n";
    runs_table(md, members);

    // Against the paper.
    std::ostringstream paper;
    int compared = 0, within = 0;
    double worst = 0.0;
    std::string worst_what;
    for (const RunData* r : members)
      for (const Quantity& q : quantities()) {
        if (!r->reference.contains(q.key) || !r->reference[q.key].is_number()) continue;
        const double ref = r->reference[q.key].get<double>(), ours = q.ours(*r);
        if (std::isfinite(ours) && ref != 0.0) {
          const double rel = (ours - ref) / std::abs(ref);
          ++compared;
          within += std::abs(rel) <= kAgreement ? 1 : 0;
          if (std::abs(rel) > std::abs(worst)) {
            worst = rel;
            worst_what = std::string(q.label) + " of " + r->label;
          }
        }
        paper << "| " << r->label << " | " << q.label << " | " << fmt(ref * q.scale) << " " << q.units << " ("
              << r->reference.value("source", "case file") << ") | " << fmt(ours * q.scale) << " " << q.units << " | "
              << pct_diff(ours, ref) << " |\n";
      }
    std::string agreement;
    if (compared > 0) {
      char b[512];
      std::snprintf(b, sizeof b, "%d of %d paper values are within %.0f%% of ours", within, compared, 100.0 * kAgreement);
      agreement = b;
      if (within < compared) agreement += "; we differ most in the " + worst_what + " (" + pct_diff(1.0 + worst, 1.0) + ")";
      agreement += ".";
    }
    if (!paper.str().empty())
      md << "\n### Against the paper\n\n" << agreement << "\n\n| run | quantity | paper | ours | difference |\n|---|---|---|---|---|\n"
         << paper.str();

    // Orderings, between runs of the two cases made at the same settings
    // (same_settings): a variant of one case is compared with the same
    // variant of the other, never with the other's shipped run.
    std::ostringstream ord;
    int reproduced = 0, stated = 0;
    for (const RunData* r : members)
      for (const Ordering& k : orderings()) {
        if (!r->reference.contains(k.key) || !r->reference[k.key].is_array()) continue;
        for (const auto& other : r->reference[k.key]) {
          const std::string name = other.get<std::string>();
          char text[512];
          std::snprintf(text, sizeof text, k.statement, r->name.c_str(), name.c_str());
          const auto it = by_name.find(name);
          if (it == by_name.end()) {
            if (by_name.at(r->name).front() == r)  // once per case, not once per run of it
              ord << "| " << text << " | not run | \u2013 |\n";
            continue;
          }
          const RunData* b = same_settings(*r, by_name.at(r->name), it->second);
          if (!b) continue;  // the other case was not run at this run's settings
          const double va = k.value(*r), vb = k.value(*b);
          std::string verdict = "\u2013";
          if (std::isfinite(va) && std::isfinite(vb)) {
            const bool ok = k.larger_first ? va > vb : va < vb;
            verdict = ok ? "yes" : "**no**";
            ++stated;
            reproduced += ok ? 1 : 0;
          } else if (std::isfinite(vb) && k.larger_first == false && !std::isfinite(va)) {
            verdict = "**no** (no onset)";
            ++stated;
          }
          ord << "| " << text << " (" << r->label << ", " << b->label << ") | " << fmt(va) << " against " << fmt(vb)
              << " | " << verdict << " |\n";
        }
      }
    if (!ord.str().empty())
      md << "\n### Orderings the paper states\n\n" << reproduced << " of " << stated
         << " reproduced.\n\n| statement | ours | reproduced |\n|---|---|---|\n" << ord.str();

    // Variants: one case run with different settings.
    std::ostringstream var;
    for (const auto& [name, group] : by_name) {
      if (group.size() < 2 || group.front()->set != set) continue;
      const std::set<std::string> keys = variant_keys(group);
      for (std::size_t i = 0; i < group.size(); ++i) {
        std::string settings;
        for (const auto& k : keys) settings += (settings.empty() ? "" : ", ") + k + " = " + setting(*group[i], k);
        const RunData& r = *group[i];
        const json* b = first_band(r);
        var << "| " << name << " | " << r.label << " | " << (settings.empty() ? "as shipped" : settings) << " | "
            << fmt(1e-6 * number_at(r.summary, {"peak", "q"})) << " | "
            << fmt(100.0 * number_at(r.summary, {"peak", "axial_strain_at_peak_q"})) << " | "
            << fmt(1e-6 * r.platen_peak_q) << ", " << fmt(100.0 * r.platen_peak_strain) << " | "
            << (b ? fmt(b->at("angle_deg").get<double>()) + ", " + fmt(b->at("width_diameters").get<double>())
                  : std::string("none found"))
            << " | " << fmt(number_at(r.summary, {"wall_s"}), 4) << " |\n";
      }
    }
    if (!var.str().empty())
      md << "\n### Variants (one case, different settings)\n\n| case | run | setting | peak q (MPa) | at axial strain (%) "
            "| on the platens: peak q (MPa), at (%) | band: angle (\u00b0), width (d) | wall (s) |\n"
            "|---|---|---|---|---|---|---|---|\n"
         << var.str();

    // Figures: the set's curves on shared axes, and each run's strips.
    md << "\n### Figures\n\n";
    if (have_renderer()) {
      for (const char* col : {"q", "stress_ratio", "volumetric_strain"}) {
        ComparePlotOptions p;
        for (const RunData* r : members) {
          p.runs.push_back(r->dir.string());
          p.labels.push_back(r->label);
        }
        p.y = col;
        p.out = (out / (set + "_" + col + ".png")).string();
        p.title = set + ": " + col + " against axial strain";
        try {
          draw_compare_plot(p);
          md << "![" << set << " " << col << "](" << link(out, p.out) << ")\n\n";
        } catch (const std::exception& e) {
          md << "(" << col << " not drawn: " << e.what() << ")\n\n";
        }
      }
    } else {
      md << "(this build has no renderer: no set figures)\n\n";
    }
    // Each run's strips are copied beside the report (<run>_<figure>), so
    // the report's folder stands on its own when the runs are gone; the
    // other figures are linked where they are.
    for (const RunData* r : members) {
      for (const std::string& field : o.strip_fields) {
        if (field == "none") continue;
        const std::string f = field + "_strip.png";
        const fs::path from = r->dir / "figures" / f;
        if (!fs::exists(from)) continue;
        const fs::path to = out / (r->label + "_" + f);
        fs::copy_file(from, to, fs::copy_options::overwrite_existing);
        md << "![" << r->label << " " << f << "](" << link(out, to) << ")\n\n";
      }
      std::vector<std::string> figs;
      for (const std::string f : {"effective_strain_end.png", "rotation_end.png", "deformed_end.png",
                                  "effective_strain_strip.png", "rotation_strip.png"}) {
        const bool copied = std::any_of(o.strip_fields.begin(), o.strip_fields.end(),
                                        [&](const std::string& field) { return field + "_strip.png" == f; });
        if (!copied && fs::exists(r->dir / "figures" / f)) figs.push_back(f);
      }
      if (figs.empty()) continue;
      md << "- " << r->label << ":";
      for (const auto& f : figs) md << " [" << f << "](" << link(out, r->dir / "figures" / f) << ")";
      md << "\n";
    }
    md << "\n";
  }
  if (!stopped.empty()) {
    md << "## Runs that stopped\n\nEach stopped with a diagnosis (`failure.json`) and wrote no summary; the peak is "
          "the largest q of its partial series.\n\n| run | stopped at axial strain (%) | peak q so far (MPa), at (%) "
          "| diagnosis |\n|---|---|---|---|\n";
    for (const StoppedRun& r : stopped)
      md << "| " << r.label << " | " << fmt(100.0 * r.last_strain) << " | " << fmt(1e-6 * r.peak_q) << ", "
         << fmt(100.0 * r.peak_strain) << " | " << r.error << " |\n";
    md << "\n";
  }
  const fs::path file = out / "report.md";
  std::ofstream(file) << md.str();
  return file.string();
}

}  // namespace sb::cases
