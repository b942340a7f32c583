// The paper each case key comes from: the one thing the readers cannot
// record (keys.h prints it beside what they do record). A source names the
// seed paper (/work/shared/seeds/000_*.txt ... 004_*.txt, tabulated in
// PARAMETERS.md) and its table, equation or section, or "shearband" for a
// setting of the code's own (numerics, outputs, file handling).
//
// tests/test_keys.cpp fails when a key of the reference has no entry here,
// or an entry names a key no reader asks for.
#pragma once

#include <string>
#include <vector>

namespace sb::cases {

struct KeySource {
  const char* key;     // as the reference prints it: contact.kn, specimen.imperfection[].radius, contact.wall.*
  const char* source;  // "003 Table 1; 001 Table 2", "shearband"
};

const std::vector<KeySource>& key_sources();
// The entry for a key; "" when there is none.
std::string key_source(const std::string& key);

}  // namespace sb::cases
