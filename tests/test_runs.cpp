// Whole runs through the case layer: determinism and safe outputs.
#include "cases/bench.h"
#include "cases/case_reader.h"
#include "cases/run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace sb::cases;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// series.csv without its last column (wall_s, the wall-clock time, the one
// column that differs between identical runs by design).
std::string series_without_wall_time(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

CaseReader quick_case() {
  auto r = CaseReader::from_file(std::string(SHEARBAND_SOURCE_DIR) + "/cases/quick/compression.toml");
  r.set("sample.count=120");
  r.set("sample.width=0.022");
  r.set("sample.height=0.022");
  r.set("compression.final_strain=0.05");
  return r;
}

}  // namespace

TEST(Runs, SameCaseTwiceGivesBitIdenticalSeries) {
  const fs::path base = fs::temp_directory_path() / "shearband_test_determinism";
  fs::remove_all(base);
  auto r1 = quick_case();
  auto r2 = quick_case();
  const auto s1 = run_case(r1, {base / "a", true});
  const auto s2 = run_case(r2, {base / "b", true});
  EXPECT_EQ(s1["state_hash"], s2["state_hash"]);
  const std::string a = series_without_wall_time(base / "a" / "series.csv");
  EXPECT_GT(a.size(), 200u);
  EXPECT_EQ(a, series_without_wall_time(base / "b" / "series.csv"));
  // A different seed gives a different state (the hash is not constant).
  auto r3 = quick_case();
  r3.set("case.seed=8");
  const auto s3 = run_case(r3, {base / "c", true});
  EXPECT_NE(s1["state_hash"], s3["state_hash"]);
  fs::remove_all(base);
}

TEST(Runs, AFailedRunKeepsThePreviousResults) {
  const fs::path dir = fs::temp_directory_path() / "shearband_test_keep";
  fs::remove_all(dir);
  auto good = quick_case();
  run_case(good, {dir, true});
  const std::string before = slurp(dir / "series.csv");
  // A fixed time step far above the critical one stops the run.
  auto bad = quick_case();
  bad.set("world.dt=1e-3");
  EXPECT_ANY_THROW(run_case(bad, {dir, true}));
  EXPECT_EQ(slurp(dir / "series.csv"), before);
  fs::remove_all(dir);
}

// Every scene of `shearband bench` prepares and runs (a benchmark that
// stops on an instability measures nothing): the frictionless compaction
// gives a jammed packing (isostatic frictionless discs have 4 contacts
// each; 3 allows for the wall layers of this small box), and no law's
// parameters set the step far below the plain law's, where a benchmark
// would time a dashpot rather than the loop.
TEST(Runs, EveryBenchmarkSceneRunsAtTheStepOfThePlainLaw) {
  BenchOptions o;
  o.n = 400;
  o.steps = 50;
  o.quiet = true;
  const double dt_plain = run_bench(o)["dt"].get<double>();
  for (const char* law : {"none", "iwashita_oda", "rrlinear", "rolling_friction"}) {
    o.law = law;
    const auto j = run_bench(o);
    EXPECT_GT(j["contacts_per_particle"].get<double>(), 3.0) << law;
    EXPECT_GT(j["dt"].get<double>(), 0.5 * dt_plain) << law;
  }
  o.law = "none";
  for (const char* shape : {"triangle", "square"}) {
    o.clumps = shape;
    const auto j = run_bench(o);
    EXPECT_GT(j["contacts_per_particle"].get<double>(), 3.0) << shape;
    EXPECT_EQ(j["pebbles"].get<std::size_t>(), (std::string(shape) == "triangle" ? 3u : 4u) * 400u) << shape;
  }
}
