// The fuzz targets' inputs replayed through their entry functions
// (entries.h) in the suite's own builds, the asan preset included: every
// seed of tests/fuzz/corpus_*/ and every saved finding of
// tests/fuzz/regressions/<target>/ must go through without a Finding or
// any other exception escaping (and without a sanitizer report). The seeds
// must moreover be accepted: a seed the check refuses no longer leads the
// fuzzer past the first error.
#include "tests/fuzz/entries.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = fs::path(SHEARBAND_SOURCE_DIR) / "tests" / "fuzz";

// The files of a folder, sorted; none if the folder does not exist (a
// target without findings has no regressions folder).
std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The file's bytes; its name first on stderr, so that a crash (which ends
// the test before any trace is printed) shows which input it was.
std::string bytes_of(const fs::path& file) {
  std::fprintf(stderr, "replaying %s\n", file.c_str());
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(FuzzReplay, CaseSeedsPassTheCheck) {
  const auto seeds = files_in(kFuzzDir / "corpus_case");
  ASSERT_GE(seeds.size(), 3u);
  for (const auto& f : seeds) {
    SCOPED_TRACE(f.filename().string());
    const auto o = sb::fuzz::check_case(bytes_of(f));
    EXPECT_TRUE(o.accepted) << o.refusal;
  }
}

TEST(FuzzReplay, CheckpointSeedsRestore) {
  const auto seeds = files_in(kFuzzDir / "corpus_checkpoint");
  ASSERT_GE(seeds.size(), 2u);
  for (const auto& f : seeds) {
    SCOPED_TRACE(f.filename().string());
    const auto o = sb::fuzz::restore_state(bytes_of(f));
    EXPECT_TRUE(o.accepted) << o.refusal
                            << "\n(rewrite the seeds: write_checkpoint_seeds tests/fuzz/corpus_checkpoint, "
                               "in the build's tests/ folder)";
  }
}

TEST(FuzzReplay, CaseRegressionsAreAcceptedOrRefusedWithAMessage) {
  for (const auto& f : files_in(kFuzzDir / "regressions" / "fuzz_case")) {
    SCOPED_TRACE(f.filename().string());
    EXPECT_NO_THROW(sb::fuzz::check_case(bytes_of(f)));
  }
}

TEST(FuzzReplay, CheckpointCorpusAndRegressionsAreAcceptedOrRefusedWithAMessage) {
  auto files = files_in(kFuzzDir / "corpus_checkpoint");
  for (const auto& f : files_in(kFuzzDir / "regressions" / "fuzz_checkpoint")) files.push_back(f);
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    EXPECT_NO_THROW(sb::fuzz::restore_state_and_restamped(bytes_of(f)));
  }
}
