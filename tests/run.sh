#!/bin/sh
# The whole test suite: installs what is missing, builds (release preset),
# runs every test, then builds and runs it again under AddressSanitizer and
# UndefinedBehaviorSanitizer (asan preset), then builds the libFuzzer
# targets with clang and runs each for a fixed time (tests/fuzz.sh).
# Exit status 0 only if all pass.
set -eu
cd "$(dirname "$0")/.."
SHEARBAND_WITH_TEST_PACKAGES=1
. tests/deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"
ctest --preset asan -j "$jobs"
sh tests/fuzz.sh "${SHEARBAND_FUZZ_SECONDS:-60}"
