#!/usr/bin/env bash
# Viz.Render: armswing_render draws a short dynamic walk headless (Xvfb + Mesa): a snapshot PNG
# and an H.264 MP4 of the right size, and a missing run directory is bad input (exit 2).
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

"$armswing" walk --config "$source_dir/configs/dynamic.yaml" --set gait.steps=4 --out "$tmp/run" >/dev/null

# Snapshots: one PNG of the requested size with real content (a blank image compresses far below 20 kB).
xrender snapshots "$tmp/run" --out "$tmp/snap.png" --width 960 --height 540
[[ -f "$tmp/snap.png" ]] || fail "snapshots wrote no PNG"
[[ ! -e "$tmp/snap.png.partial" ]] || fail "snapshots left a .partial file"
size=$(stat -c %s "$tmp/snap.png")
(( size > 20000 )) || fail "snapshot PNG is only $size bytes"
dims=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 "$tmp/snap.png")
[[ "$dims" == "960,540" ]] || fail "snapshot PNG is $dims, expected 960,540"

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
