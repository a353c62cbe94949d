#!/usr/bin/env bash
# Runs every Google Benchmark program and writes benchmarks/REPORT.md and
# benchmarks/REPORT.html (bench_report, with the targets in
# benchmarks/targets.json). Not part of CI: the figures are measurements.
#
#   tools/bench.sh [REPETITIONS] [PROGRAM...]   (default 5, every program)
#
# Run it on a quiet machine: nothing else compiling or testing.
set -euo pipefail
cd "$(dirname "$0")/.."
reps="${1:-5}"
shift || true
programs=("$@")
[ ${#programs[@]} -gt 0 ] || programs=(control_benchmark catalogue_benchmark ride_benchmark rank_benchmark rig_benchmark)

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDAMPSEL_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build -j"$(nproc)" --target bench_report catalogue "${programs[@]}"
out=build/bench
mkdir -p "$out"
results=()
for p in "${programs[@]}"; do
  echo "== $p ($reps repetitions)"
  "build/benchmarks/$p" --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
    --benchmark_out="$out/$p.json" --benchmark_out_format=json
  results+=("$out/$p.json")
done
commit="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
git diff --quiet 2>/dev/null || commit="$commit (with uncommitted changes)"
build/benchmarks/bench_report --targets benchmarks/targets.json --md benchmarks/REPORT.md \
  --html benchmarks/REPORT.html --readme benchmarks/README.md --commit "$commit" "${results[@]}"
