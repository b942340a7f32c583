#!/bin/sh
# A build with rendering off leaves OSMesa, libpng and FreeType out of the
# executable (README.md "Design: Principles": a scene pays only for what it
# uses; a headless cluster node need not have them).
#
#   sh tests/check_render_off.sh <build-dir>
#
# <build-dir> is a configured and built tree with rendering on. The check
#   1. runs ldd on its shearband and requires libOSMesa and libpng there
#      (so the check knows what it looks for, and can fail);
#   2. configures a second tree, <build-dir>/render_off, with
#      -DSHEARBAND_RENDER=OFF (configure only: a few seconds, no compiling)
#      and reads the link line CMake wrote for shearband
#      (cases/CMakeFiles/shearband.dir/link.txt): it must name none of
#      OSMesa, png, freetype or shearband_render.
# Exit status: 0 pass, 1 fail (what was found on stderr), 77 no ldd.
set -eu
build=${1:?usage: check_render_off.sh <build-dir>}
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/.." && pwd)
exe="$build/cases/shearband"
pattern='OSMesa|libpng|png16|freetype|shearband_render'
command -v ldd >/dev/null 2>&1 || { echo "check_render_off: ldd not found, skipped" >&2; exit 77; }
[ -x "$exe" ] || { echo "check_render_off: no $exe (build first)" >&2; exit 2; }

if ! ldd "$exe" | grep -q 'libOSMesa' || ! ldd "$exe" | grep -q 'libpng'; then
  echo "check_render_off: $exe (rendering on) does not load libOSMesa and libpng:" >&2
  ldd "$exe" >&2
  exit 1
fi

off="$build/render_off"
cmake -S "$source_dir" -B "$off" -DCMAKE_BUILD_TYPE=Release -DSHEARBAND_RENDER=OFF -DSHEARBAND_TESTS=OFF >"$off.log" 2>&1 ||
  { echo "check_render_off: configuring with SHEARBAND_RENDER=OFF failed (see $off.log)" >&2; exit 1; }
link="$off/cases/CMakeFiles/shearband.dir/link.txt"
[ -f "$link" ] || { echo "check_render_off: CMake wrote no $link" >&2; exit 1; }
if grep -Eo "[^ ]*($pattern)[^ ]*" "$link" >&2; then
  echo "check_render_off: with SHEARBAND_RENDER=OFF shearband still links the above ($link)" >&2
  exit 1
fi
echo "check_render_off: rendering on loads libOSMesa and libpng; off, the link line names neither"
