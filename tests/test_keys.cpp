// The key reference (`shearband keys`, cases/app/keys.h): it is what the
// readers check, it reaches every key the shipped cases read, and every key
// has its paper. The expected values below are written by hand from the
// readers and the papers (001 Table 2, 003 Table 1), not from the reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "cases/app/key_sources.h"
#include "cases/app/keys.h"
#include "cases/app/run.h"
#include "cases/input/case_reader.h"

using namespace sb::cases;

namespace {

const KeyRow* row_of(const std::vector<KeyRow>& rows, const std::string& key) {
  for (const KeyRow& r : rows)
    if (r.key.path == key) return &r;
  return nullptr;
}

}  // namespace

// A reading call records what it checks; indices of arrays of tables
// drop out; a note changes what the call cannot say; a key read twice the
// same way is one record.
TEST(KeyRecords, ACallRecordsWhatItChecks) {
  auto r = CaseReader::from_string("[a]\nx = 3\n[[t]]\ny = 1\n[[t]]\ny = 2\n", "t.toml");
  r.number("a.x", 2.0, Range::positive(), "m");
  r.number("a.x", 2.0, Range::positive(), "m");
  r.integer("a.n", 5, 1, INT64_MAX, "steps");
  r.choice("a.c", "one", {"one", "two"});
  for (std::size_t i = 0; i < r.table_count("t"); ++i) r.number("t[" + std::to_string(i) + "].y", Range{}, "N");
  r.number("a.k", 8e6, Range::closed(0.0, 1.0), "N/m");
  r.document("a.k", {"", "[a]'s", "", ""});
  const std::vector<KeyQuery> q = r.queries();
  const std::vector<KeyQuery> want = {
      {"a.x", "number", "2", "> 0", "m"},
      {"a.n", "integer", "5", ">= 1", "steps"},
      {"a.c", "string", "\"one\"", "\"one\" | \"two\"", ""},
      {"t", "array of tables", "none", "", ""},
      {"t[].y", "number", "required", "any", "N"},
      {"a.k", "number", "[a]'s", "[0, 1]", "N/m"},
  };
  EXPECT_EQ(q, want);
}

TEST(KeyReference, KnownKeysAsTheValidationReadsThem) {
  const auto rows = key_reference();
  const KeyRow* kn = row_of(rows, "contact.kn");
  ASSERT_NE(kn, nullptr);
  EXPECT_EQ(kn->key.type, "number");
  EXPECT_EQ(kn->key.fallback, "required");
  EXPECT_EQ(kn->key.allowed, "> 0");
  EXPECT_EQ(kn->key.unit, "N/m");
  EXPECT_EQ(kn->kinds, "");  // both case kinds read it
  EXPECT_EQ(kn->when, "");
  EXPECT_EQ(kn->source, "003 Table 1; 001 Table 2");

  const KeyRow* damping = row_of(rows, "world.local_damping");
  ASSERT_NE(damping, nullptr);
  EXPECT_EQ(damping->key.fallback, "0");
  EXPECT_EQ(damping->key.allowed, "[0, 1)");

  const KeyRow* kind = row_of(rows, "specimen.kind");
  ASSERT_NE(kind, nullptr);
  EXPECT_EQ(kind->key.fallback, "\"random\"");
  EXPECT_EQ(kind->key.allowed, "\"random\" | \"hex\"");
  EXPECT_EQ(kind->kinds, "case.kind = \"biaxial\"");

  const KeyRow* radius = row_of(rows, "specimen.radius");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->key.fallback, "0.005");  // m, 003 §3
  EXPECT_EQ(radius->when, "specimen.kind = \"hex\"");
  const KeyRow* d_min = row_of(rows, "specimen.diameter_min");
  ASSERT_NE(d_min, nullptr);
  EXPECT_EQ(d_min->when, "unless specimen.grading_d given or specimen.kind = \"hex\"");
  const KeyRow* centre = row_of(rows, "specimen.imperfection[].centre");
  ASSERT_NE(centre, nullptr);
  EXPECT_EQ(centre->key.fallback, "required");

  const KeyRow* eta = row_of(rows, "contact.eta");
  ASSERT_NE(eta, nullptr);
  EXPECT_EQ(eta->key.unit, "m");
  EXPECT_EQ(eta->when, "contact.law = \"iwashita_oda\"");
  const KeyRow* mu_r = row_of(rows, "contact.mu_r");
  ASSERT_NE(mu_r, nullptr);
  EXPECT_EQ(mu_r->when, "contact.law = \"rrlinear\" | \"moment_transfer\" | \"rolling_friction\"");
  const KeyRow* kr = row_of(rows, "contact.rolling_stiffness");
  ASSERT_NE(kr, nullptr);
  EXPECT_EQ(kr->key.type, "number or \"bardet_huang\"");
  EXPECT_EQ(kr->key.fallback, "\"bardet_huang\"");

  // The sub-tables take every key of [contact] but the law and the rule,
  // defaulting to [contact]'s; side walls are frictionless.
  for (const char* t : {"contact.wall.*", "contact.side_wall.*", "contact.membrane.*"}) {
    const KeyRow* sub = row_of(rows, t);
    ASSERT_NE(sub, nullptr) << t;
    EXPECT_EQ(sub->key.fallback, "[contact]'s") << t;
    EXPECT_EQ(sub->key.allowed, "every key of [contact] but law, stiffness") << t;
  }
  EXPECT_EQ(row_of(rows, "contact.wall.kn"), nullptr);
  const KeyRow* side = row_of(rows, "contact.side_wall.friction");
  ASSERT_NE(side, nullptr);
  EXPECT_EQ(side->key.fallback, "0");

  const KeyRow* every = row_of(rows, "output.record_every");
  ASSERT_NE(every, nullptr);
  EXPECT_EQ(every->key.type, "integer");
  EXPECT_EQ(every->key.fallback, "1000");
  EXPECT_EQ(every->key.allowed, ">= 1");
  const KeyRow* strength = row_of(rows, "membrane.strength");
  ASSERT_NE(strength, nullptr);
  EXPECT_EQ(strength->key.fallback, "1e50");  // N, 001 Table 2
  const KeyRow* count = row_of(rows, "sample.count");
  ASSERT_NE(count, nullptr);
  EXPECT_EQ(count->kinds, "case.kind = \"compression\"");
  EXPECT_EQ(count->key.fallback, "required");
  const KeyRow* pixel = row_of(rows, "fields.pixel");
  ASSERT_NE(pixel, nullptr);
  EXPECT_EQ(pixel->key.fallback, "8e-4");  // m, 001 §4.3
  EXPECT_EQ(pixel->when, "[fields] given");
}

// The Markdown form: a table per section, the case kind in the heading of
// a section only one kind reads, pipes in cells escaped.
TEST(KeyReference, MarkdownHasATablePerSection) {
  const std::string md = keys_markdown(key_reference());
  EXPECT_NE(md.find("#### `[contact]`\n\n| key | type | default | allowed | unit | when | source |\n"),
            std::string::npos);
  EXPECT_NE(md.find("| `contact.kn` | number | required | > 0 | N/m |  | 003 Table 1; 001 Table 2 |\n"),
            std::string::npos);
  EXPECT_NE(md.find("#### `[specimen]` (case.kind = \"biaxial\")"), std::string::npos);
  EXPECT_NE(md.find("| `specimen.kind` | string | \"random\" | \"random\" \\| \"hex\" |"), std::string::npos);
  EXPECT_NE(md.find("#### `[sample]` (case.kind = \"compression\")"), std::string::npos);
}

// Every key of the reference has its paper, and every entry of the table
// names a key a reader asks for; a source names a seed (000-004) or is the
// code's own.
TEST(KeyReference, EveryKeyHasASourceAndEverySourceAKey) {
  const auto rows = key_reference();
  std::set<std::string> keys;
  for (const KeyRow& r : rows) {
    keys.insert(r.key.path);
    EXPECT_FALSE(r.source.empty()) << r.key.path << ": no entry in cases/app/key_sources.cpp";
  }
  std::set<std::string> seen;
  const std::regex form("(shearband|00[0-4] [^;]+)(; 00[0-4] [^;]+)*( \\(.*\\))?");
  for (const KeySource& s : key_sources()) {
    EXPECT_TRUE(keys.count(s.key)) << s.key << ": in cases/app/key_sources.cpp, but no reader asks for it";
    EXPECT_TRUE(seen.insert(s.key).second) << s.key << ": listed twice in cases/app/key_sources.cpp";
    EXPECT_TRUE(std::regex_match(std::string(s.source), form)) << s.key << ": " << s.source;
  }
}

// Every key a shipped case file reads is in the reference, read the same
// way (type, default, range, unit): the probes (cases/app/key_probes.cpp)
// reach every branch the cases use.
TEST(KeyReference, TheProbesReachEveryKeyTheShippedCasesRead) {
  const auto rows = key_rows();
  std::map<std::string, const KeyRow*> by_path;
  for (const KeyRow& r : rows) by_path[r.key.path] = &r;
  int files = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(std::string(SHEARBAND_SOURCE_DIR) + "/cases")) {
    if (entry.path().extension() != ".toml") continue;
    auto r = reader_of(case_source(entry.path().string(), {}));
    if (r.has("sweep")) continue;  // a sweep file (`shearband sweep`), not a case
    check_case(r);
    for (const KeyQuery& q : r.queries()) {
      const auto it = by_path.find(q.path);
      if (it == by_path.end()) {
        ADD_FAILURE() << entry.path().string() << " reads " << q.path
                      << ", which no probe reaches: add a probe (cases/app/key_probes.cpp)";
        continue;
      }
      const auto& v = it->second->variants;
      EXPECT_NE(std::find(v.begin(), v.end(), q), v.end())
          << entry.path().string() << " reads " << q.path << " as " << q.type << ", default " << q.fallback << ", "
          << q.allowed << ", " << q.unit << ": not as the reference says (a default that depends on the file "
          << "needs a note, CaseReader::document)";
    }
    ++files;
  }
  EXPECT_GE(files, 14);
}
