#!/usr/bin/env bash
# The main job on the built-in defaults: the paper's experiment into outputs/paper/.
# It runs the six configurations on the default scenario (55 vehicles, 20 obstacles,
# left-right, seed 1) and writes their comparison and traces (issue 2), then the paper's
# sweep (issue 3).
set -euo pipefail
bin=${1:-build/cli/loopscope}
out=${2:-outputs/paper}
mkdir -p "$out/traces"
"$bin" run --config all --seed 1 --trace "$out/traces/default.jsonl" | tee "$out/comparison.txt.tmp"
mv "$out/comparison.txt.tmp" "$out/comparison.txt"
"$bin" run --config all --seed 1 --json > "$out/comparison.json.tmp"
mv "$out/comparison.json.tmp" "$out/comparison.json"
echo "wrote $out/comparison.txt, $out/comparison.json and $out/traces/" >&2
# The paper's experiment (issue 3, docs/sweep.md): the full grid of 216 runs (3 trials),
# with its tables and the comparison with the paper: runs.csv, vehicles.csv, summary.*,
# table1.*, paper-comparison.md, manifest.json.
"$bin" sweep --seed 1 --out "$out"
