// libFuzzer target: a saved world state through World::restore (entries.h,
// sb::fuzz::restore_state_and_restamped). Built by tests/fuzz.sh.
#include "tests/fuzz/entries.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sb::fuzz::restore_state_and_restamped({reinterpret_cast<const char*>(data), size});
  return 0;
}
