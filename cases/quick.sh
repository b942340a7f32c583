#!/bin/sh
# The main job: installs what is missing, builds shearband (release preset)
# and runs the quick case, writing its outputs to out/quick/.
set -eu
cd "$(dirname "$0")/.."
. tests/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc 2>/dev/null || echo 2)" --target shearband
./build/release/cases/shearband run cases/quick/biaxial_membrane.toml --out out/quick --force "$@"
