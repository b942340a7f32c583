# The fuzz targets (issue 16; tests/fuzz/entries.h). With the suite: the
# replay of their corpora and saved findings, and the writer of the
# checkpoint seeds. With -DSHEARBAND_FUZZ=ON (clang only; tests/fuzz.sh
# configures build/fuzz so) also the libFuzzer binaries, linked with
# -fsanitize=fuzzer; the libraries get the coverage hooks from
# CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link.
option(SHEARBAND_FUZZ "Build the libFuzzer targets fuzz_case and fuzz_checkpoint (clang)" OFF)

add_library(shearband_fuzz_entries OBJECT fuzz/entries.cpp)
target_link_libraries(shearband_fuzz_entries PUBLIC shearband_cases)

shearband_test(test_fuzz_replay fuzz/replay_test.cpp LIBS shearband_fuzz_entries)

add_executable(write_checkpoint_seeds fuzz/write_checkpoint_seeds.cpp)
target_link_libraries(write_checkpoint_seeds PRIVATE shearband_core)

if(SHEARBAND_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHEARBAND_FUZZ needs clang++ (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  foreach(target fuzz_case fuzz_checkpoint)
    add_executable(${target} fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE shearband_fuzz_entries)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
