#!/usr/bin/env bash
# Builds the libFuzzer targets with clang + ASan/UBSan and runs each for N seconds;
# exits non-zero if any target crashes, leaks, times out or runs out of memory.
#   scripts/fuzz.sh [SECONDS_PER_TARGET=60] [BUILD_DIR=build-fuzz]
# BUILD_DIR may be an existing clang build configured with -DLOOPSCOPE_FUZZ=ON (make
# fuzz-smoke uses the sanitizer build, build-sanitize); otherwise it is configured here.
# Corpora grow in fuzz/corpus/<target>/ (seeded from the test fixtures); crashes are
# written to fuzz/crashes/<target>/ — copy each into tests/fuzz_regressions/<target>/
# once fixed, so every build replays it (ctest -R fuzz_regression).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${2:-build-fuzz}
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOOPSCOPE_FUZZ=ON \
    -DLOOPSCOPE_SANITIZE=ON -DLOOPSCOPE_BUILD_TESTS=OFF -DLOOPSCOPE_BUILD_BENCHMARKS=OFF > /dev/null
fi
cmake --build "$build" -j "$(nproc)" --target fuzzers > /dev/null
declare -A seeds=(
  [graphml_fuzzer]="tests/data/networks assets/networks"
  [network_json_fuzzer]="tests/data/networks"
  [trace_fuzzer]="tests/data/traces"
)
failed=()
for target in graphml_fuzzer network_json_fuzzer trace_fuzzer; do
  if [ ! -x "$build/fuzz/$target" ]; then
    echo "fuzz: $build/fuzz/$target was not built (configure with -DLOOPSCOPE_FUZZ=ON and clang)" >&2
    failed+=("$target")
    continue
  fi
  corpus="fuzz/corpus/$target"
  crashes="fuzz/crashes/$target"
  mkdir -p "$corpus" "$crashes"
  log="fuzz/crashes/$target.log"
  echo "== $target for ${seconds}s" >&2
  status=0
  # shellcheck disable=SC2086
  "$build/fuzz/$target" "$corpus" ${seeds[$target]} -max_total_time="$seconds" -max_len=65536 \
    -rss_limit_mb=2048 -timeout=10 -artifact_prefix="$crashes/" -print_final_stats=1 \
    > "$log" 2>&1 || status=$?
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|stat::new_units_added" "$log" >&2 || true
  if [ "$status" -ne 0 ]; then
    # A crash, leak, timeout or out-of-memory: show the report and the input it kept.
    echo "fuzz: $target FAILED (exit $status); report in $log, input(s) in $crashes/" >&2
    grep -E -A 30 "^==[0-9]+==ERROR|runtime error|ERROR: libFuzzer" "$log" | head -60 >&2 || true
    failed+=("$target")
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: failed: ${failed[*]}" >&2
  exit 1
fi
