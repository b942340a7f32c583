#!/bin/sh
# Installs the Debian 12 packages shearband builds with, if any is missing.
# Sourced by cases/quick.sh and tests/run.sh (the README's two commands).
# SHEARBAND_PACKAGES build and run shearband (and its unit tests and
# benchmarks); SHEARBAND_TEST_PACKAGES are the test suite's tools, installed
# only when SHEARBAND_WITH_TEST_PACKAGES=1 (tests/run.sh sets it): clang,
# libfuzzer-14-dev and libclang-rt-14-dev (clang's sanitizer runtimes, not
# pulled in by clang on a fresh machine) build the fuzz targets
# (tests/fuzz.sh), python3-vtk9
# reads the VTK files back (tests/test_vtk.py), ffmpeg makes and probes the
# movies (shearband movie, tests/test_movie.sh), slurmctld, slurmd,
# slurm-client and munge are the single-node Slurm that
# tests/test_sweep_slurm.sh starts and stops.
# tests/check_packages.sh reads the list (SHEARBAND_DEPS_LIST_ONLY=1 skips
# the install) and fails a build that uses a package not listed here.
set -eu
SHEARBAND_PACKAGES="g++ cmake make pkg-config libeigen3-dev libbox2d-dev libtomlplusplus-dev libcli11-dev \
nlohmann-json3-dev libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core libgtest-dev libgmock-dev \
libbenchmark-dev"
SHEARBAND_TEST_PACKAGES="clang libfuzzer-14-dev libclang-rt-14-dev python3-vtk9 ffmpeg slurmctld slurmd slurm-client munge"
if [ "${SHEARBAND_DEPS_LIST_ONLY:-0}" != 1 ]; then
  missing=""
  wanted=$SHEARBAND_PACKAGES
  [ "${SHEARBAND_WITH_TEST_PACKAGES:-0}" != 1 ] || wanted="$wanted $SHEARBAND_TEST_PACKAGES"
  for p in $wanted; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
  done
  if [ -n "$missing" ]; then
    echo "installing:$missing" >&2
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing >&2
  fi
fi
