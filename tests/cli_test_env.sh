# Sourced by the tests that run the shearband executable on the quick case
# (test_resume_kill.sh, test_disk_full.sh), with <shearband> <source dir>
# as their arguments: sets bin, case_file and a temporary dir (removed on
# exit).
set -eu
# Under the asan build the executable carries no suppression for OSMesa's
# own leaks (tests/lsan_mesa.h does that for the test executables): leak
# checks are the in-process tests' job.
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
bin=$1
case_file="$2/cases/quick/biaxial_membrane.toml"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
