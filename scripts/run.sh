#!/usr/bin/env bash
# Sets up armswing, then runs the main job on the default model: the paper's four walks (static and
# dynamic, stance-foot moment free and zero) with comparison.json in runs/reproduce/. Exits non-zero,
# loudly, when a claim fails or a walk does not finish (the main job's result regressed).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
status=0
build/armswing reproduce --out runs/reproduce || status=$?
if [ "$status" -ne 0 ]; then
  echo >&2
  echo "armswing run.sh: FAILED (exit $status): the main job's result regressed; a claim failed or a walk did" >&2
  echo "not finish. The FAIL lines above and runs/reproduce/comparison.json say which." >&2
  exit "$status"
fi
echo "armswing run.sh: every claim passes (runs/reproduce/comparison.json, runs/reproduce/report.html)"
