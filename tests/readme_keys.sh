#!/bin/sh
# README.md's key tables are `shearband keys --markdown`, between the lines
# "<!-- keys:begin ... -->" and "<!-- keys:end -->". Fails, showing the
# difference and how to regenerate, when they differ; --write regenerates.
# Usage: readme_keys.sh <shearband> <README.md> [--write]
set -eu
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"  # as tests/cli_test_env.sh
bin=$1
readme=$2
mode=${3:-check}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" keys --markdown >"$tmp/keys.md"
if [ "$(grep -c '^<!-- keys:begin' "$readme")" != 1 ] || [ "$(grep -c '^<!-- keys:end -->$' "$readme")" != 1 ]; then
  echo "$readme: needs one line starting <!-- keys:begin and one <!-- keys:end --> around the key tables"
  exit 1
fi
awk '/^<!-- keys:end -->$/ { inside = 0 } inside { print } /^<!-- keys:begin/ { inside = 1 }' "$readme" >"$tmp/readme.md"
cmp -s "$tmp/keys.md" "$tmp/readme.md" && { echo "README.md's key tables are shearband keys --markdown"; exit 0; }
if [ "$mode" = "--write" ]; then
  awk -v keys="$tmp/keys.md" '
    /^<!-- keys:end -->$/ { inside = 0 }
    !inside { print }
    /^<!-- keys:begin/ { inside = 1; while ((getline line < keys) > 0) print line }' "$readme" >"$tmp/new.md"
  cat "$tmp/new.md" >"$readme"
  echo "rewrote the key tables in $readme"
  exit 0
fi
diff -u "$tmp/readme.md" "$tmp/keys.md" | head -60 || true
echo "README.md's key tables differ from \`shearband keys --markdown\` (above: - README, + the program)."
echo "Regenerate them: sh tests/readme_keys.sh $bin $readme --write"
exit 1
