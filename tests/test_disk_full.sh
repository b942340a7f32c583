#!/bin/sh
# A write that fails (here: a file-size limit, as a full disk fails it)
# stops the run with a message naming the file, and the complete results
# of an earlier run in the same folder stay as they were.
# Usage: test_disk_full.sh <shearband> <source dir>
. "$(dirname "$0")/cli_test_env.sh"
"$bin" run "$case_file" --out "$dir/run" --quiet --set shear.axial_strain=0.004
cp "$dir/run/summary.json" "$dir/summary.before"
cp "$dir/run/series.csv" "$dir/series.before"
status=0
# 64 blocks of 512 bytes: the series fits, a field file does not. The
# shell ignores SIGXFSZ, so the writes fail with EFBIG instead of killing.
(trap '' XFSZ; ulimit -f 64; exec "$bin" run "$case_file" --out "$dir/run" --quiet --force \
  --set shear.axial_strain=0.004) 2>"$dir/err" || status=$?
[ $status -ne 0 ] || { echo "the run did not stop"; exit 1; }
grep -q "error: .*$dir/run/.*\(write failed\|cannot\|File too large\)" "$dir/err" || { echo "no message naming the file:"; cat "$dir/err"; exit 1; }
cmp "$dir/summary.before" "$dir/run/summary.json"
cmp "$dir/series.before" "$dir/run/series.csv"
echo "stopped with: $(cat "$dir/err")"
