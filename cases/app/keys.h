// The key reference: `shearband keys [--markdown]`.
//
// Every case key with its type, default, allowed range and unit as the
// readers check them (CaseReader's records of each reading call, case_reader.h),
// when it is read (the probe cases that reach it, key_probes.h) and the paper
// it comes from (key_sources.h). Nothing here restates a range or a default:
// they are what the validation of `shearband check` asked for, so the
// reference cannot drift from it. README.md's key tables are the Markdown
// form (tests/readme_keys.sh fails when they differ).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "cases/input/case_reader.h"

namespace sb::cases {

struct KeyRow {
  KeyQuery key;                    // as printed: fields that differ between probes joined with " or "
  std::vector<KeyQuery> variants;  // each distinct record of the key
  std::string kinds;               // the case kinds that read it ("" : every kind): case.kind = "biaxial"
  std::string when;                // within those kinds ("" : always): contact.law = "rrlinear" | ...
  std::string source;              // the paper (key_sources.h); "" if the table has none
  std::set<std::size_t> probes;    // the probes that read it (indices into key_probes())
};

// Every key the probes read, in reading order (the readers' own order,
// keys only a variation reads placed where that variation reads them).
std::vector<KeyRow> key_rows();

// As printed: the keys of a table that inherits [contact]'s (a default of
// "[contact]'s", same type, range and unit) folded into one row per table,
// "contact.wall.*".
std::vector<KeyRow> key_reference();

std::string keys_text(const std::vector<KeyRow>& rows);
// One table per section ([case], [world], ...), the case kind in its
// heading when only one reads it.
std::string keys_markdown(const std::vector<KeyRow>& rows);

}  // namespace sb::cases
