#!/usr/bin/env bash
# Fuzzes dampsel's readers (tests/fuzz/README.md): builds the libFuzzer
# targets with clang, AddressSanitizer and UndefinedBehaviorSanitizer in
# build-fuzz/, then runs each for SECONDS (default 30) from its seed corpus.
# Usage: tools/fuzz.sh [SECONDS] [TARGET...]
# A defect stops the run with the input saved as build-fuzz/artifacts/TARGET-*;
# once fixed, copy that file into tests/fuzz/corpus/TARGET/ as a regression.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(acceleration_file curve_file dyno_file job_file rig_record scenarios vehicle_file weight)

bash tools/install-deps.sh
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DDAMPSEL_FUZZ=ON \
  -DDAMPSEL_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz --target fuzzers -j"$(nproc)"

mkdir -p build-fuzz/artifacts
for t in "${targets[@]}"; do
  work=build-fuzz/corpus/$t  # grows across runs; the seeds stay as they are
  mkdir -p "$work"
  echo "fuzz: $t for ${seconds} s" >&2
  log=build-fuzz/$t.log
  status=0
  UBSAN_OPTIONS=print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
    "build-fuzz/tests/fuzz/${t}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$t-" "$work" "tests/fuzz/corpus/$t" >"$log" 2>&1 ||
    status=$?
  grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss_mb)" "$log" >&2 || true
  if [ "$status" -ne 0 ]; then
    tail -n 40 "$log" >&2
    echo "fuzz: $t found a defect (build-fuzz/artifacts/$t-*, log $log)" >&2
    exit 1
  fi
done
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, no defect" >&2
