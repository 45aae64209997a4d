#!/usr/bin/env bash
# Viz.Plots: src/viz/plots.py draws every figure of a small walk and of tiny sweeps as PNG and
# SVG, and rejects directories that are not armswing runs with exit status 2 (no traceback). The
# leg-joints-over-a-stride figure is drawn with a note for a walk without a steady stride and from
# the strides of a static walk that has two; `armswing compare` draws its two figures of that walk.
# Usage: plots_test.sh SOURCE_DIR ARMSWING_BINARY [PYTHON]
# Exits 77 (CTest: skipped) when no Python 3 with matplotlib is installed.
set -euo pipefail

src=${1:?usage: plots_test.sh SOURCE_DIR ARMSWING_BINARY [PYTHON]}
bin=${2:?usage: plots_test.sh SOURCE_DIR ARMSWING_BINARY [PYTHON]}
py_hint=${3:-}
plots="$src/src/viz/plots.py"
config="$src/configs/dynamic.yaml"

fail() { echo "Viz.Plots: FAIL: $*" >&2; exit 1; }
[ -f "$plots" ] || fail "no $plots"
[ -x "$bin" ] || fail "no armswing binary at $bin"

# An interpreter with matplotlib: the one CMake found, else python3 on PATH, else Debian's.
py=""
for cand in "$py_hint" python3 /usr/bin/python3; do
  [ -n "$cand" ] || continue
  if command -v "$cand" > /dev/null 2>&1 && "$cand" -c "import matplotlib, numpy" > /dev/null 2>&1; then
    py=$cand
    break
  fi
done
if [ -z "$py" ]; then
  echo "Viz.Plots: SKIP: no Python 3 with matplotlib and numpy (Debian: apt-get install python3-matplotlib)"
  exit 77
fi
echo "Viz.Plots: using $py ($("$py" -c 'import matplotlib; print("matplotlib", matplotlib.__version__)'))"

work=$(mktemp -d "${TMPDIR:-/tmp}/armswing_plots_test.XXXXXX")
trap 'rm -rf "$work"' EXIT
export MPLCONFIGDIR="$work/mplconfig"  # matplotlib's cache: not in $HOME

# Runs plots.py; its stdout (the written files) goes to $work/<name>.out.
run_plots() {
  local name=$1
  shift
  "$py" "$plots" "$@" > "$work/$name.out" 2> "$work/$name.err" ||
    { cat "$work/$name.err" >&2; fail "plots.py $* exited $?"; }
}

# Checks that every figure NAME exists in DIR as a real PNG (> 10 kB) and an SVG, and that
# plots.py printed both paths.
check_figures() {
  local dir=$1 listing=$2
  shift 2
  local name png svg size
  for name in "$@"; do
    png="$dir/$name.png"
    svg="$dir/$name.svg"
    [ -f "$png" ] || fail "missing $png"
    [ -f "$svg" ] || fail "missing $svg"
    size=$(wc -c < "$png")
    [ "$size" -gt 10240 ] || fail "$png is only $size bytes"
    [ "$(head -c 4 "$png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "$png is not a PNG"
    grep -q "<svg" "$svg" || fail "$svg has no <svg element"
    grep -qxF "$png" "$listing" || fail "plots.py did not list $png"
    grep -qxF "$svg" "$listing" || fail "plots.py did not list $svg"
    echo "  ok $name (.png $size bytes, .svg $(wc -c < "$svg") bytes)"
  done
}

# Expects plots.py to reject its arguments with exit status 2, a message and no traceback.
expect_bad_input() {
  local rc=0
  "$py" "$plots" "$@" > "$work/bad.out" 2> "$work/bad.err" || rc=$?
  [ "$rc" -eq 2 ] || { cat "$work/bad.err" >&2; fail "plots.py $* exited $rc, expected 2"; }
  grep -q "error" "$work/bad.err" || fail "plots.py $* gave no error message"
  if grep -q "Traceback" "$work/bad.err"; then cat "$work/bad.err" >&2; fail "plots.py $* printed a traceback"; fi
  echo "  ok rejected ($*): $(head -n 1 "$work/bad.err")"
}

echo "Viz.Plots: making two walks (gait.steps=4; static, 8 steps) and two sweeps (gait.steps=4)"
"$bin" walk --config "$config" --set gait.steps=4 --out "$work/walk" > "$work/walk.log" 2>&1 ||
  { cat "$work/walk.log" >&2; fail "armswing walk failed"; }
"$bin" walk --config "$src/configs/static.yaml" --out "$work/static" > "$work/static.log" 2>&1 ||
  { cat "$work/static.log" >&2; fail "armswing walk (static) failed"; }
"$bin" sweep --config "$config" --set gait.steps=4 --set control.foot_moment=limit \
  --vary control.foot_moment_limit=0,20 --out "$work/limit" > "$work/limit.log" 2>&1 ||
  { cat "$work/limit.log" >&2; fail "armswing sweep (foot_moment_limit) failed"; }
"$bin" sweep --config "$config" --set gait.steps=4 --set control.foot_moment=zero \
  --vary ground.friction=0.3,1.0 --out "$work/friction" > "$work/friction.log" 2>&1 ||
  { cat "$work/friction.log" >&2; fail "armswing sweep (ground.friction) failed"; }

echo "Viz.Plots: walk figures"
run_plots walk walk "$work/walk"
check_figures "$work/walk/figures" "$work/walk.out" com_top_view shoulder_flexion stance_moment leg_joints_stride \
  ground_force_stride
# Matplotlib's SVG keeps each text as a comment: the 4-step walk has no steady stride, the note says so.
grep -q "no complete steady-state stride" "$work/walk/figures/leg_joints_stride.svg" ||
  fail "leg_joints_stride of a 4-step walk lacks its no-stride note"
run_plots static walk "$work/static"
check_figures "$work/static/figures" "$work/static.out" leg_joints_stride
grep -q "mean of 2 steady stride(s)" "$work/static/figures/leg_joints_stride.svg" ||
  fail "leg_joints_stride of the static walk does not show its two steady strides"
grep -q "knee flexion = −knee_angle" "$work/static/figures/leg_joints_stride.svg" ||
  fail "leg_joints_stride lacks the human knee curve"
check_figures "$work/static/figures" "$work/static.out" ground_force_stride
for text in "mean of 2 steady stride(s)" "Falisse et al. 2019" "lever of the horizontal force" "the free moments give"; do
  grep -qF "$text" "$work/static/figures/ground_force_stride.svg" ||
    fail "ground_force_stride of the static walk lacks '$text'"
done

echo "Viz.Plots: armswing compare's figures (src/viz/compare_plots.py) of the static walk"
"$bin" compare "$work/static" --out "$work/static_compare" > "$work/compare.log" 2>&1 ||
  { cat "$work/compare.log" >&2; fail "armswing compare failed"; }
for name in arm_ranges arm_vs_hip; do
  png="$work/static_compare/$name.png"
  [ -f "$png" ] || fail "armswing compare wrote no $png"
  size=$(wc -c < "$png")
  [ "$size" -gt 10240 ] || fail "$png is only $size bytes"
  echo "  ok $name (.png $size bytes)"
done
tail -n 1 "$work/compare.log" | grep -q "measures inside the human bands" || fail "compare's last line is not the count"

echo "Viz.Plots: sweep figures"
run_plots limit sweep "$work/limit"
check_figures "$work/limit/figures" "$work/limit.out" arm_swing_vs_moment_limit
run_plots friction sweep "$work/friction" "$work/friction" --labels first second --out "$work/friction_figs"
check_figures "$work/friction_figs" "$work/friction.out" yaw_slip_vs_friction

echo "Viz.Plots: bad input"
expect_bad_input walk "$work/no_such_directory"
expect_bad_input walk "$work/limit"                 # a sweep, not a walk
[ ! -e "$work/limit/figures/com_top_view.png" ] || fail "a rejected walk wrote figures"
expect_bad_input sweep "$work/walk"                 # a walk, not a sweep
expect_bad_input reproduce "$work/walk"             # no {static,dynamic}_{free,zero}
expect_bad_input sweep "$work/limit" "$work/friction"   # two different keys
expect_bad_input sweep "$work/limit" --labels a b   # two labels, one directory
cp -r "$work/static" "$work/bad_contact"
sed -i '2s/,flat,/,hop,/' "$work/bad_contact/timeseries.csv"   # a contact phase that is none of them
expect_bad_input walk "$work/bad_contact"
expect_bad_input walk                               # argparse: DIR missing

echo "Viz.Plots: passed"
