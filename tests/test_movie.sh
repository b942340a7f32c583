#!/bin/sh
# Issue 17: `shearband movie` on the fixture run (tests/vtk_run.sh): ffprobe
# counts one frame per saved state of the field (distinct steps, read from
# summary.json) at the size asked; without ffmpeg on PATH, and with an odd
# width, the command stops with a message. Skipped (exit 77) where ffmpeg
# or ffprobe is not installed (Debian: apt-get install ffmpeg).
# Usage: test_movie.sh <shearband> <run dir>
set -eu
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
bin=$1 run=$2
for p in ffmpeg ffprobe python3; do
  command -v $p >/dev/null 2>&1 || { echo "skipped: $p not found (Debian: apt-get install ffmpeg python3)"; exit 77; }
done
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# No ffmpeg on PATH (the program is called by its path): a message, exit 1.
status=0
PATH=/nonexistent "$bin" movie "$run" --field effective_strain --out "$dir/a.mp4" 2>"$dir/err" || status=$?
[ $status -ne 0 ] && grep -q "ffmpeg not found" "$dir/err" || { echo "no ffmpeg: status $status"; cat "$dir/err"; exit 1; }
[ ! -e "$dir/a.mp4" ] || { echo "a movie was written without ffmpeg"; exit 1; }
status=0
"$bin" movie "$run" --field effective_strain --out "$dir/a.mp4" --width 641 2>"$dir/err" || status=$?
[ $status -ne 0 ] && grep -q "even" "$dir/err" || { echo "odd width accepted"; cat "$dir/err"; exit 1; }

"$bin" movie "$run" --field rotation --fps 5 --width 480 --height 640 --out "$dir/band.mp4" >"$dir/out.json"
want=$(python3 -c '
import json, sys
states = json.load(open(sys.argv[1]))["outputs"]["states"]
print(len({s["step"] for t, s in states.items() if f"fields/rotation_{t}.csv" in s["files"]}))' "$run/summary.json")
got=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height \
  -of default=noprint_wrappers=1 "$dir/band.mp4" | sort | tr '\n' ' ')
[ "$got" = "height=640 nb_read_frames=$want width=480 " ] || { echo "ffprobe: $got; expected $want frames, 480 x 640"; exit 1; }
[ "$want" -ge 4 ] || { echo "only $want states: the fixture saved too few"; exit 1; }
[ ! -e "$dir/band.mp4.partial" ] || { echo "the partial file was left"; exit 1; }
echo "movie: $want frames, 480 x 640 ($got)"
