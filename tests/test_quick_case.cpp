// The quick case (cases/quick/biaxial_membrane.toml, the README's main job)
// pinned by the hash of its final state (cases/outputs/state_hash.h): any
// change of its results, however small, fails here.
//
// An intended change of results (physics, a summation order, a default)
// must update kQuickStateHash deliberately, with a line in the commit
// message saying why the results changed. A refactor must leave it alone.
//
// Pinned on g++ 12, the release preset (-O3, SHEARBAND_NATIVE off), x86-64:
// the hash depends on the compiler's floating-point code generation. The
// sanitizer build (asan preset, -O1, SHEARBAND_SANITIZED=1) gave the same
// hash when this was pinned; should its code ever differ, a differing hash
// there skips the test with a message instead of failing it.
#include "cases/app/run.h"
#include "cases/input/case_reader.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace sb::cases;

namespace {

constexpr const char* kQuickStateHash = "fd7f6fdf860a6618";

}  // namespace

TEST(QuickCase, FinalStateHashIsPinned) {
  const fs::path out = fs::temp_directory_path() / ("shearband_test_quick_" + std::to_string(::getpid()));
  fs::remove_all(out);
  auto r = CaseReader::from_file(std::string(SHEARBAND_SOURCE_DIR) + "/cases/quick/biaxial_membrane.toml");
  const nlohmann::json summary = run_case(r, {out, true});
  fs::remove_all(out);
  const std::string hash = summary.at("state_hash").get<std::string>();
  const char* sanitized = std::getenv("SHEARBAND_SANITIZED");
  if (sanitized && std::string(sanitized) == "1" && hash != kQuickStateHash)
    GTEST_SKIP() << "the sanitizer build's floating-point code differs from the release build's: state_hash " << hash
                 << ", pinned (g++ 12, release) " << kQuickStateHash;
  EXPECT_EQ(hash, kQuickStateHash);
}
