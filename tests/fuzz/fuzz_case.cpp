// libFuzzer target: a case file and --set assignments through `shearband
// check` (entries.h, sb::fuzz::check_case). Built by tests/fuzz.sh.
#include "tests/fuzz/entries.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sb::fuzz::check_case({reinterpret_cast<const char*>(data), size});
  return 0;
}
