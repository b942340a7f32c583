#!/bin/sh
# A real run killed with SIGTERM while shearing, then resumed
# (`shearband resume`), against the same run left alone: series.csv
# without its wall-time column and summary.json without its wall times
# are the same bytes, and so is every field and figure file. Also: the
# killed run exits 4 with the line that says how to resume.
# Usage: test_resume_kill.sh <shearband> <source dir>
. "$(dirname "$0")/cli_test_env.sh"

"$bin" run "$case_file" --out "$dir/straight" --quiet
"$bin" run "$case_file" --out "$dir/killed" --quiet --checkpoint-every 700 2>"$dir/killed.err" &
pid=$!
# Kill once the shearing has written its first checkpoint rows.
n=0
while [ ! -s "$dir/killed/series.csv.partial" ] || [ "$(wc -l <"$dir/killed/series.csv.partial")" -lt 4 ]; do
  n=$((n + 1))
  [ $n -lt 3000 ] || { echo "the run wrote no records in 300 s"; exit 1; }
  sleep 0.1
done
kill -TERM $pid
status=0
wait $pid || status=$?
if [ $status -eq 0 ]; then
  echo "the run finished before the signal reached it: nothing tested"; exit 77
fi
[ $status -eq 4 ] || { echo "killed run exited $status, not 4"; cat "$dir/killed.err"; exit 1; }
grep -q "continue with: shearband resume $dir/killed" "$dir/killed.err" || { echo "no resume line:"; cat "$dir/killed.err"; exit 1; }
[ -f "$dir/killed/checkpoint.bin" ] || { echo "no checkpoint written"; exit 1; }
"$bin" resume "$dir/killed" --quiet

no_wall_column() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_s") w = i }
           { s = ""; for (i = 1; i <= NF; i++) if (i != w) s = s $i ","; print s }' "$1"
}
no_wall_column "$dir/straight/series.csv" >"$dir/a.csv"
no_wall_column "$dir/killed/series.csv" >"$dir/b.csv"
cmp "$dir/a.csv" "$dir/b.csv"
grep -v '"wall_s"\|"seconds"' "$dir/straight/summary.json" >"$dir/a.json"
grep -v '"wall_s"\|"seconds"' "$dir/killed/summary.json" >"$dir/b.json"
cmp "$dir/a.json" "$dir/b.json"
(cd "$dir/straight" && find fields figures figures.json -type f | sort) >"$dir/files"
[ "$(wc -l <"$dir/files")" -gt 5 ] || { echo "too few field files"; exit 1; }
while read -r f; do cmp "$dir/straight/$f" "$dir/killed/$f"; done <"$dir/files"
[ ! -f "$dir/killed/checkpoint.bin" ] || { echo "a finished run left its checkpoint"; exit 1; }
echo "killed at a shearing step, resumed: the same outputs"
