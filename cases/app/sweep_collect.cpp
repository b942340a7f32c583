#include "cases/app/sweep_collect.h"

#include "cases/app/csl.h"
#include "cases/app/report.h"
#include "cases/input/case_reader.h"
#include "cases/outputs/output.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace sb::cases {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// summary.json's scalars in sweep.csv: column name, JSON pointer.
struct SummaryColumn {
  const char* column;
  const char* pointer;
};
constexpr SummaryColumn kSummaryColumns[] = {
    {"peak_q", "/peak/q"},                                                   // Pa
    {"axial_strain_at_peak_q", "/peak/axial_strain_at_peak_q"},              // -
    {"peak_stress_ratio", "/peak/stress_ratio"},                             // -, (s1 - s3)/(s1 + s3)
    {"axial_strain_at_peak_stress_ratio", "/peak/axial_strain_at_peak_stress_ratio"},
    {"residual_q", "/residual/q"},                                           // Pa
    {"residual_stress_ratio", "/residual/stress_ratio"},
    {"residual_porosity", "/residual/porosity"},
    {"initial_p", "/initial/p"},                                             // Pa
    {"initial_void_ratio", "/initial/void_ratio"},
    {"final_p", "/final/p"},                                                 // Pa
    {"final_q", "/final/q"},                                                 // Pa
    {"final_void_ratio", "/final/void_ratio"},
    {"final_coordination", "/final/coordination"},
    {"band_onset_axial_strain", "/shear_band/onset/axial_strain"},
    {"band_angle_deg", "/shear_band/bands/0/angle_deg"},                     // deg, to the minor principal direction
    {"quasi_static_ok", "/quasi_static/ok"},
    {"steps", "/steps"},
    {"shear_steps", "/shear_steps"},
    {"dt", "/dt"},                                                           // s, at the end
    {"wall_s", "/wall_s"},                                                   // s
    {"state_hash", "/state_hash"},
};

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string cell(const json& j) {
  if (j.is_null()) return "nan";
  if (j.is_boolean()) return j.get<bool>() ? "1" : "0";
  if (j.is_number_integer()) return std::to_string(j.get<std::int64_t>());
  if (j.is_number_unsigned()) return std::to_string(j.get<std::uint64_t>());
  if (j.is_number()) return format_double(j.get<double>());
  if (j.is_string()) return j.get<std::string>();
  return j.dump();
}

std::string value_of(const std::vector<std::string>& sets, const std::string& key) {
  for (const auto& s : sets)
    if (override_key(s) == key) return s.substr(s.find('=') + 1);
  return {};
}

}  // namespace

std::string sweep_csv(const SweepSpec& spec, const fs::path& out) {
  std::vector<std::string> header{"name", "status", "case"};
  header.insert(header.end(), spec.keys.begin(), spec.keys.end());
  for (const SummaryColumn& c : kSummaryColumns) header.emplace_back(c.column);
  header.emplace_back("error");
  std::string text;
  auto put = [&text](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0) text += ',';
      text += csv_field(row[i]);
    }
    text += "\n";
  };
  put(header);
  for (const SweepRun& run : spec.runs) {
    const fs::path dir = run_dir(out, run);
    const RunStatus status = status_of(dir);
    std::vector<std::string> row{run.name, status_name(status), run.case_file};
    for (const auto& k : spec.keys) row.push_back(value_of(run.sets, k));
    json summary;
    if (status == RunStatus::kDone) {
      try {
        summary = read_json(dir / "summary.json");
      } catch (const std::exception&) {  // unreadable: the columns stay empty
      }
    }
    for (const SummaryColumn& c : kSummaryColumns) {
      const json::json_pointer p(c.pointer);
      row.push_back(summary.is_object() && summary.contains(p) ? cell(summary.at(p)) : std::string());
    }
    std::string error;
    if (status == RunStatus::kFailed) {
      try {
        error = read_json(dir / "failure.json").value("error", std::string());
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    row.push_back(error);
    put(row);
  }
  return text;
}

CollectResult collect_sweep(const SweepSpec& spec, const fs::path& out) {
  CollectResult res;
  std::vector<std::string> done, reported;
  for (const SweepRun& run : spec.runs) {
    const fs::path dir = run_dir(out, run);
    const RunStatus s = status_of(dir);
    if (s == RunStatus::kDone) {
      ++res.done;
      done.push_back(dir.string());
      reported.push_back(dir.string());
    } else if (s == RunStatus::kFailed) {
      ++res.failed;
      reported.push_back(dir.string());  // the report lists it with its diagnosis
    } else {
      ++res.other;
    }
  }
  fs::create_directories(out);
  write_atomic(out / "sweep.csv", sweep_csv(spec, out));
  std::fprintf(stderr, "sweep: %s (%zu runs: %zu done, %zu failed, %zu not finished)\n", (out / "sweep.csv").c_str(),
               spec.runs.size(), res.done, res.failed, res.other);
  if (spec.report && !done.empty()) {
    ReportOptions r;
    r.runs = reported;
    r.out = (out / "report").string();
    r.title = spec.report_title.empty() ? "sweep " + fs::path(spec.file).stem().string() : spec.report_title;
    r.strip_fields = spec.report_strips;
    try {
      std::fprintf(stderr, "sweep: %s\n", write_report(r).c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sweep: report: %s\n", e.what());
      res.ok = false;
    }
  }
  if (spec.csl_form != "none") {
    const std::size_t needed = spec.csl_form == "log" ? 2 : 3;  // as csl.cpp
    if (done.size() < needed) {
      std::fprintf(stderr, "sweep: csl --form %s: not fitted, it needs %zu finished runs and %zu are\n",
                   spec.csl_form.c_str(), needed, done.size());
    } else {
      try {
        const json j = fit_csl_runs({done, spec.csl_form, spec.csl_p_ref});
        write_json(out / "csl.json", j);
        std::fprintf(stderr, "sweep: %s\n", (out / "csl.json").c_str());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "sweep: csl: %s\n", e.what());
        res.ok = false;
      }
    }
  }
  return res;
}

}  // namespace sb::cases
