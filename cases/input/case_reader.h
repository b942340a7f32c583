// Reading and validating case files (TOML).
//
// Every value is read through CaseReader, which checks its type and range
// and remembers that the key was used; finish() then rejects every key the
// case did not use (a misspelt key is an error, never silently ignored).
// Errors name the file, the line, the key, the value and the allowed range:
//   cases/quick/x.toml:12: contact.kn = -5: must be > 0 (N/m)
// Overrides from the command line (--set section.key=value) are applied to
// the parsed table before reading, so they are validated like the file.
//
// Every reading call is also recorded (queries()): the key, its type,
// default, allowed range and unit exactly as the call checks them. The key
// reference (`shearband keys`, cases/app/keys.h) is those records, so the
// reference and the validation cannot drift apart.
#pragma once

#include "core/types.h"

#include <toml++/toml.h>

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sb::cases {

struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Allowed interval of a number; open ends exclude the bound.
struct Range {
  double lo = -1e300, hi = 1e300;
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0.0, 1e300, true, false}; }
  static Range non_negative() { return {0.0, 1e300, false, false}; }
  static Range unit_open() { return {0.0, 1.0, false, true}; }  // [0, 1)
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range at_least(double a) { return {a, 1e300, false, false}; }
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string describe() const;  // "must be > 0", for errors
  std::string interval() const;  // "> 0", "[0, 1)", "any", for the key reference
};

// One key as a reading call asked for it. The path has its array indices
// dropped (specimen.imperfection[2].radius -> specimen.imperfection[].radius).
struct KeyQuery {
  std::string path;
  std::string type;      // "number", "integer", "boolean", "string", "[x, y]", "array of numbers", ...
  std::string fallback;  // the value a missing key takes, or "required"
  std::string allowed;   // "> 0", "[0, 1)", "\"a\" | \"b\"", ... ("" when the type says it all)
  std::string unit;      // as errors give it: "N/m", "m, generation box", ...
  bool operator==(const KeyQuery&) const = default;
};

// What the key reference says of a key where its reading call cannot say
// it: a default inherited from another table, a number that may also be a
// word, a key read outside the typed calls. Empty fields keep the call's.
struct KeyNote {
  std::string type, fallback, allowed, unit;
};

class CaseReader {
 public:
  // Parse a file (CaseError with the parser's line on a syntax error).
  static CaseReader from_file(const std::string& path);
  static CaseReader from_string(std::string_view text, std::string name);

  // Apply "a.b.c=value" (value parsed as a TOML value; bare words are
  // strings). The key must already exist in the file or its section.
  void set(std::string_view assignment);

  bool has(std::string_view path) const;
  double number(std::string_view path, double fallback, Range r, std::string_view unit);
  double number(std::string_view path, Range r, std::string_view unit);  // required
  std::int64_t integer(std::string_view path, std::int64_t fallback, std::int64_t lo, std::int64_t hi,
                       std::string_view unit = "");
  std::int64_t integer(std::string_view path, std::int64_t lo, std::int64_t hi, std::string_view unit);  // required
  bool boolean(std::string_view path, bool fallback);
  std::string text(std::string_view path, std::string fallback);
  std::string text(std::string_view path);  // required
  std::string choice(std::string_view path, std::string fallback, const std::vector<std::string>& allowed);
  Vec2 vec2(std::string_view path, Vec2 fallback, std::string_view unit);
  Vec2 vec2(std::string_view path, std::string_view unit);  // required
  std::vector<double> numbers(std::string_view path, Range r, std::string_view unit);  // required array
  // An optional array: `fallback` when the key is missing.
  std::vector<double> numbers(std::string_view path, std::vector<double> fallback, Range r, std::string_view unit);
  // Arrays of tables ([[stage]]): their count; element paths are "stage[2].key".
  std::size_t table_count(std::string_view path) const;
  // Mark a whole table as read (a section echoed verbatim, e.g. notes).
  void accept_table(std::string_view path);

  // Reject unused keys (all of them in one message).
  void finish() const;

  // Every key asked for so far, in the order first asked, notes applied.
  std::vector<KeyQuery> queries() const;
  // A note on a key (before or after its reading call; a later note's
  // fields win). A key no call reads is recorded from the note alone.
  void document(std::string_view path, const KeyNote& note);

  const std::string& name() const { return name_; }
  const toml::table& table() const { return root_; }
  // Throw a CaseError located at `path` (for checks that involve several keys).
  [[noreturn]] void fail(std::string_view path, const std::string& why) const;

 private:
  CaseReader(toml::table root, std::string name) : root_(std::move(root)), name_(std::move(name)) {}
  const toml::node* find(std::string_view path) const;
  std::string where(std::string_view path) const;
  void use(std::string_view path) { used_.insert(std::string(path)); }
  void record(std::string_view path, std::string type, std::string fallback, std::string allowed,
              std::string_view unit) const;
  // The typed reads, unrecorded (the public calls record, then read).
  double read_number(std::string_view path, Range r, std::string_view unit);
  std::int64_t read_integer(std::string_view path, std::int64_t fallback, std::int64_t lo, std::int64_t hi);
  std::string read_text(std::string_view path, std::string fallback);
  std::vector<double> read_numbers(std::string_view path, Range r, std::string_view unit);
  void collect_unused(const toml::node& n, const std::string& prefix, std::vector<std::string>& out) const;

  toml::table root_;
  std::string name_;
  std::set<std::string> used_;
  std::set<std::string> overridden_;
  // The key records (mutable: table_count() is const and records too).
  mutable std::vector<KeyQuery> queries_;
  std::map<std::string, KeyNote> notes_;
};

}  // namespace sb::cases
