// Case files: bad input gets an error naming the key, the line and the
// allowed range; overrides are validated like the file.
#include "cases/app/run.h"
#include "cases/app/sweep_spec.h"
#include "cases/input/case_common.h"
#include "cases/input/case_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <variant>
#include <string>

using namespace sb::cases;

namespace {

const char* kCase = R"(# comment line 1
[case]
name = "t"
kind = "compression"

[sample]
count = 50
width = 0.02
height = 0.02
diameter_min = 1e-3
diameter_max = 1.5e-3

[contact]
kn = 1e7
ks = 1e7
friction = 0.5

[compression]
strain_rate = 1.0
final_strain = 0.1
)";

std::string error_of(CaseReader r) {
  try {
    check_case(r);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CaseReader, ValidCaseChecks) { EXPECT_EQ(error_of(CaseReader::from_string(kCase, "t.toml")), ""); }

TEST(CaseReader, OutOfRangeNamesKeyLineAndRange) {
  std::string text = kCase;
  text.replace(text.find("kn = 1e7"), 8, "kn = -3.0");
  const std::string e = error_of(CaseReader::from_string(text, "t.toml"));
  EXPECT_NE(e.find("t.toml:14: contact.kn = -3"), std::string::npos) << e;
  EXPECT_NE(e.find("must be > 0"), std::string::npos) << e;
  EXPECT_NE(e.find("N/m"), std::string::npos) << e;
}

TEST(CaseReader, UnknownKeyIsAnErrorWithItsLine) {
  std::string text = kCase;
  text += "frition = 0.3\n";  // misspelt, in [compression]
  const std::string e = error_of(CaseReader::from_string(text, "t.toml"));
  EXPECT_NE(e.find("t.toml:21: compression.frition: unknown key"), std::string::npos) << e;
}

TEST(CaseReader, WrongTypeAndChoiceAreNamed) {
  std::string text = kCase;
  text.replace(text.find("count = 50"), 10, "count = 2.5");
  EXPECT_NE(error_of(CaseReader::from_string(text, "t.toml")).find("sample.count = 2.5: must be a whole number"),
            std::string::npos);
  text = kCase;
  text.replace(text.find("\"compression\""), 13, "\"biaxal\"");
  EXPECT_NE(error_of(CaseReader::from_string(text, "t.toml")).find("case.kind = \"biaxal\": must be one of"),
            std::string::npos);
}

TEST(CaseReader, SyntaxErrorGivesTheLine) {
  std::string text = kCase;
  text += "oops = [1, \n";
  try {
    CaseReader::from_string(text, "t.toml");
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("t.toml:2"), std::string::npos) << e.what();
  }
}

TEST(CaseReader, OverridesAreAppliedAndValidated) {
  auto r = CaseReader::from_string(kCase, "t.toml");
  r.set("contact.friction=0.25");
  EXPECT_DOUBLE_EQ(r.number("contact.friction", sb::cases::Range::non_negative(), ""), 0.25);
  auto bad = CaseReader::from_string(kCase, "t.toml");
  bad.set("contact.friction=-1");
  EXPECT_NE(error_of(bad).find("--set contact.friction = -1: must be >= 0"), std::string::npos) << error_of(bad);
  auto unknown = CaseReader::from_string(kCase, "t.toml");
  unknown.set("contact.frction=0.2");
  EXPECT_NE(error_of(unknown).find("--set contact.frction: unknown key"), std::string::npos);
  auto text_value = CaseReader::from_string(kCase, "t.toml");
  text_value.set("case.name=other");  // a bare word is a string
  EXPECT_EQ(text_value.text("case.name", ""), "other");
}

// Every case file shipped in cases/ validates (a renamed key or a changed
// range breaks it here, not in a user's hands); there are at least the
// quick, seed 001, seed 003 and verification cases.
TEST(CaseReader, EveryShippedCaseFileValidates) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(SHEARBAND_SOURCE_DIR) + "/cases")) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    auto r = CaseReader::from_file(entry.path().string());
    if (r.has("sweep")) {  // a sweep file (cases/app/sweep_spec.h): each of its runs is a case
      EXPECT_NO_THROW(check_runs(read_sweep(entry.path().string())));
      continue;
    }
    EXPECT_NO_THROW(check_case(r));
    ++files;
  }
  EXPECT_GE(files, 14);
}

// The case reader reads each law's keys from the parts' own tables
// (core/law_keys.h): a [contact] section setting every key to its example
// gives exactly the examples, for every law and every name of it, and the
// sub-tables inherit them.
TEST(CaseReader, EveryLawReadsItsPartsKeys) {
  for (const std::string& name : sb::law_names()) {
    const bool found = sb::with_law_named(name, [&]<class L>() {
      std::ostringstream text;
      text.precision(17);
      text << "[contact]\nlaw = \"" << name << "\"\n";
      auto write = [&](const auto& keys) {
        for (const auto& k : keys) {
          if (k.word && k.example_is_word)
            text << k.name << " = \"" << k.word << "\"\n";
          else
            text << k.name << " = " << k.example << "\n";
        }
      };
      write(L::NormalPart::kNumbers);
      write(L::TangentialPart::kNumbers);
      write(L::RollingPart::kNumbers);
      auto r = CaseReader::from_string(text.str(), name + ".toml");
      const sb::AnyLawTable table = read_contact(r);
      EXPECT_NO_THROW(r.finish()) << name;
      ASSERT_TRUE(std::holds_alternative<sb::LawTable<L>>(table)) << name;
      typename L::Params expect{sb::examples<typename L::NormalPart>(), sb::examples<typename L::TangentialPart>(),
                                sb::examples<typename L::RollingPart>()};
      L::complete(expect);
      for (const int m : {kGrain, kWall, kMembrane}) {
        auto got = std::get<sb::LawTable<L>>(table).at(kGrain, m);
        EXPECT_EQ(got.normal.fields(), expect.normal.fields()) << name << " material " << m;
        EXPECT_EQ(got.tangential.fields(), expect.tangential.fields()) << name << " material " << m;
        if constexpr (requires { got.rolling.fields(); }) {
          EXPECT_EQ(got.rolling.fields(), expect.rolling.fields()) << name << " material " << m;
        }
      }
      // Side walls are frictionless unless [contact.side_wall] says so.
      EXPECT_EQ(std::get<sb::LawTable<L>>(table).at(kGrain, kSideWall).tangential.mu, 0.0);
    });
    EXPECT_TRUE(found) << name;
  }
}
