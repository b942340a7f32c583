#!/bin/sh
# Issue 17: the run's VTK files read back by VTK's own readers
# (tests/test_vtk.py, with Debian's python3-vtk9; skipped, exit 77, where
# no python3 imports vtk), `shearband vtk` on the saved fields alone
# writes the same bytes as the run did, and a clump run's grains file has a
# point per pebble with its body id.
# Usage: test_vtk.sh <shearband> <source dir> <run dir (tests/vtk_run.sh)>
set -eu
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
bin=$1 src=$2 run=$3
[ -f "$run/vtk/states.pvd" ] || { echo "no $run/vtk/states.pvd: the fixture run failed"; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# A copy of what `shearband vtk` reads: the summary, the series and the fields.
cp -r "$run/fields" "$run/summary.json" "$run/series.csv" "$dir/"
"$bin" vtk "$dir" >/dev/null
n=0
for f in "$run"/vtk/*; do
  cmp "$f" "$dir/vtk/$(basename "$f")"
  n=$((n + 1))
done
[ "$(ls "$dir/vtk" | wc -l)" -eq $n ] || { echo "shearband vtk wrote other files than the run"; exit 1; }
echo "shearband vtk: the run's $n files, byte for byte"

python=""
for p in /usr/bin/python3 python3; do
  if command -v "$p" >/dev/null 2>&1 && "$p" -c "import vtk" 2>/dev/null; then python=$p; break; fi
done
if [ -z "$python" ]; then
  echo "skipped: no python3 here imports vtk (Debian: apt-get install python3-vtk9)"
  exit 77
fi
"$python" "$src/tests/test_vtk.py" "$run" "$src/cases/quick/biaxial_membrane.toml"

# Clumps: a point per pebble, the three pebbles of a triangle clump sharing
# their body id (the quick case with every disc a triangle clump, to 0.5%).
"$bin" run "$src/cases/quick/biaxial_membrane.toml" --out "$dir/clumps" --quiet --set specimen.clump=triangle \
  --set shear.axial_strain=0.005 --set output.vtk=true --set 'figures.names=["curves"]'
"$python" - "$dir/clumps" <<'PY'
import collections, json, sys, vtk
run = sys.argv[1]
grains = json.load(open(f"{run}/summary.json"))["grains"]
r = vtk.vtkXMLPolyDataReader()
r.SetFileName(f"{run}/vtk/grains_end.vtp")
r.Update()
body = r.GetOutput().GetPointData().GetArray("body")
count = collections.Counter(body.GetValue(i) for i in range(body.GetNumberOfTuples()))
ok = r.GetOutput().GetNumberOfPoints() == 3 * grains and len(count) == grains and set(count.values()) == {3}
print(f"clumps: {body.GetNumberOfTuples()} pebble points, {len(count)} bodies of {set(count.values())} pebbles, "
      f"{grains} grains: {'ok' if ok else 'FAIL'}")
sys.exit(0 if ok else 1)
PY
