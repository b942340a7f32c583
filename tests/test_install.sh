#!/bin/sh
# `cmake --install` into a temporary prefix: the program, every shipped
# case file under share/shearband/cases/, `--version` naming the version
# and the revision; then the installed program runs the installed quick
# case from another directory (a few seconds in a release build) and
# writes series.csv, summary.json and PNG figures.
# Usage: test_install.sh <shearband> <source dir> <build dir>
. "$(dirname "$0")/cli_test_env.sh"
src=$(cd "$2" && pwd)
build=$(cd "$3" && pwd)
prefix="$dir/prefix"
cmake --install "$build" --prefix "$prefix" >"$dir/install.log" || { cat "$dir/install.log"; exit 1; }
installed="$prefix/bin/shearband"
[ -x "$installed" ] || { echo "no $installed"; exit 1; }

(cd "$src/cases" && find . -name '*.toml' | sort) >"$dir/shipped"
(cd "$prefix/share/shearband/cases" && find . -name '*.toml' | sort) >"$dir/installed"
[ "$(wc -l <"$dir/shipped")" -ge 14 ] || { echo "too few case files in $src/cases"; exit 1; }
diff "$dir/shipped" "$dir/installed" || { echo "the installed case files differ from cases/ (cases/CMakeLists.txt install rules)"; exit 1; }

version=$("$installed" --version)
echo "$version" | grep -Eq '^shearband [0-9]+\.[0-9]+\.[0-9]+ \((git [0-9a-f]{7,}|unknown revision), built [0-9]{4}-[0-9]{2}-[0-9]{2}\)$' ||
  { echo "--version: '$version' is not 'shearband X.Y.Z (git <hash>|unknown revision, built YYYY-MM-DD)'"; exit 1; }
# The revision against the checkout's own files (read directly: git may be absent).
if [ -d "$src/.git" ] && command -v git >/dev/null 2>&1; then
  head=$(cat "$src/.git/HEAD")
  case $head in
    "ref: "*) ref=${head#ref: }
              hash=$(cat "$src/.git/$ref" 2>/dev/null || grep " $ref\$" "$src/.git/packed-refs" | cut -d' ' -f1) ;;
    *) hash=$head ;;
  esac
  short=$(echo "$hash" | cut -c1-7)
  case $version in
    *"(git $short"*) ;;
    *) echo "--version: '$version' does not name HEAD ($short)"; exit 1 ;;
  esac
fi

mkdir "$dir/elsewhere"
cd "$dir/elsewhere"
"$installed" run "$prefix/share/shearband/cases/quick/biaxial_membrane.toml" --out run --quiet
[ -s run/series.csv ] || { echo "no series.csv"; exit 1; }
[ -s run/summary.json ] || { echo "no summary.json"; exit 1; }
[ "$(wc -l <run/series.csv)" -gt 2 ] || { echo "series.csv has no records"; exit 1; }
if grep -q '^SHEARBAND_RENDER:BOOL=OFF' "$build/CMakeCache.txt"; then
  echo "installed, --version '$version', quick case run (no figures: a render-off build)"
  exit 0
fi
png=$(find run/figures -name '*.png' 2>/dev/null | head -1)
[ -n "$png" ] || { echo "no PNG figure in run/figures"; exit 1; }
[ "$(head -c 4 "$png" | tail -c 3)" = "PNG" ] || { echo "$png is not a PNG file"; exit 1; }
echo "installed, --version '$version', quick case run from $dir/elsewhere: $(find run/figures -name '*.png' | wc -l) figures"
