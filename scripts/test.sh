#!/usr/bin/env bash
# Sets up armswing, then runs the whole test suite (unit, identity and walking tests).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 900
