#include "cases/app/sweep_spec.h"

#include "cases/app/run.h"
#include "cases/input/case_reader.h"
#include "core/errors.h"

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace sb::cases {

namespace fs = std::filesystem;

namespace {

// More runs than this is a mistake in the grid, not a study (002's whole
// programme is 90).
constexpr std::size_t kMaxRuns = 100000;

// One value of a grid key: as the run's --set gets it (TOML, as written in
// the sweep file) and as its name shows it (a string without quotes).
struct GridValue {
  std::string set_text, name_text;
};
struct GridAxis {
  std::string key;   // contact.eta
  std::string path;  // grid.contact.eta, for messages
  std::vector<GridValue> values;
  toml::source_position at;
};

// A [[run]] entry, or the base alone when there is none.
struct Entry {
  std::string name;  // empty: none given
  std::string case_file;
  std::vector<std::string> sets;
  std::string where;  // "run[2]", for messages
};

std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError(file + ": cannot open the sweep file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text of a node as written, from its source region (toml++ counts
// columns in code points, 1-based, the end exclusive). Empty if the region
// is not on record.
std::string source_text(const std::vector<std::string>& lines, const toml::source_region& r) {
  auto offset = [](const std::string& line, toml::source_index column) {
    std::size_t byte = 0;
    for (toml::source_index c = 1; c < column && byte < line.size(); ++c) {
      ++byte;
      while (byte < line.size() && (static_cast<unsigned char>(line[byte]) & 0xC0) == 0x80) ++byte;
    }
    return byte;
  };
  if (r.begin.line == 0 || r.end.line < r.begin.line || r.end.line > lines.size()) return {};
  std::string out;
  for (auto l = r.begin.line; l <= r.end.line; ++l) {
    const std::string& line = lines[l - 1];
    const std::size_t from = l == r.begin.line ? offset(line, r.begin.column) : 0;
    const std::size_t to = l == r.end.line ? offset(line, r.end.column) : line.size();
    if (from > to) return {};
    out += line.substr(from, to - from);
    if (l != r.end.line) out += '\n';
  }
  return out;
}

// How a value reads in a run's name: a TOML string's contents, anything
// else as written.
std::string name_text_of(const std::string& value) {
  try {
    const toml::table t = toml::parse("v = " + value);
    if (auto s = t["v"].value<std::string>()) return *s;
  } catch (const toml::parse_error&) {
  }
  return value;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// An optional array of strings (CaseReader has numbers only): read, check,
// and marked as used so finish() accepts it.
std::vector<std::string> strings_at(CaseReader& r, const std::string& path, const std::string& what) {
  std::vector<std::string> out;
  const toml::node* n = r.table().at_path(path).node();
  r.accept_table(path);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) r.fail(path, "must be an array of strings (" + what + ")");
  for (const toml::node& e : *a) {
    if (!e.is_string()) r.fail(path, "must be an array of strings (" + what + ")");
    out.push_back(*e.value<std::string>());
  }
  return out;
}

// "key=value" as --set takes it.
void check_assignment(CaseReader& r, const std::string& path, const std::string& s) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || trim(s.substr(0, eq)).empty() || trim(s.substr(eq + 1)).empty())
    r.fail(path, "\"" + s + "\" is not section.key=value (as for --set)");
  if (trim(s.substr(0, eq)) != s.substr(0, eq))
    r.fail(path, "\"" + s + "\": no spaces around the key (as for --set)");
}

std::vector<std::string> assignments_at(CaseReader& r, const std::string& path) {
  auto v = strings_at(r, path, "overrides section.key=value, as for --set");
  for (const auto& s : v) check_assignment(r, path, s);
  return v;
}

// A case file named in the sweep file: relative to the sweep file's folder.
std::string case_path(CaseReader& r, const std::string& key, const fs::path& folder) {
  const std::string given = r.text(key, "");
  if (given.empty()) r.fail(key, "must name a case file");
  const fs::path p = fs::path(given).is_absolute() ? fs::path(given) : (folder / given).lexically_normal();
  if (!fs::is_regular_file(p)) r.fail(key, "no such case file: " + p.string());
  return p.string();
}

// Every array under [grid] is an axis; nested tables are the key's
// sections (contact.eta = [...] is grid.contact.eta).
void collect_axes(CaseReader& r, const toml::table& t, const std::string& key_prefix,
                  const std::vector<std::string>& lines, std::vector<GridAxis>& out) {
  for (const auto& [k, node] : t) {
    const std::string part(k.str());
    const std::string key = key_prefix.empty() ? part : key_prefix + "." + part;
    const std::string path = "grid." + key;
    if (part.empty() || part.find_first_of(".[] \"'") != std::string::npos) {
      std::ostringstream s;
      s << r.name() << ":" << node.source().begin.line << ": grid key \"" << part
        << "\": write the case key unquoted (contact.eta = [...]), as for --set";
      throw CaseError(s.str());
    }
    if (const toml::table* sub = node.as_table()) {
      collect_axes(r, *sub, key, lines, out);
      continue;
    }
    const toml::array* a = node.as_array();
    if (!a || a->is_array_of_tables())
      r.fail(path, "must be an array of the values to run (e.g. [1e-5, 1e-3])");
    if (a->empty()) r.fail(path, "must hold at least one value");
    GridAxis axis{key, path, {}, node.source().begin};
    for (const toml::node& e : *a) {
      if (e.is_table()) r.fail(path, "must be an array of values, not of tables");
      std::string text = source_text(lines, e.source());
      if (text.empty()) {  // not on record: formatted (a float may show all its digits)
        std::ostringstream s;
        e.visit([&s](const auto& v) {
          if constexpr (!toml::is_table<decltype(v)>) s << toml::toml_formatter{v};
        });
        text = s.str();
      }
      axis.values.push_back({text, e.is_string() ? *e.value<std::string>() : text});
    }
    out.push_back(std::move(axis));
  }
}

// A run's name: the template's placeholders filled in, or by default the
// [[run]]'s name then <last key part>_<value> for each grid key.
std::string name_of(const std::string& tmpl, const Entry& entry, const std::vector<std::string>& sets,
                    const std::vector<GridAxis>& axes, const std::vector<std::size_t>& at,
                    const std::string& sweep_file) {
  const std::string where = sweep_file + ": sweep.name \"" + tmpl + "\"";
  if (tmpl.empty()) {
    std::string name = entry.name;
    if (name.empty() && axes.empty())
      throw CaseError(sweep_file + ": " + entry.where + ".name: required key missing (or give sweep.name, a template)");
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const std::string& k = axes[i].key;
      if (!name.empty()) name += '_';
      name += k.substr(k.rfind('.') + 1);
      name += '_';
      name += axes[i].values[at[i]].name_text;
    }
    return name;
  }
  std::string name;
  for (std::size_t i = 0; i < tmpl.size(); ++i) {
    if (tmpl[i] == '}') throw CaseError(where + ": a '}' without its '{'");
    if (tmpl[i] != '{') {
      name += tmpl[i];
      continue;
    }
    const auto close = tmpl.find('}', i);
    if (close == std::string::npos) throw CaseError(where + ": a '{' without its '}'");
    const std::string p = tmpl.substr(i + 1, close - i - 1);
    i = close;
    if (p == "run") {
      if (entry.name.empty())
        throw CaseError(where + ": {run} needs a name in every [[run]] (" + entry.where + " has none)");
      name += entry.name;
      continue;
    }
    // The key as written, or its last part when only one key ends so.
    std::vector<std::string> hits;
    std::string value, list;
    for (const std::string& s : sets) {
      const std::string k = override_key(s);
      if (!list.empty()) list += ", ";
      list += k;
      if (k == p || k.ends_with("." + p)) {
        if (k == p) hits.clear();
        hits.push_back(k);
        value = name_text_of(trim(s.substr(s.find('=') + 1)));
        if (k == p) break;
      }
    }
    if (hits.empty())
      throw CaseError(where + ": {" + p + "} is neither {run} nor a key the run sets (" +
                      (list.empty() ? "it sets none" : list) + ")");
    if (hits.size() > 1)
      throw CaseError(where + ": {" + p + "} could be " + hits[0] + " or " + hits[1] + ": write the whole key");
    name += value;
  }
  return name;
}

bool folder_name_ok(const std::string& n) {
  static const std::regex ok("[A-Za-z0-9_+=-][A-Za-z0-9._+=-]*");
  return std::regex_match(n, ok);
}

SlurmSpec read_slurm(CaseReader& r) {
  SlurmSpec s;
  // Slurm's own forms: minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS.
  static const std::regex time_form("[0-9]+(:[0-9]+){0,2}|[0-9]+-[0-9]+(:[0-9]+){0,2}");
  static const std::regex mem_form("[0-9]+[KMGT]?");
  s.partition = r.text("slurm.partition", "");
  s.time = r.text("slurm.time", "");
  if (!s.time.empty() && !std::regex_match(s.time, time_form))
    r.fail("slurm.time", "must be a Slurm time limit: minutes, HH:MM:SS or D-HH:MM:SS");
  s.mem = r.text("slurm.mem", "");
  if (!s.mem.empty() && !std::regex_match(s.mem, mem_form))
    r.fail("slurm.mem", "must be a Slurm memory size per node: a number with K, M, G or T (e.g. 2G)");
  s.account = r.text("slurm.account", "");
  s.qos = r.text("slurm.qos", "");
  s.cpus = r.integer("slurm.cpus", 1, 1, 4096);
  s.max_running = r.integer("slurm.max_running", 0, 0, 1000000);
  s.options = strings_at(r, "slurm.options", "further sbatch options, e.g. \"--constraint=amd\"");
  for (const std::string& o : s.options)
    if (!o.starts_with("-") || o.find('\n') != std::string::npos)
      r.fail("slurm.options", "\"" + o + "\" is not an sbatch option (--name=value)");
  return s;
}

}  // namespace

std::string override_key(const std::string& assignment) { return assignment.substr(0, assignment.find('=')); }

SweepSpec read_sweep(const std::string& file) {
  const std::string text = read_text(file);
  CaseReader r = CaseReader::from_string(text, file);
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l.ends_with('\r') ? l.substr(0, l.size() - 1) : l);
  }
  const fs::path folder = fs::path(file).parent_path();
  SweepSpec spec;
  spec.file = file;

  // The [sweep] table is what tells a sweep file from a case file (a run
  // of one, or the shipped-files test, can tell which it was given).
  if (const toml::node* t = r.table().get("sweep"); !t || !t->is_table())
    throw CaseError(file + ": not a sweep file: it has no [sweep] table (base, name, set; may be empty)");
  const std::string tmpl = r.text("sweep.name", "");
  r.text("sweep.description", "");  // for the reader of the file
  const std::vector<std::string> common = assignments_at(r, "sweep.set");
  const std::string base = r.has("sweep.base") ? case_path(r, "sweep.base", folder) : std::string();

  std::vector<Entry> entries;
  const std::size_t n_runs = r.table_count("run");
  for (std::size_t i = 0; i < n_runs; ++i) {
    const std::string at = "run[" + std::to_string(i) + "]";
    Entry e{r.text(at + ".name", ""), {}, assignments_at(r, at + ".set"), at};
    if (r.has(at + ".case"))
      e.case_file = case_path(r, at + ".case", folder);
    else if (!base.empty())
      e.case_file = base;
    else
      throw CaseError(file + ": " + at + ".case: required key missing (the run's case file, or give sweep.base)");
    entries.push_back(std::move(e));
  }

  std::vector<GridAxis> axes;
  if (const toml::node* g = r.table().at_path("grid").node()) {
    if (!g->is_table()) r.fail("grid", "must be a table of keys and their values ([grid])");
    collect_axes(r, *g->as_table(), "", lines, axes);
    if (axes.empty()) r.fail("grid", "holds no key to vary");
    r.accept_table("grid");
  }
  // File order, so the first key written varies slowest (toml++ keeps keys sorted).
  std::stable_sort(axes.begin(), axes.end(), [](const GridAxis& a, const GridAxis& b) {
    return a.at.line != b.at.line ? a.at.line < b.at.line : a.at.column < b.at.column;
  });
  if (entries.empty()) {
    if (base.empty())
      throw CaseError(file + ": sweep.base: required key missing (the case file the runs start from)");
    if (axes.empty()) throw CaseError(file + ": nothing to run: give [grid] keys or [[run]] entries");
    entries.push_back({"", base, {}, "sweep"});
  }

  spec.report = r.boolean("report.enabled", true);
  spec.report_title = r.text("report.title", "");
  if (r.has("report.strips")) spec.report_strips = strings_at(r, "report.strips", "fields, or [\"none\"]");
  spec.csl_form = r.choice("csl.form", "log", {"log", "power", "none"});
  spec.csl_p_ref = r.number("csl.p_ref", 0.0, Range::positive(), "Pa");
  spec.slurm = read_slurm(r);
  r.finish();

  std::size_t per_entry = 1;
  for (const GridAxis& a : axes) {
    per_entry *= a.values.size();
    if (per_entry * entries.size() > kMaxRuns)
      throw CaseError(file + ": the grid makes more than " + std::to_string(kMaxRuns) + " runs");
  }
  std::map<std::string, std::size_t> seen;  // name -> index
  for (const Entry& e : entries) {
    std::vector<std::size_t> at(axes.size(), 0);
    for (std::size_t k = 0; k < per_entry; ++k) {
      SweepRun run{{}, e.case_file, common};
      run.sets.insert(run.sets.end(), e.sets.begin(), e.sets.end());
      for (std::size_t i = 0; i < axes.size(); ++i) run.sets.push_back(axes[i].key + "=" + axes[i].values[at[i]].set_text);
      // One key set at two levels would leave the winner to the order of
      // application: refused, so a run is what its file says.
      std::set<std::string> keys;
      for (const std::string& s : run.sets)
        if (!keys.insert(override_key(s)).second)
          throw CaseError(file + ": " + e.where + ": " + override_key(s) +
                          " is set twice (sweep.set, the run's set and [grid] must not share a key)");
      run.name = name_of(tmpl, e, run.sets, axes, at, file);
      if (!folder_name_ok(run.name))
        throw CaseError(file + ": run name \"" + run.name +
                        "\" cannot name a folder (letters, digits and ._+=- only; set sweep.name)");
      if (auto [it, fresh] = seen.emplace(run.name, spec.runs.size()); !fresh)
        throw CaseError(file + ": runs " + std::to_string(it->second) + " and " + std::to_string(spec.runs.size()) +
                        " are both named \"" + run.name + "\" (make sweep.name tell them apart)");
      for (const std::string& s : run.sets)
        if (std::find(spec.keys.begin(), spec.keys.end(), override_key(s)) == spec.keys.end())
          spec.keys.push_back(override_key(s));
      spec.runs.push_back(std::move(run));
      // The next grid point: the last key fastest.
      for (std::size_t i = axes.size(); i-- > 0;) {
        if (++at[i] < axes[i].values.size()) break;
        at[i] = 0;
      }
    }
  }
  return spec;
}

void check_runs(const SweepSpec& spec) {
  std::vector<std::string> bad;
  for (const SweepRun& run : spec.runs) {
    std::string sets;
    for (const auto& s : run.sets) sets += " --set " + s;
    try {
      auto r = reader_of(case_source(run.case_file, run.sets));
      check_case(r);
      continue;
    } catch (const CaseError& e) {
      bad.push_back("run " + run.name + " (" + run.case_file + sets + "): " + e.what());
    } catch (const InputError& e) {
      bad.push_back("run " + run.name + " (" + run.case_file + sets + "): invalid input: " + e.what());
    }
  }
  if (bad.empty()) return;
  std::string msg = spec.file + ": " + std::to_string(bad.size()) + " of " + std::to_string(spec.runs.size()) +
                    " runs are invalid (nothing was run):";
  constexpr std::size_t kShown = 10;
  for (std::size_t i = 0; i < bad.size() && i < kShown; ++i) msg += "\n  " + bad[i];
  if (bad.size() > kShown) msg += "\n  ... and " + std::to_string(bad.size() - kShown) + " more";
  throw CaseError(msg);
}

}  // namespace sb::cases
