#!/usr/bin/env bash
# Sets up armswing, then runs the main job on the default model: the paper's static and dynamic walks.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/armswing walk --config configs/static.yaml --out runs/static
build/armswing walk --config configs/dynamic.yaml --out runs/dynamic
