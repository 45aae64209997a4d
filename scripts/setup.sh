#!/usr/bin/env bash
# Installs the Debian packages armswing needs (only those missing) and builds it (Release) in build/.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libmujoco-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
          nlohmann-json3-dev libgtest-dev libbenchmark-dev libmujoco-samples
          # pictures: matplotlib figures, MuJoCo offscreen rendering under Xvfb, ffmpeg video
          python3-matplotlib libglfw3-dev liblodepng-dev libgl-dev libgl1-mesa-dri xvfb xauth ffmpeg
          # the report page's browser test
          chromium
          # the config loader's fuzz test (clang++ with libFuzzer and the sanitizer runtimes)
          clang libclang-rt-dev
          # `armswing study --backend slurm` and its test's single-node cluster (controller, node daemon)
          slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "armswing setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
echo "armswing setup: built build/armswing (log: build.log)"
