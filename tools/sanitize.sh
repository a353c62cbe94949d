#!/usr/bin/env bash
# Runs the whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (g++, -O1) in build-sanitize/. Not part of CI: on 2 cores the build takes
# about 35 minutes and the suite about 6. Any sanitizer report fails its test.
# Usage: tools/sanitize.sh [CTEST ARGS...]   e.g. tools/sanitize.sh -R Emulation
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DDAMPSEL_SANITIZE=ON \
  -DDAMPSEL_BUILD_TESTS=ON -DDAMPSEL_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-sanitize -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" --timeout 1500 "$@"
