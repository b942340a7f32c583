#include "cases/input/case_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

namespace sb::cases {

namespace {

// The shortest text that reads back as v: 0.5, 2600, 8e6, 1e-5.
std::string fmt_number(double v) {
  char buf[64];
  const double a = std::fabs(v);
  const bool sci = a != 0.0 && (a >= 1e5 || a < 1e-3);
  const auto format = sci ? std::chars_format::scientific : std::chars_format::fixed;
  const auto end = std::to_chars(buf, buf + sizeof buf, v, format).ptr;
  std::string s(buf, end);
  if (const auto e = s.find('e'); e != std::string::npos) {  // 8e+06 -> 8e6
    std::string exp = s.substr(e + 1);
    const bool neg = exp[0] == '-';
    exp.erase(0, exp.find_first_not_of("+-0"));
    s = s.substr(0, e + 1) + (neg ? "-" : "") + exp;
  }
  return s;
}

std::string describe_value(const toml::node& n) {
  std::ostringstream s;
  n.visit([&s](const auto& v) {
    if constexpr (toml::is_string<decltype(v)>)
      s << '"' << v.get() << '"';
    else if constexpr (toml::is_value<decltype(v)>)
      s << v.get();
    else
      s << toml::toml_formatter{v};
  });
  return s.str();
}

std::string integer_interval(std::int64_t lo, std::int64_t hi) {
  if (hi == INT64_MAX) return ">= " + std::to_string(lo);
  return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

// "stage[2].x" -> "stage[].x": one key for every element of an array of tables.
std::string key_pattern(std::string_view path) {
  std::string out;
  bool in_index = false;
  for (const char c : path) {
    if (c == '[') in_index = true;
    if (c == ']') in_index = false;
    if (!in_index || c == '[') out += c;
  }
  return out;
}

// The non-empty fields of `note` replace those of `q` (a KeyQuery or a KeyNote).
template <class T>
void overlay(T& q, const KeyNote& note) {
  for (auto [field, value] : {std::pair{&q.type, &note.type}, {&q.fallback, &note.fallback},
                              {&q.allowed, &note.allowed}, {&q.unit, &note.unit}})
    if (!value->empty()) *field = *value;
}

}  // namespace

std::string Range::interval() const {
  const bool has_lo = lo > -1e299, has_hi = hi < 1e299;
  if (has_lo && has_hi)
    return (lo_open ? "(" : "[") + fmt_number(lo) + ", " + fmt_number(hi) + (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + fmt_number(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + fmt_number(hi);
  return "any";
}

std::string Range::describe() const {
  const bool has_lo = lo > -1e299, has_hi = hi < 1e299;
  if (has_lo && has_hi) return "must be in " + interval();
  if (has_lo || has_hi) return "must be " + interval();
  return "any number";
}

CaseReader CaseReader::from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseError(path + ": cannot open the case file");
  std::stringstream buf;
  buf << in.rdbuf();
  return from_string(buf.str(), path);
}

CaseReader CaseReader::from_string(std::string_view text, std::string name) {
  try {
    return CaseReader(toml::parse(text, name), name);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << name << ":" << e.source().begin.line << ": " << e.description();
    throw CaseError(s.str());
  }
}

const toml::node* CaseReader::find(std::string_view path) const {
  return root_.at_path(path).node();
}

bool CaseReader::has(std::string_view path) const { return find(path) != nullptr; }

std::string CaseReader::where(std::string_view path) const {
  if (overridden_.count(std::string(path))) return name_ + ": --set " + std::string(path);
  const toml::node* n = find(path);
  std::ostringstream s;
  s << name_;
  if (n && n->source().begin.line > 0) s << ":" << n->source().begin.line;
  s << ": " << path;
  return s.str();
}

void CaseReader::fail(std::string_view path, const std::string& why) const {
  const toml::node* n = find(path);
  std::string msg = where(path);
  if (n) msg += " = " + describe_value(*n);
  throw CaseError(msg + ": " + why);
}

void CaseReader::set(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw CaseError(name_ + ": --set " + std::string(assignment) + ": expected section.key=value");
  const std::string path(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  // The value as TOML ("1e-3", "true", "[1, 2]", "\"text\""); a bare word is a string.
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};
  }
  const auto dot = path.rfind('.');
  const std::string parent = dot == std::string::npos ? "" : path.substr(0, dot);
  const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
  toml::table* table = &root_;
  if (!parent.empty()) {
    toml::node* pn = root_.at_path(parent).node();
    if (!pn) {
      // Create missing sections (plain names only); unknown keys are still
      // caught by finish().
      std::string walked;
      std::stringstream ss(parent);
      std::string part;
      while (std::getline(ss, part, '.')) {
        walked += (walked.empty() ? "" : ".") + part;
        toml::node* next = root_.at_path(walked).node();
        if (!next) {
          // A plain name only: a part with brackets, or an empty one, is
          // not a section this could create (at_path would not find it).
          if (part.empty() || part.find_first_of("[]") != std::string::npos)
            throw CaseError(name_ + ": --set " + path + ": " + walked + " does not exist");
          table->insert(part, toml::table{});
          next = root_.at_path(walked).node();
          if (!next) throw CaseError(name_ + ": --set " + path + ": " + walked + " cannot be made a section");
        }
        if (!next->is_table()) throw CaseError(name_ + ": --set " + path + ": " + walked + " is not a section");
        table = next->as_table();
      }
    } else {
      if (!pn->is_table()) throw CaseError(name_ + ": --set " + path + ": " + parent + " is not a section");
      table = pn->as_table();
    }
  }
  table->insert_or_assign(key, *parsed.get("v"));
  overridden_.insert(path);
}

double CaseReader::number(std::string_view path, double fallback, Range r, std::string_view unit) {
  record(path, "number", fmt_number(fallback), r.interval(), unit);
  if (!has(path)) return fallback;
  return read_number(path, r, unit);
}

double CaseReader::number(std::string_view path, Range r, std::string_view unit) {
  record(path, "number", "required", r.interval(), unit);
  return read_number(path, r, unit);
}

double CaseReader::read_number(std::string_view path, Range r, std::string_view unit) {
  use(path);
  const toml::node* n = find(path);
  if (!n) throw CaseError(name_ + ": " + std::string(path) + ": required key missing (" + std::string(unit) + ")");
  double v;
  if (auto f = n->as_floating_point())
    v = f->get();
  else if (auto i = n->as_integer())
    v = static_cast<double>(i->get());
  else
    fail(path, "must be a number (" + std::string(unit) + ")");
  if (!std::isfinite(v) || !r.contains(v))
    fail(path, r.describe() + (unit.empty() ? "" : " (" + std::string(unit) + ")"));
  return v;
}

std::int64_t CaseReader::integer(std::string_view path, std::int64_t fallback, std::int64_t lo, std::int64_t hi,
                                 std::string_view unit) {
  record(path, "integer", std::to_string(fallback), integer_interval(lo, hi), unit);
  return read_integer(path, fallback, lo, hi);
}

std::int64_t CaseReader::integer(std::string_view path, std::int64_t lo, std::int64_t hi, std::string_view unit) {
  record(path, "integer", "required", integer_interval(lo, hi), unit);
  if (!has(path))
    throw CaseError(name_ + ": " + std::string(path) + ": required key missing (" + std::string(unit) + ")");
  return read_integer(path, 0, lo, hi);
}

std::int64_t CaseReader::read_integer(std::string_view path, std::int64_t fallback, std::int64_t lo, std::int64_t hi) {
  use(path);
  const toml::node* n = find(path);
  if (!n) return fallback;
  auto i = n->as_integer();
  if (!i) fail(path, "must be a whole number");
  if (i->get() < lo || i->get() > hi)
    fail(path, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return i->get();
}

bool CaseReader::boolean(std::string_view path, bool fallback) {
  record(path, "boolean", fallback ? "true" : "false", "", "");
  use(path);
  const toml::node* n = find(path);
  if (!n) return fallback;
  auto b = n->as_boolean();
  if (!b) fail(path, "must be true or false");
  return b->get();
}

std::string CaseReader::text(std::string_view path, std::string fallback) {
  record(path, "string", '"' + fallback + '"', "", "");
  return read_text(path, std::move(fallback));
}

std::string CaseReader::text(std::string_view path) {
  record(path, "string", "required", "", "");
  if (!has(path)) throw CaseError(name_ + ": " + std::string(path) + ": required key missing (a string)");
  return read_text(path, "");
}

std::string CaseReader::read_text(std::string_view path, std::string fallback) {
  use(path);
  const toml::node* n = find(path);
  if (!n) return fallback;
  auto s = n->as_string();
  if (!s) fail(path, "must be a string");
  return s->get();
}

std::string CaseReader::choice(std::string_view path, std::string fallback, const std::vector<std::string>& allowed) {
  std::string options;
  for (const auto& a : allowed) options += (options.empty() ? "\"" : " | \"") + a + "\"";
  record(path, "string", '"' + fallback + '"', options, "");
  const std::string v = read_text(path, std::move(fallback));
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  fail(path, "must be one of " + list);
}

Vec2 CaseReader::vec2(std::string_view path, Vec2 fallback, std::string_view unit) {
  record(path, "[x, y]", "[" + fmt_number(fallback.x()) + ", " + fmt_number(fallback.y()) + "]", "", unit);
  if (!has(path)) {
    use(path);
    return fallback;
  }
  const auto v = read_numbers(path, Range{}, unit);
  if (v.size() != 2) fail(path, "must be a pair [x, y] (" + std::string(unit) + ")");
  return {v[0], v[1]};
}

Vec2 CaseReader::vec2(std::string_view path, std::string_view unit) {
  record(path, "[x, y]", "required", "", unit);
  const auto v = read_numbers(path, Range{}, unit);
  if (v.size() != 2) fail(path, "must be a pair [x, y] (" + std::string(unit) + ")");
  return {v[0], v[1]};
}

std::vector<double> CaseReader::numbers(std::string_view path, Range r, std::string_view unit) {
  record(path, "array of numbers", "required", r.interval() == "any" ? "" : "each " + r.interval(), unit);
  return read_numbers(path, r, unit);
}

std::vector<double> CaseReader::numbers(std::string_view path, std::vector<double> fallback, Range r,
                                        std::string_view unit) {
  std::string shown;
  for (const double v : fallback) shown += (shown.empty() ? "" : ", ") + fmt_number(v);
  record(path, "array of numbers", fallback.empty() ? "none" : "[" + shown + "]",
         r.interval() == "any" ? "" : "each " + r.interval(), unit);
  if (!has(path)) return fallback;
  return read_numbers(path, r, unit);
}

std::vector<double> CaseReader::read_numbers(std::string_view path, Range r, std::string_view unit) {
  use(path);
  const toml::node* n = find(path);
  if (!n) throw CaseError(name_ + ": " + std::string(path) + ": required key missing (" + std::string(unit) + ")");
  auto arr = n->as_array();
  if (!arr) fail(path, "must be an array of numbers (" + std::string(unit) + ")");
  std::vector<double> out;
  for (const auto& e : *arr) {
    double v;
    if (auto f = e.as_floating_point())
      v = f->get();
    else if (auto i = e.as_integer())
      v = static_cast<double>(i->get());
    else
      fail(path, "must be an array of numbers (" + std::string(unit) + ")");
    if (!std::isfinite(v) || !r.contains(v)) fail(path, "every element " + r.describe() + " (" + std::string(unit) + ")");
    out.push_back(v);
  }
  return out;
}

std::size_t CaseReader::table_count(std::string_view path) const {
  record(path, "array of tables", "none", "", "");
  const toml::node* n = find(path);
  if (!n) return 0;
  auto arr = n->as_array();
  if (!arr || !arr->is_array_of_tables()) fail(path, "must be an array of tables ([[" + std::string(path) + "]])");
  return arr->size();
}

void CaseReader::accept_table(std::string_view path) {
  record(path, "table", "none", "any keys, echoed", "");
  use(path);
}

void CaseReader::collect_unused(const toml::node& n, const std::string& prefix, std::vector<std::string>& out) const {
  if (used_.count(prefix)) return;
  if (auto t = n.as_table()) {
    for (const auto& [k, v] : *t) collect_unused(v, prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str()), out);
    return;
  }
  if (auto a = n.as_array(); a && a->is_array_of_tables()) {
    for (std::size_t i = 0; i < a->size(); ++i) collect_unused(*a->get(i), prefix + "[" + std::to_string(i) + "]", out);
    return;
  }
  out.push_back(prefix);
}

void CaseReader::finish() const {
  std::vector<std::string> unused;
  collect_unused(root_, "", unused);
  if (unused.empty()) return;
  std::string msg;
  for (const auto& k : unused) msg += "\n  " + where(k) + ": unknown key";
  throw CaseError(name_ + ": " + std::to_string(unused.size()) + " unknown key(s) (misspelt, or not used by this case):" +
                  msg);
}

void CaseReader::record(std::string_view path, std::string type, std::string fallback, std::string allowed,
                        std::string_view unit) const {
  KeyQuery q{key_pattern(path), std::move(type), std::move(fallback), std::move(allowed), std::string(unit)};
  for (KeyQuery& e : queries_) {
    if (e.path != q.path) continue;
    if (e == q) return;
    if (e.type.empty()) {  // the place a note took (document() before the read)
      e = q;
      return;
    }
  }
  queries_.push_back(std::move(q));
}

void CaseReader::document(std::string_view path, const KeyNote& note) {
  const std::string p = key_pattern(path);
  overlay(notes_[p], note);
  for (const KeyQuery& e : queries_)
    if (e.path == p) return;
  queries_.push_back(KeyQuery{p, "", "", "", ""});  // keeps the key's place in the reading order
}

std::vector<KeyQuery> CaseReader::queries() const {
  std::vector<KeyQuery> out;
  for (KeyQuery q : queries_) {
    if (auto it = notes_.find(q.path); it != notes_.end()) overlay(q, it->second);
    if (std::find(out.begin(), out.end(), q) == out.end()) out.push_back(std::move(q));
  }
  return out;
}

}  // namespace sb::cases
