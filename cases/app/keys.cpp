#include "cases/app/keys.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "cases/app/key_probes.h"
#include "cases/app/key_sources.h"
#include "cases/app/run.h"

namespace sb::cases {

namespace {

// A probe's records, read by `shearband check`'s own validation.
std::vector<KeyQuery> queries_of(const KeyProbe& p) {
  auto r = CaseReader::from_string(p.text, "key probe (" + p.label + ")");
  check_case(r);
  return r.queries();
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : sep) + p;
  return s;
}

// Distinct values of one field over the variants, joined with " or ".
std::string merged(const std::vector<KeyQuery>& v, std::string KeyQuery::*field) {
  std::vector<std::string> seen;
  for (const auto& q : v)
    if (std::find(seen.begin(), seen.end(), q.*field) == seen.end()) seen.push_back(q.*field);
  return join(seen, " or ");
}

void add_once(std::vector<std::string>& list, const std::string& s) {
  if (std::find(list.begin(), list.end(), s) == list.end()) list.push_back(s);
}

int root_of(const std::vector<KeyProbe>& probes, std::size_t i) {
  int p = static_cast<int>(i);
  while (probes[static_cast<std::size_t>(p)].parent >= 0) p = probes[static_cast<std::size_t>(p)].parent;
  return p;
}

// The labels from below the root down to probe i: specimen.kind = "hex", [[specimen.imperfection]] a circle.
std::string chain_of(const std::vector<KeyProbe>& probes, std::size_t i) {
  std::vector<std::string> labels;
  for (int p = static_cast<int>(i); probes[static_cast<std::size_t>(p)].parent >= 0;
       p = probes[static_cast<std::size_t>(p)].parent)
    labels.insert(labels.begin(), probes[static_cast<std::size_t>(p)].label);
  return join(labels, ", ");
}

// Conditions on one key ("contact.law = \"a\"", "contact.law = \"b\"")
// read as one: contact.law = "a" | "b".
std::string either(const std::vector<std::string>& conds) {
  if (conds.size() < 2) return join(conds, "");
  const auto eq = conds[0].find(" = ");
  if (eq == std::string::npos) return join(conds, " or ");
  const std::string key = conds[0].substr(0, eq + 3);
  std::vector<std::string> values;
  for (const auto& c : conds) {
    if (c.compare(0, key.size(), key) != 0 || c.find(", ") != std::string::npos) return join(conds, " or ");
    values.push_back(c.substr(key.size()));
  }
  return key + join(values, " | ");
}

// Which case kinds read the key, and when within them: a probe that reads
// it while its parent does not is a condition; a child of a reading probe
// that does not read it is an exception ("unless").
void place(KeyRow& row, const std::vector<KeyProbe>& probes) {
  std::set<int> roots;
  std::vector<std::string> conds, unless;
  bool always = false;
  for (const std::size_t i : row.probes) {
    roots.insert(root_of(probes, i));
    const int parent = probes[i].parent;
    if (parent < 0)
      always = true;
    else if (!row.probes.count(static_cast<std::size_t>(parent)))
      add_once(conds, chain_of(probes, i));
    for (std::size_t c = 0; c < probes.size(); ++c)
      if (probes[c].parent == static_cast<int>(i) && !row.probes.count(c)) add_once(unless, probes[c].label);
  }
  std::size_t n_roots = 0;
  for (const auto& p : probes) n_roots += p.parent < 0;
  std::vector<std::string> kinds;
  if (roots.size() < n_roots)
    for (const int r : roots) kinds.push_back(probes[static_cast<std::size_t>(r)].label);
  row.kinds = join(kinds, " or ");
  row.when = always ? "" : either(conds);
  if (!unless.empty()) row.when += (row.when.empty() ? "unless " : "; unless ") + join(unless, " or ");
}

void finish_row(KeyRow& row, const std::vector<KeyProbe>& probes) {
  row.key.path = row.variants.front().path;
  row.key.type = merged(row.variants, &KeyQuery::type);
  row.key.fallback = merged(row.variants, &KeyQuery::fallback);
  row.key.allowed = merged(row.variants, &KeyQuery::allowed);
  row.key.unit = merged(row.variants, &KeyQuery::unit);
  place(row, probes);
  row.source = key_source(row.key.path);
}

std::string section_of(const std::string& path) {
  return path.substr(0, path.find_first_of(".["));
}

std::string escaped(const std::string& cell) {
  std::string s;
  for (const char c : cell) s += c == '|' ? std::string("\\|") : std::string(1, c);
  return s;
}

// The sections in first-read order, each with its rows.
std::vector<std::pair<std::string, std::vector<const KeyRow*>>> sections(const std::vector<KeyRow>& rows) {
  std::vector<std::pair<std::string, std::vector<const KeyRow*>>> out;
  for (const KeyRow& r : rows) {
    const std::string s = section_of(r.key.path);
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == s; });
    if (it == out.end()) it = out.insert(out.end(), {s, {}});
    it->second.push_back(&r);
  }
  return out;
}

// The kinds every row of a section shares ("" if they differ or all read it).
std::string shared_kinds(const std::vector<const KeyRow*>& rows) {
  for (const KeyRow* r : rows)
    if (r->kinds != rows.front()->kinds) return "";
  return rows.front()->kinds;
}

std::string when_in(const KeyRow& r, const std::string& section_kinds) {
  if (r.kinds.empty() || r.kinds == section_kinds) return r.when;
  return r.kinds + (r.when.empty() ? "" : ", " + r.when);
}

const char* kLegend =
    "default: the value a missing key takes. allowed: what the validation accepts. when: the condition\n"
    "under which the key is read (a key given where it is not read is an error). source: the seed paper\n"
    "(000-004) and its table, equation or section, or shearband for the code's own settings.\n";

}  // namespace

std::vector<KeyRow> key_rows() {
  const auto& probes = key_probes();
  std::vector<KeyRow> rows;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    // A key first read here goes before the next key this probe reads that
    // the rows hold already (so a law's keys sit among [contact]'s).
    std::vector<KeyRow> pending;
    auto flush_before = [&](std::size_t at) {
      rows.insert(rows.begin() + static_cast<std::ptrdiff_t>(at), pending.begin(), pending.end());
      const std::size_t n = pending.size();
      pending.clear();
      return at + n;
    };
    for (const KeyQuery& q : queries_of(probes[i])) {
      auto it =
          std::find_if(rows.begin(), rows.end(), [&](const KeyRow& r) { return r.variants.front().path == q.path; });
      auto pend = std::find_if(pending.begin(), pending.end(),
                               [&](const KeyRow& r) { return r.variants.front().path == q.path; });
      KeyRow* row = nullptr;
      if (it != rows.end()) {
        row = &rows[flush_before(static_cast<std::size_t>(it - rows.begin()))];
      } else if (pend != pending.end()) {
        row = &*pend;
      } else {
        pending.push_back({});
        row = &pending.back();
      }
      if (std::find(row->variants.begin(), row->variants.end(), q) == row->variants.end()) row->variants.push_back(q);
      row->probes.insert(i);
    }
    flush_before(rows.size());
  }
  for (KeyRow& r : rows) finish_row(r, probes);
  return rows;
}

std::vector<KeyRow> key_reference() {
  const std::vector<KeyRow> rows = key_rows();
  auto find = [&](const std::string& path) -> const KeyRow* {
    for (const KeyRow& r : rows)
      if (r.key.path == path) return &r;
    return nullptr;
  };
  std::vector<KeyRow> out;
  std::map<std::string, std::size_t> folded;  // "contact.wall" -> its row in out
  for (const KeyRow& r : rows) {
    // contact.wall.kn with default "[contact]'s": folds into contact.wall.* when
    // contact.kn has the same type, range and unit.
    const std::string& f = r.key.fallback;
    const std::string base = f.size() > 4 && f.front() == '[' && f.ends_with("]'s") ? f.substr(1, f.size() - 4) : "";
    const auto dot = r.key.path.rfind('.');
    const std::string table = r.key.path.substr(0, dot), name = r.key.path.substr(dot + 1);
    const KeyRow* own = base.empty() || !table.starts_with(base + ".") ? nullptr : find(base + "." + name);
    if (!own || own->key.type != r.key.type || own->key.allowed != r.key.allowed || own->key.unit != r.key.unit) {
      out.push_back(r);
      continue;
    }
    auto [at, fresh] = folded.try_emplace(table, out.size());
    if (fresh) {
      KeyRow t;
      t.key = {table + ".*", "table", f, "", ""};
      // The base table's own keys the sub-table does not read.
      std::vector<std::string> but;
      for (const KeyRow& b : rows)
        if (b.key.path.starts_with(base + ".") && b.key.path.find('.', base.size() + 1) == std::string::npos &&
            !find(table + b.key.path.substr(base.size())))
          but.push_back(b.key.path.substr(base.size() + 1));
      t.key.allowed = "every key of [" + base + "]" + (but.empty() ? "" : " but " + join(but, ", "));
      t.variants = {t.key};
      out.push_back(t);
    }
    out[at->second].probes.insert(r.probes.begin(), r.probes.end());
  }
  for (const auto& [table, at] : folded) {
    place(out[at], key_probes());
    out[at].source = key_source(out[at].key.path);
  }
  return out;
}

std::string keys_text(const std::vector<KeyRow>& rows) {
  // One line a key (for grep): the fields that say something, in the Markdown's order.
  std::ostringstream s;
  s << kLegend << "\n";
  for (const KeyRow& r : rows) {
    std::string l = r.key.path + "  " + r.key.type + "; default " + r.key.fallback;
    if (!r.key.allowed.empty()) l += "; allowed " + r.key.allowed;
    if (!r.key.unit.empty()) l += "; unit " + r.key.unit;
    if (const std::string w = when_in(r, ""); !w.empty()) l += "; when " + w;
    s << l << "; source " << (r.source.empty() ? "(none)" : r.source) << "\n";
  }
  return s.str();
}

std::string keys_markdown(const std::vector<KeyRow>& rows) {
  std::ostringstream s;
  s << kLegend;
  for (const auto& [section, list] : sections(rows)) {
    const std::string kinds = shared_kinds(list);
    s << "\n#### `[" << section << "]`" << (kinds.empty() ? "" : " (" + kinds + ")") << "\n\n";
    s << "| key | type | default | allowed | unit | when | source |\n|---|---|---|---|---|---|---|\n";
    for (const KeyRow* r : list)
      s << "| `" << r->key.path << "` | " << escaped(r->key.type) << " | " << escaped(r->key.fallback) << " | "
        << escaped(r->key.allowed) << " | " << escaped(r->key.unit) << " | " << escaped(when_in(*r, kinds)) << " | "
        << escaped(r->source) << " |\n";
  }
  s << "\n";  // a blank line ends the last table before whatever follows it
  return s.str();
}

}  // namespace sb::cases
