#!/usr/bin/env bash
# Viz.Render: armswing_render draws a short dynamic walk headless (Xvfb + Mesa): a snapshot PNG
# and an H.264 MP4 of the right size; snapshots placed by --at and --step and seen through each
# camera preset; a fallen run says so; a missing run directory, a time outside the run, a step
# without single support and an unknown camera are bad input (exit 2).
# Usage: render_test.sh SOURCE_DIR ARMSWING_BINARY RENDER_BINARY
set -euo pipefail

source_dir=$1
armswing=$2
render=$3

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Fails the test with a message.
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# Runs the renderer under a virtual X server.
xrender() {
  xvfb-run -a -s "-screen 0 1920x1080x24" "$render" "$@"
}

"$armswing" walk --config "$source_dir/configs/dynamic.yaml" --set gait.steps=6 --out "$tmp/run" >/dev/null

# Snapshots: one PNG of the requested size with real content (a blank image compresses far below 20 kB).
xrender snapshots "$tmp/run" --out "$tmp/snap.png" --width 960 --height 540
[[ -f "$tmp/snap.png" ]] || fail "snapshots wrote no PNG"
[[ ! -e "$tmp/snap.png.partial" ]] || fail "snapshots left a .partial file"
size=$(stat -c %s "$tmp/snap.png")
(( size > 20000 )) || fail "snapshot PNG is only $size bytes"
dims=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 "$tmp/snap.png")
[[ "$dims" == "960,540" ]] || fail "snapshot PNG is $dims, expected 960,540"

# Placed snapshots: the default stance is from the middle of the steady state (steps 3 … 4 of 6);
# --at gives one tile per time; --step names its step; every camera preset draws.
out=$(xrender snapshots "$tmp/run" --out "$tmp/mid.png")
grep -q "left stance from the middle of the steady state of step [34] " <<<"$out" || fail "default stance: $out"
out=$(xrender snapshots "$tmp/run" --at 3.1,3.3 --width 800 --height 400 --camera front --out "$tmp/at.png")
grep -q "2 poses at the given times, camera front" <<<"$out" || fail "--at: $out"
[[ "$(ffprobe -v error -show_entries stream=width,height -of csv=p=0 "$tmp/at.png")" == "800,400" ]] || fail "--at size"
out=$(xrender snapshots "$tmp/run" --step 2 --out "$tmp/step.png")
grep -q "stance of step 2 " <<<"$out" || fail "--step 2: $out"
for camera in oblique side top follow; do
  xrender snapshots "$tmp/run" --camera "$camera" --width 480 --height 270 --out "$tmp/cam_$camera.png" >/dev/null ||
    fail "camera $camera"
done
for bad in "--at 99" "--step 40" "--camera sky"; do
  status=0
  # shellcheck disable=SC2086
  xrender snapshots "$tmp/run" $bad --out "$tmp/bad.png" 2>"$tmp/err.txt" >/dev/null || status=$?
  (( status == 2 )) || fail "$bad: exit status $status, expected 2"
  [[ ! -e "$tmp/bad.png" ]] || fail "$bad: wrote an image"
done
# A fallen run: its snapshots and video say so (on the console here; on every picture as a banner).
"$armswing" walk --config "$source_dir/configs/dynamic.yaml" --set gait.steps=6 --set ground.friction=0.06 \
  --out "$tmp/fell" >/dev/null || true
out=$(xrender snapshots "$tmp/fell" --out "$tmp/fell.png")
grep -q "the run did not finish: FELL at t = " <<<"$out" || fail "fallen run without its banner: $out"
grep -q "NOT steady state" <<<"$out" || fail "fallen run: the fallback stance is not said: $out"

# Video: an H.264 stream of the requested size with about (duration x fps) frames.
xrender video "$tmp/run" --out "$tmp/walk.mp4" --width 640 --height 360 --fps 10 --speed 2
[[ -f "$tmp/walk.mp4" ]] || fail "video wrote no MP4"
[[ ! -e "$tmp/walk.mp4.partial" ]] || fail "video left a .partial file"
info=$(ffprobe -v error -select_streams v:0 -count_frames \
  -show_entries stream=codec_name,width,height,nb_read_frames -of csv=p=0 "$tmp/walk.mp4")
IFS=, read -r codec width height frames <<<"$info"
[[ "$codec" == "h264" ]] || fail "video codec is '$codec', expected h264"
[[ "$width" == 640 && "$height" == 360 ]] || fail "video is ${width}x${height}, expected 640x360"
(( frames >= 20 )) || fail "video has only $frames frames"

# Bad input: a missing run directory exits 2 and writes nothing.
status=0
xrender snapshots "$tmp/no_such_run" --out "$tmp/missing.png" 2>"$tmp/err.txt" || status=$?
(( status == 2 )) || fail "missing run directory: exit status $status, expected 2"
grep -q "does not exist" "$tmp/err.txt" || fail "missing run directory: unclear message: $(cat "$tmp/err.txt")"
[[ ! -e "$tmp/missing.png" && ! -e "$tmp/missing.png.partial" ]] || fail "missing run directory: wrote an image"

echo "Viz.Render: snapshot $size bytes, video $frames frames ${width}x${height}"
