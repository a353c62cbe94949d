#!/usr/bin/env bash
# README command 1: install what is missing, build in Release, run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/src/dampsel rank --verify
