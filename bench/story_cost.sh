#!/usr/bin/env bash
# What the story of a loop video costs (docs/rendering.md, "The story of a loop"): the
# default clip filmed with `render loop` (cards, captions, highlight, strip, subtitles) and
# with `render loop --plain`, alternating, REPS times each in one run. Prints each run's
# wall and CPU seconds (user + sys of the process and its threads), then the medians and
# the story's share of the story run: (story - plain) / story.
#   bash bench/story_cost.sh build/cli/loopscope [REPS=3] [extra render loop options...]
set -euo pipefail
bin=${1:?usage: story_cost.sh LOOPSCOPE [REPS] [render loop options...]}
reps=${2:-3}
shift $(($# >= 2 ? 2 : 1))
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# One run: "WALL CPU" in seconds.
measure() {
  local out=$1
  shift
  local t0 t1 c0 c1
  t0=$(date +%s.%N)
  TIMEFORMAT='%U %S'
  c1=$({ time "$bin" render loop --seed 1 -o "$out" --quiet "$@" >/dev/null 2>&1; } 2>&1)
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" -v c="$c1" 'BEGIN { split(c, u, " "); printf "%.3f %.3f\n", b - a, u[1] + u[2] }'
}

median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

: >"$tmp/story"
: >"$tmp/plain"
for ((i = 1; i <= reps; i++)); do
  s=$(measure "$tmp/story.mp4" "$@")
  p=$(measure "$tmp/plain.mp4" --plain "$@")
  echo "run $i: story wall $(cut -d' ' -f1 <<<"$s") s cpu $(cut -d' ' -f2 <<<"$s") s;" \
    "plain wall $(cut -d' ' -f1 <<<"$p") s cpu $(cut -d' ' -f2 <<<"$p") s"
  echo "$s" >>"$tmp/story"
  echo "$p" >>"$tmp/plain"
done
frames() { grep -o '"count": [0-9]*' "$1.frames.json" | head -1 | grep -o '[0-9]*$'; }
echo "frames: story $(frames "$tmp/story.mp4") (with the cards), plain $(frames "$tmp/plain.mp4")"
for col in 1 2; do
  name=$([ "$col" = 1 ] && echo wall || echo cpu)
  s=$(cut -d' ' -f"$col" "$tmp/story" | median)
  p=$(cut -d' ' -f"$col" "$tmp/plain" | median)
  awk -v n="$name" -v s="$s" -v p="$p" \
    'BEGIN { printf "median %s: story %.3f s, plain %.3f s: the story is %.1f%% of the story run\n", n, s, p, 100 * (s - p) / s }'
done
