// What every protocol's run is told besides its case: where to write and
// whether to report progress (the front end, cases/app/run.h, fills it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sb::cases {

// The case as the run resolved it, kept in its checkpoints so that
// `shearband resume` reads it again exactly (and nothing else).
struct CaseSource {
  std::string name;               // the case file as given
  std::string text;               // its contents
  std::vector<std::string> sets;  // the --set overrides, in order
};

struct RunOptions {
  std::filesystem::path out;  // output directory
  bool quiet = false;         // no progress on stderr
  // Checkpoints (<out>/checkpoint.bin, cases/protocols/biaxial_checkpoint.cpp):
  // every so many shearing steps and/or wall seconds (0: not by that
  // measure), at each preparation stage's end while either is set, and on
  // SIGINT / SIGTERM always.
  std::int64_t checkpoint_every_steps = 0;
  double checkpoint_every_s = 0.0;  // s
  CaseSource source{};
  // OpenMP threads of the run's worlds (WorldSettings::threads). Not a case
  // key: it changes no physics, only the round-off of the force sums
  // (tests/test_determinism.cpp bounds it); a run repeats bit for bit at a
  // given count, and a resumed run keeps its checkpoint's count.
  int threads = 1;
  // `shearband resume`: continue the run of this checkpoint.
  std::filesystem::path resume_from{};
};

}  // namespace sb::cases
