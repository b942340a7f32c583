// Run checkpoints (issue 16): a run cut in each stage and resumed gives the
// uninterrupted run's series.csv, summary.json (wall times aside), fields
// and figures, byte for byte; bad checkpoints and used output folders are
// refused with a message. The cuts are made as a signal would make them
// (stop_at_step, cases/protocols/stop_request.h); tests/test_resume_kill.sh
// kills a real process.
#include "cases/app/run.h"
#include "cases/protocols/biaxial_run.h"
#include "cases/protocols/stop_request.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using namespace sb::cases;
namespace fs = std::filesystem;

namespace {

const std::string kCase = std::string(SHEARBAND_SOURCE_DIR) + "/cases/quick/biaxial_membrane.toml";
// 400 discs, membranes; shorter shearing (seven records) keeps a run near a second.
// A field state every 0.3% and the VTK files (issue 17): the schedule and
// the velocities of the kept peak state go through the checkpoint too.
const std::vector<std::string> kSets = {"shear.axial_strain=0.01", "fields.every_strain=0.003", "output.vtk=true"};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CaseSource source() { return case_source(kCase, kSets); }

RunOptions options(const fs::path& out) {
  RunOptions o;
  o.out = out;
  o.quiet = true;
  o.checkpoint_every_steps = 700;  // not a multiple of record_every (500): checkpoints between records too
  o.source = source();
  return o;
}

// series.csv without its wall_s column.
std::vector<std::string> series_without_wall(const fs::path& dir) {
  std::istringstream in(read(dir / "series.csv"));
  std::vector<std::string> rows;
  std::string line;
  int wall = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    if (wall < 0)
      for (std::size_t k = 0; k < cells.size(); ++k)
        if (cells[k] == "wall_s") wall = static_cast<int>(k);
    std::string kept;
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (static_cast<int>(k) != wall) kept += cells[k] + ",";
    rows.push_back(kept);
  }
  EXPECT_GE(wall, 0);
  return rows;
}

// summary.json without wall times (wall_s, the implicit phase's seconds).
nlohmann::json without_wall(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json o = nlohmann::json::object();
    for (auto& [k, v] : j.items())
      if (k.find("wall") == std::string::npos && k != "seconds") o[k] = without_wall(v);
    return o;
  }
  if (j.is_array())
    for (auto& v : j) v = without_wall(v);
  return j;
}

void expect_same_run(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(series_without_wall(a), series_without_wall(b));
  const auto sa = without_wall(nlohmann::json::parse(read(a / "summary.json")));
  const auto sb = without_wall(nlohmann::json::parse(read(b / "summary.json")));
  EXPECT_EQ(sa, sb);
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    if (rel == "series.csv" || rel == "summary.json") continue;
    ++files;
    EXPECT_EQ(read(e.path()), read(b / rel)) << rel;
  }
  EXPECT_GT(files, 5);  // fields and figures were compared
  EXPECT_FALSE(fs::exists(b / "checkpoint.bin"));  // a finished run leaves none
}

// Run with a cut at `step`: the run stops as on SIGTERM, then resumes
// through what `shearband resume` does.
void cut_and_resume(const fs::path& dir, std::int64_t step, bool expect_resumable = true) {
  fs::remove_all(dir);
  stop_at_step(step);
  {
    auto r = reader_of(source());
    EXPECT_THROW(run_case(r, options(dir)), StopRequested) << "cut at step " << step;
  }
  clear_stop_request();
  ASSERT_EQ(fs::exists(dir / "checkpoint.bin"), expect_resumable) << "cut at step " << step;
  const ResumeSource src = read_checkpoint_source(dir);
  EXPECT_EQ(src.source.text, read(kCase));  // the file as it is on disk
  EXPECT_EQ(src.source.sets, kSets);
  RunOptions o = options(dir);
  o.resume_from = checkpoint_file(dir);
  auto r = reader_of(src.source);
  run_case(r, o);
}

class Resume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each test in a process of its own, side by side.
    base_ = fs::temp_directory_path() / ("shearband_test_resume_" + std::to_string(::getpid()));
    fs::remove_all(base_);
    auto r = reader_of(source());
    RunOptions o = options(base_ / "straight");
    o.checkpoint_every_steps = 0;  // and a run that never checkpoints: the reference
    summary_ = run_case(r, o);
  }
  static void TearDownTestSuite() { fs::remove_all(base_); }
  static fs::path base_;
  static nlohmann::json summary_;
};
fs::path Resume::base_;
nlohmann::json Resume::summary_;

}  // namespace

// The same case with checkpoints every 700 shearing steps and at every
// stage end: checkpoints change nothing.
TEST_F(Resume, CheckpointingChangesNothing) {
  auto r = reader_of(source());
  run_case(r, options(base_ / "checkpointing"));
  expect_same_run(base_ / "straight", base_ / "checkpointing");
}

// Cuts in each stage: inside the radius expansion (the stop comes at the
// stage's end: the expansion does not look between its steps), inside
// consolidation and inside the membrane stage (resumed from the last stage
// end, the stage run again), and in the shearing between records and on a
// record (resumed at the cut's step).
TEST_F(Resume, CutsInEveryStageResumeBitForBit) {
  const nlohmann::json& st = summary_.at("stages");
  const std::int64_t expansion = st.at("expansion").at("steps").get<std::int64_t>();
  const std::int64_t consolidation = expansion + st.at("consolidation").at("steps").get<std::int64_t>();
  const std::int64_t shear_start = summary_.at("steps").get<std::int64_t>() - summary_.at("shear_steps").get<std::int64_t>();
  ASSERT_GT(summary_.at("shear_steps").get<std::int64_t>(), 3000);
  struct Cut {
    const char* name;
    std::int64_t step;
  };
  std::vector<Cut> cuts = {{"on_a_record", shear_start + 1000}, {"between_records", shear_start + 1250},
                           {"consolidation", consolidation - 1000}, {"lateral", consolidation + 700},
                           {"expansion", expansion / 2}};
  if (std::getenv("SHEARBAND_SANITIZED")) cuts.resize(2);  // the shearing cuts: each run is slow under ASan
  for (const Cut& c : cuts) {
    SCOPED_TRACE(c.name);
    cut_and_resume(base_ / c.name, c.step);
    expect_same_run(base_ / "straight", base_ / c.name);
  }
}

// Damaged, foreign or missing checkpoints: a message naming the file, never a crash.
TEST_F(Resume, BadCheckpointsAreRefusedWithAMessage) {
  const fs::path dir = base_ / "bad";
  fs::remove_all(dir);
  stop_at_step(summary_.at("steps").get<std::int64_t>() - 100);
  {
    auto r = reader_of(source());
    EXPECT_THROW(run_case(r, options(dir)), StopRequested);
  }
  clear_stop_request();
  const std::string good = read(dir / "checkpoint.bin");
  auto refused = [&](const std::string& bytes, const std::string& says) {
    { std::ofstream(dir / "checkpoint.bin", std::ios::binary) << bytes; }
    try {
      read_checkpoint_source(dir);
      ADD_FAILURE() << "accepted; expected: " << says;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("checkpoint.bin"), std::string::npos) << e.what();
    }
  };
  refused(good.substr(0, good.size() / 2), "truncated");
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x20;
  refused(flipped, "corrupted");
  std::string version = good;
  version[8] = 99;  // the world format's version (core/world_io.cpp header)
  refused(version, "format version 99");
  refused("not a checkpoint at all", "not a shearband world state");
  // A stage state (case.start_from's kind of file) is not a run checkpoint.
  {
    auto r = reader_of(source());
    r.set("output.save_states=true");
    RunOptions o = options(base_ / "states");
    o.checkpoint_every_steps = 0;
    fs::remove_all(o.out);
    run_case(r, o);
  }
  refused(read(base_ / "states" / "state_consolidation.bin"), "no run checkpoint");
  fs::remove(dir / "checkpoint.bin");
  EXPECT_THROW(read_checkpoint_source(dir), CaseError);
}

// An --out folder with another run's results is refused unless forced.
TEST_F(Resume, AUsedOutputFolderIsRefusedUnlessForced) {
  try {
    refuse_used_out(base_ / "straight", false);
    ADD_FAILURE() << "a finished run's folder was accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(refuse_used_out(base_ / "straight", true));
  EXPECT_NO_THROW(refuse_used_out(base_ / "nothing_here", false));
}

// The first SIGINT or SIGTERM only asks the run to stop; a second, of
// either kind, ends the process at once with that signal (death tests
// fork, so the handlers are installed in the child only).
TEST(StopSignals, TheFirstAsksTheSecondEndsTheProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  auto twice = [](int first, int second) {
    sb::cases::install_stop_handlers();
    std::raise(first);
    if (!sb::cases::stop_requested(0) || sb::cases::stop_signal() != first) std::_Exit(2);
    std::raise(second);
    std::_Exit(3);  // not reached: the second signal's default action ends the process
  };
  EXPECT_EXIT(twice(SIGINT, SIGINT), testing::KilledBySignal(SIGINT), "");
  EXPECT_EXIT(twice(SIGTERM, SIGTERM), testing::KilledBySignal(SIGTERM), "");
  EXPECT_EXIT(twice(SIGINT, SIGTERM), testing::KilledBySignal(SIGTERM), "");
  EXPECT_EXIT(twice(SIGTERM, SIGINT), testing::KilledBySignal(SIGINT), "");
}
