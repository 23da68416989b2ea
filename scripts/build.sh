#!/usr/bin/env bash
# Configures and builds everything in build/ (Release, -march=native).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
if [ ! -f build/build.ninja ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build build -j "$(nproc)"
