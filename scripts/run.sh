#!/usr/bin/env bash
# Sets up armswing, then runs the main job on the default model: the paper's four walks (static and
# dynamic, stance-foot moment free and zero) with comparison.json in runs/reproduce/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/armswing reproduce --out runs/reproduce
