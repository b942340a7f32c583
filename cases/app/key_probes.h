// The probe cases of the key reference (`shearband keys`, keys.h): small
// valid case texts that, read by the same readers `shearband check` runs,
// reach every key a case file can have. One root per case kind; every
// other probe varies its parent in one way (a contact law, a specimen
// kind, a section given), and that variation is the condition the
// reference prints for the keys only it reaches ("when").
//
// A new branch in a reader that reads new keys needs a probe here;
// tests/test_keys.cpp fails when a shipped case file reads a key no probe
// reaches.
#pragma once

#include <string>
#include <vector>

namespace sb::cases {

struct KeyProbe {
  std::string label;  // the variation, as a condition: contact.law = "rrlinear"
  int parent;         // index of the probe it varies; -1 for a root (label: its case.kind)
  std::string text;   // the whole case file
};

const std::vector<KeyProbe>& key_probes();

}  // namespace sb::cases
