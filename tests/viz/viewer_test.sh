#!/usr/bin/env bash
# Viz.Viewer: armswing view (armswing_view) walks live in a real GLFW window under Xvfb + Mesa,
# and plays a run directory back (--replay).
# Two screenshots of one walk, taken at two simulation times with a scripted key press between
# them, must show the walking human (PNG of the window's size, well above a blank image's size,
# pixel variance) and must differ; the key press must be acted on. A missing config file is bad
# input (exit 2, the config error's message), and no display is a clear error (exit 1).
# Usage: viewer_test.sh SOURCE_DIR ARMSWING_BINARY VIEW_BINARY
set -euo pipefail

source_dir=$1
armswing=$2
view=$3

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Fails the test with a message.
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# Runs a command under a virtual X server.
xrun() {
  xvfb-run -a -s "-screen 0 1920x1080x24" "$@"
}

# Mean and standard deviation of a PNG's grey levels (0-255), via ffmpeg's signalstats.
grey_stats() {
  ffmpeg -v error -i "$1" -vf "format=gray,signalstats,metadata=print:file=-" -f null - |
    awk -F= '/YAVG/ {avg=$2} /YLOW/ {low=$2} /YHIGH/ {high=$2} END {printf "%d %d %d\n", avg, low, high}'
}

# Through `armswing view`, as a user starts it: a short dynamic walk (first step at t = 2 s), the
# foot moment switched to zero at 2.6 s, the speed to 0.25x at 3.2 s (two S presses).
status=0
xrun "$armswing" view --config "$source_dir/configs/dynamic.yaml" --set gait.steps=6 \
  --width 960 --height 540 --screenshot "$tmp/a.png" --at 3.0 --screenshot "$tmp/b.png" --at 3.6 \
  --press 2.6:m --press 3.2:s --press 3.2:s --timeout 200 >"$tmp/out.txt" 2>"$tmp/err.txt" || status=$?
(( status == 0 )) || fail "viewer exit status $status: $(cat "$tmp/err.txt")"
for png in a b; do
  f="$tmp/$png.png"
  [[ -f "$f" ]] || fail "no screenshot $png.png; output: $(cat "$tmp/out.txt")"
  [[ ! -e "$f.partial" ]] || fail "screenshot $png left a .partial file"
  dims=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 "$f")
  [[ "$dims" == "960,540" ]] || fail "screenshot $png is $dims, expected 960,540 (the window)"
  size=$(stat -c %s "$f")
  # A blank or single-colour window compresses to a few kB; the scene, plots and text do not.
  (( size > 60000 )) || fail "screenshot $png is only $size bytes: nothing drawn?"
  read -r avg low high <<<"$(grey_stats "$f")"
  (( high - low > 100 )) || fail "screenshot $png has grey levels $low..$high only: no contrast, nothing drawn?"
done
grep -q "a.png: 960x540 at t = 3.00[0-9] s$" "$tmp/out.txt" || fail "screenshot a not taken at t = 3.0 s: $(cat "$tmp/out.txt")"
grep -q "b.png: 960x540 at t = 3.60[0-9] s$" "$tmp/out.txt" || fail "screenshot b not taken at t = 3.6 s: $(cat "$tmp/out.txt")"
grep -q "t = 2.60[0-9] s: foot moment zero" "$tmp/out.txt" || fail "the scripted M press was not acted on: $(cat "$tmp/out.txt")"
grep -q "t = 3.20[0-9] s: speed 0.25x" "$tmp/out.txt" || fail "the scripted S presses were not acted on: $(cat "$tmp/out.txt")"
grep -q "walk fell\|walk failed" "$tmp/out.txt" && fail "the walk did not survive the switch to zero: $(cat "$tmp/out.txt")"
cmp -s "$tmp/a.png" "$tmp/b.png" && fail "the screenshots at t = 3.0 s and 3.6 s are identical: nothing moves"
# How much the pictures differ: mean absolute difference of grey levels (the human walked, the
# plots scrolled, the clock moved); identical pictures give 0.
diff=$(ffmpeg -v error -i "$tmp/a.png" -i "$tmp/b.png" \
  -filter_complex "[0:v]format=gray[a];[1:v]format=gray[b];[a][b]blend=all_mode=difference,signalstats,metadata=print:file=-" \
  -f null - | awk -F= '/YAVG/ {printf "%.2f", $2}')
awk -v d="$diff" 'BEGIN {exit !(d > 0.3)}' || fail "the screenshots barely differ (mean grey difference $diff)"

# Bad input: a missing config file exits 2 with the config error's message, before any window.
status=0
xrun "$view" --config "$tmp/no_such.yaml" --screenshot "$tmp/c.png" --at 1 2>"$tmp/err.txt" || status=$?
(( status == 2 )) || fail "missing config: exit status $status, expected 2"
grep -q "config error" "$tmp/err.txt" && grep -q "no_such.yaml" "$tmp/err.txt" ||
  fail "missing config: unclear message: $(cat "$tmp/err.txt")"
[[ ! -e "$tmp/c.png" ]] || fail "missing config: wrote a screenshot"

# Bad input: a --screenshot without its --at.
status=0
"$view" --screenshot "$tmp/c.png" 2>"$tmp/err.txt" || status=$?
(( status == 2 )) || fail "--screenshot without --at: exit status $status, expected 2"
grep -q -- "--at" "$tmp/err.txt" || fail "--screenshot without --at: unclear message: $(cat "$tmp/err.txt")"

# No display: exit 1 naming the fix.
status=0
env -u DISPLAY "$view" --config "$source_dir/configs/dynamic.yaml" 2>"$tmp/err.txt" || status=$?
(( status == 1 )) || fail "no display: exit status $status, expected 1"
grep -q "no display" "$tmp/err.txt" && grep -q "xvfb-run" "$tmp/err.txt" ||
  fail "no display: unclear message: $(cat "$tmp/err.txt")"

# Replay: a run directory played back, screenshots at chosen times of it (the replay jumps there),
# two different poses; --replay with --config is bad input.
"$armswing" walk --config "$source_dir/configs/dynamic.yaml" --set gait.steps=4 --out "$tmp/run" >/dev/null
out=$(xrun "$armswing" view --replay "$tmp/run" --screenshot "$tmp/r1.png" --at 2.3 --screenshot "$tmp/r2.png" --at 3.4)
grep -q "r2.png: 1280x720 at t = 3.400 s of the replay" <<<"$out" || fail "replay screenshots: $out"
cmp -s "$tmp/r1.png" "$tmp/r2.png" && fail "replay: the two poses look the same"
status=0
"$view" --replay "$tmp/run" --config "$source_dir/configs/dynamic.yaml" 2>"$tmp/err.txt" >/dev/null || status=$?
(( status == 2 )) || fail "--replay with --config: exit status $status, expected 2"

echo "Viz.Viewer: screenshots $(stat -c %s "$tmp/a.png") and $(stat -c %s "$tmp/b.png") bytes, mean grey difference $diff"
