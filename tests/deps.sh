#!/bin/sh
# Installs the Debian 12 packages shearband builds with, if any is missing.
# Sourced by cases/quick.sh and tests/run.sh (the README's two commands).
# clang and libfuzzer-14-dev build the fuzz targets only (tests/fuzz.sh).
# tests/check_packages.sh reads the list (SHEARBAND_DEPS_LIST_ONLY=1 skips
# the install) and fails a build that uses a package not listed here.
set -eu
SHEARBAND_PACKAGES="g++ cmake make pkg-config libeigen3-dev libbox2d-dev libtomlplusplus-dev libcli11-dev \
nlohmann-json3-dev libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core libgtest-dev libgmock-dev \
libbenchmark-dev clang libfuzzer-14-dev"
if [ "${SHEARBAND_DEPS_LIST_ONLY:-0}" != 1 ]; then
  missing=""
  for p in $SHEARBAND_PACKAGES; do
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
