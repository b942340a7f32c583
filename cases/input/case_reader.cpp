#include "cases/input/case_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace sb::cases {

namespace {

std::string fmt_number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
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

}  // namespace

std::string Range::describe() const {
  const bool has_lo = lo > -1e299, has_hi = hi < 1e299;
  if (has_lo && has_hi)
    return std::string("must be in ") + (lo_open ? "(" : "[") + fmt_number(lo) + ", " + fmt_number(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return std::string("must be ") + (lo_open ? "> " : ">= ") + fmt_number(lo);
  if (has_hi) return std::string("must be ") + (hi_open ? "< " : "<= ") + fmt_number(hi);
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
  if (!has(path)) return fallback;
  return number(path, r, unit);
}

double CaseReader::number(std::string_view path, Range r, std::string_view unit) {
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

std::int64_t CaseReader::integer(std::string_view path, std::int64_t fallback, std::int64_t lo, std::int64_t hi) {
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
  use(path);
  const toml::node* n = find(path);
  if (!n) return fallback;
  auto b = n->as_boolean();
  if (!b) fail(path, "must be true or false");
  return b->get();
}

std::string CaseReader::text(std::string_view path, std::string fallback) {
  use(path);
  const toml::node* n = find(path);
  if (!n) return fallback;
  auto s = n->as_string();
  if (!s) fail(path, "must be a string");
  return s->get();
}

std::string CaseReader::choice(std::string_view path, std::string fallback, const std::vector<std::string>& allowed) {
  const std::string v = text(path, std::move(fallback));
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  fail(path, "must be one of " + list);
}

Vec2 CaseReader::vec2(std::string_view path, Vec2 fallback, std::string_view unit) {
  if (!has(path)) {
    use(path);
    return fallback;
  }
  const auto v = numbers(path, Range{}, unit);
  if (v.size() != 2) fail(path, "must be a pair [x, y] (" + std::string(unit) + ")");
  return {v[0], v[1]};
}

std::vector<double> CaseReader::numbers(std::string_view path, Range r, std::string_view unit) {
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
  const toml::node* n = find(path);
  if (!n) return 0;
  auto arr = n->as_array();
  if (!arr || !arr->is_array_of_tables()) fail(path, "must be an array of tables ([[" + std::string(path) + "]])");
  return arr->size();
}

void CaseReader::accept_table(std::string_view path) { use(path); }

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

}  // namespace sb::cases
