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
"$bin" sweep --seed 1 --out "$out" --overwrite
# The paper's Figures 5-8 (issue 7, docs/charts.md) from that sweep, as PNG (200 dpi) and PDF:
# per-vehicle travel time boxplots (Figure 5: 15 vehicles, 6 obstacles; Figure 6: 55 vehicles,
# 20 obstacles) and mean travel time per configuration, one line per vehicle count, with 95%
# CIs as error bars where they overlap (Figures 7 and 8: 6 and 20 obstacles, the paper's configuration order); all
# left-right, as in the paper.
mkdir -p "$out/figures"
for ext in png pdf; do
  "$bin" plot boxplot --runs "$out" --vehicles 15 --obstacles 6 -o "$out/figures/fig5_boxplot_15v_6obs.$ext"
  "$bin" plot boxplot --runs "$out" --vehicles 55 --obstacles 20 -o "$out/figures/fig6_boxplot_55v_20obs.$ext"
  "$bin" plot lines --runs "$out" --obstacles 6 --paper-order -o "$out/figures/fig7_lines_6obs.$ext"
  "$bin" plot lines --runs "$out" --obstacles 20 --paper-order -o "$out/figures/fig8_lines_20obs.$ext"
done
# The paper's Figures 2 and 4 (issue 5, docs/rendering.md) from a Config 4 run of the default
# scenario: the network with its obstacle nodes and example trajectories, and the routing loop
# in six panels around the loop episode replay's loop finder picks; as PNG, PDF and SVG.
"$bin" run --config 4 --seed 1 --trace "$out/traces/config4.jsonl" > /dev/null
for fig in 2:fig2_network 4:fig4_routing_loop; do
  name=${fig#*:}
  "$bin" render figure "$out/traces/config4.jsonl" --figure "${fig%%:*}" \
    -o "$out/figures/$name.png" -o "$out/figures/$name.pdf" -o "$out/figures/$name.svg"
done
# The routing loop as videos (issue 6, docs/rendering.md): `render loop` runs the default
# scenario under Config 4 in memory, films the clearest loop episode replay's loop finder
# reports (the camera following the looping vehicle, its route and memory drawn, from 5 s
# before its first encounter through two cycles), and then the same draw under Config 4 and
# Config 6 side by side, captioned, in step. Each tells its story (issue 17): title and end
# cards, captions, and beside it its subtitles (.vtt), frame manifest (.frames.json) and
# poster (.poster.png).
"$bin" render loop --seed 1 -o "$out/loop_config4.mp4" --quiet
"$bin" render loop --seed 1 --side-by-side -o "$out/loop_config4_vs_config6.mp4" --quiet
# Beyond the paper (issue 13, docs/studies.md): the paper's open questions as studies, each
# one scenario key swept over its values (study.csv, line charts with CI bands, summary.md).
studies=${LOOPSCOPE_STUDIES:-$(dirname "$0")/../assets/studies}
for study in "$studies"/*.json; do
  "$bin" study "$study" --out "$out/studies/$(basename "$study" .json)" --quiet
done
# The folder as one page (issue 15, docs/report.md): index.html.
"$bin" report "$out" --quiet
echo "wrote $out/ (comparison, sweep tables, paper-comparison.md, figures/, loop_config4.mp4, loop_config4_vs_config6.mp4 with their .vtt, studies/, index.html)" >&2
