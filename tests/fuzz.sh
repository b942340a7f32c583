#!/bin/sh
# Builds the libFuzzer targets (tests/fuzz/, tests/fuzz.cmake) with clang
# under AddressSanitizer and UndefinedBehaviorSanitizer in build/fuzz, and
# runs each for a fixed time from its corpus in tests/fuzz/ (the seeds and
# the saved findings, read only: what the run adds goes to a temporary
# folder). tests/run.sh (the README's test command, so CI) calls it last
# with 60 s per target (SHEARBAND_FUZZ_SECONDS overrides).
#
#   sh tests/fuzz.sh [seconds per target, default 60]
#
# Prints the executions run and the findings of each target; exits 1 on a
# finding (its input is kept under the folder it names: copy it into
# tests/fuzz/regressions/<target>/ so that the replay test reproduces it),
# 0 with a message when clang is not installed.
set -eu
cd "$(dirname "$0")/.."
seconds=${1:-60}
if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz: skipped, clang++ not found (apt-get install clang libfuzzer-14-dev)"
  exit 0
fi
jobs=$(nproc 2>/dev/null || echo 2)
build=build/fuzz
# Debug with -O1, as the asan preset: assertions on, usable stacks. No
# OpenMP (clang's runtime is another package; one thread is what fuzzes),
# no renderer (not reached by either target), only the fuzz tests' targets.
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
  -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link -DSHEARBAND_SANITIZE=ON -DSHEARBAND_OPENMP=OFF \
  -DSHEARBAND_RENDER=OFF -DSHEARBAND_TEST_MODULES= -DSHEARBAND_FUZZ=ON >/dev/null
nice cmake --build "$build" -j "$jobs" --target fuzz_case fuzz_checkpoint

tmp=$(mktemp -d)
findings=0
for target in case checkpoint; do
  mkdir -p "$tmp/$target/new"  # new corpus entries; the findings beside them
  corpus="tests/fuzz/corpus_$target"
  saved="tests/fuzz/regressions/fuzz_$target"
  [ -d "$saved" ] || saved=""
  log="$tmp/$target.log"
  # -timeout: an input takes milliseconds; ten seconds leave room for a
  # loaded machine. -rss_limit_mb, -malloc_limit_mb: no input of a few kB
  # has a use for more (a larger allocation is taken from a corrupt
  # length: a finding).
  status=0
  start=$(date +%s)
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    nice "$build/tests/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=512 -print_final_stats=1 -artifact_prefix="$tmp/$target/finding-" \
    "$tmp/$target/new" "$corpus" $saved >"$log" 2>&1 || status=$?
  took=$(($(date +%s) - start))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  found=$(ls "$tmp/$target" | grep -c '^finding-' || true)
  # The fuzzer stops at its first finding (and at once on a saved one).
  echo "fuzz_$target: ${runs:-?} executions in $took s (budget $seconds s), $found finding(s), exit status $status"
  if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
    findings=1
    grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error|.*Assertion|terminate called|  what\(\))' "$log" | head -n 20 || true
    echo "fuzz_$target: log $log, input(s): $(ls -d "$tmp/$target"/finding-* 2>/dev/null | tr '\n' ' ')"
  fi
done
if [ "$findings" -ne 0 ]; then
  echo "fuzz: FAILED (kept $tmp)"
  exit 1
fi
rm -rf "$tmp"
echo "fuzz: no findings"
