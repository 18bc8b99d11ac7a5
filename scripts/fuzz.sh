#!/usr/bin/env bash
# Builds the libFuzzer targets with clang + ASan/UBSan and runs each for N seconds.
#   scripts/fuzz.sh [SECONDS_PER_TARGET=60] [BUILD_DIR=build-fuzz]
# Corpora grow in fuzz/corpus/<target>/ (seeded from the test fixtures); crashes are
# written to fuzz/crashes/<target>/ — copy each into tests/fuzz_regressions/<target>/
# once fixed, so every build replays it (ctest -R fuzz_regression).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${2:-build-fuzz}
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOOPSCOPE_FUZZ=ON \
  -DLOOPSCOPE_SANITIZE=ON -DLOOPSCOPE_BUILD_TESTS=OFF -DLOOPSCOPE_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$build" -j "$(nproc)" --target fuzzers > /dev/null
declare -A seeds=(
  [graphml_fuzzer]="tests/data/networks assets/networks"
  [network_json_fuzzer]="tests/data/networks"
  [trace_fuzzer]="tests/data/traces"
)
for target in graphml_fuzzer network_json_fuzzer trace_fuzzer; do
  [ -x "$build/fuzz/$target" ] || continue
  corpus="fuzz/corpus/$target"
  crashes="fuzz/crashes/$target"
  mkdir -p "$corpus" "$crashes"
  echo "== $target for ${seconds}s" >&2
  # shellcheck disable=SC2086
  "$build/fuzz/$target" "$corpus" ${seeds[$target]} -max_total_time="$seconds" -max_len=65536 \
    -rss_limit_mb=2048 -timeout=10 -artifact_prefix="$crashes/" -print_final_stats=1 2>&1 |
    grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|stat::new_units_added|ERROR|SUMMARY" >&2 || true
done
