// The fuzz targets' entry functions (issue 16): called by the libFuzzer
// binaries (fuzz_case.cpp, fuzz_checkpoint.cpp, built by tests/fuzz.sh with
// clang) and by the replay test (replay_test.cpp, built with the suite), so
// that a saved input reproduces in either.
//
// An input may be refused, by the exceptions the front end reports as the
// user's error (CaseError, InputError) and with a message; anything else
// escapes: another exception (a Finding for a broken promise below), a
// crash or a sanitizer report.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace sb::fuzz {

// A promise broken by an input that is not a crash (e.g. a refusal with no
// message, a restored state that saves differently twice).
struct Finding : std::logic_error {
  using std::logic_error::logic_error;
};

// What one input came to: accepted, or refused with this message.
struct Outcome {
  bool accepted = false;
  std::string refusal;
};

// `shearband check` on a case file: bytes up to the first NUL are the case
// text ("fuzz.toml"), each NUL-separated piece after it one --set
// assignment (section.key=value).
Outcome check_case(std::string_view bytes);

// World::restore of a saved state on a default World ("fuzz.state"). An
// accepted state must save, restore and save again to the same bytes, and
// take one step (or stop it with InstabilityError or InputError).
Outcome restore_state(std::string_view bytes);

// The checkpoint target: restore_state of the bytes as given, then of the
// bytes with the header's size and checksum stamped to match the payload
// (else nearly every mutation would stop at the checksum).
void restore_state_and_restamped(std::string_view bytes);

}  // namespace sb::fuzz
