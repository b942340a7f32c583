#!/bin/sh
# The run tests/test_vtk.sh and tests/test_movie.sh read (a ctest fixture):
# the quick case to 3% axial strain with a field state every 1%
# (fields.every_strain) and output.vtk, into <dir>.
# Usage: vtk_run.sh <shearband> <source dir> <dir>
set -eu
# As tests/cli_test_env.sh: OSMesa's own leaks are the in-process tests' job.
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
rm -rf "$3"
"$1" run "$2/cases/quick/biaxial_membrane.toml" --out "$3" --quiet \
  --set shear.axial_strain=0.03 --set fields.every_strain=0.01 --set output.vtk=true
