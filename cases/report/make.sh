#!/bin/sh
# Runs every run of cases/report/runs.txt that has no summary.json yet into
# $OUT (default out/report_runs), two at a time, then writes the report to
# cases/report/ and 002's critical-state lines to cases/report/csl/. About
# 3 hours on two cores (001's five full-size runs a quarter of an hour,
# 003's cases with the implicit moment dashpots minutes each, 002's thirty
# about 40 minutes of one core).
set -eu
cd "$(dirname "$0")/../.."
OUT=${OUT:-out/report_runs}
BIN=./build/release/cases/shearband
mkdir -p "$OUT"
run_one() {
  name=$1 case=$2 args=$3
  [ -f "$OUT/$name/summary.json" ] || [ -f "$OUT/$name/failure.json" ] && return 0
  # A run that stops writes failure.json: the report lists it with its diagnosis.
  # shellcheck disable=SC2086
  $BIN run "$case" --out "$OUT/$name" --quiet --force $args > "$OUT/$name.log" 2>&1 || true
}
grep -v '^#' cases/report/runs.txt | grep -v '^$' > "$OUT/list"
i=0
while IFS='|' read -r name case args; do
  run_one "$name" "$case" "$args" &
  i=$((i + 1))
  [ $((i % 2)) -eq 0 ] && wait
done < "$OUT/list"
wait
dirs=$(cut -d'|' -f1 "$OUT/list" | sed "s|^|$OUT/|")
# The report links each run's figures where they are ($OUT); the strips of
# the cases as shipped (no --set but a shorter strain) are kept beside it, in strips/.
# shellcheck disable=SC2086
$BIN report $dirs --out cases/report --strips none --title "shearband: the seed papers' biaxial studies, run on two cores"
# 002: one critical-state line per mu_r (002 Eq. 8: the power form, p_a =
# 100 kPa, and the log form) through the end states of that mu_r's six runs (those that
# finished: a stopped run has a failure.json and no end state).
mkdir -p cases/report/csl
for m in 0.0 0.1 0.3 0.5 1.0; do
  finished=""
  for d in "$OUT"/s002_mu_r_${m}_*/; do
    [ -f "$d/summary.json" ] && finished="$finished $d"
  done
  # shellcheck disable=SC2086
  $BIN csl $finished --form power --out "cases/report/csl/seed002_mu_r_${m}_power.json" > /dev/null
  # The log form too (p_ref 100 kPa): where the power form's xi runs to its
  # bound the log form is the same line with parameters that mean something.
  # shellcheck disable=SC2086
  $BIN csl $finished --form log --p-ref 100000 --out "cases/report/csl/seed002_mu_r_${m}_log.json" > /dev/null
done
mkdir -p cases/report/strips
grep -E '[|]$|[|]--set shear.axial_strain=[0-9.]*$' "$OUT/list" | cut -d'|' -f1 | while read -r name; do
  f="$OUT/$name/figures/effective_strain_strip.png"
  [ -f "$f" ] && cp "$f" "cases/report/strips/${name}_effective_strain.png"
done
