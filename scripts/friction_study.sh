#!/usr/bin/env bash
# The paper's friction claim put to the test: ground.friction swept from 0.1 to 1.0, and a
# 1 m floor patch of lower friction from x = 1 m, for both presets, stance-foot moment free and
# zero. Writes runs/friction/<preset>_<condition>_{friction,patch}/study.csv (docs/results.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
for preset in static dynamic; do
  for cond in free zero; do
    build/armswing sweep --config configs/$preset.yaml --set control.foot_moment=$cond \
      --vary ground.friction=0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1.0 --out runs/friction/${preset}_${cond}_friction
    build/armswing sweep --config configs/$preset.yaml --set control.foot_moment=$cond \
      --set ground.patch_start=1.0 --set ground.patch_length=1.0 \
      --vary ground.patch_friction=0.05,0.1,0.2,0.3,0.5 --out runs/friction/${preset}_${cond}_patch
  done
done
