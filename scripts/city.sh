#!/usr/bin/env bash
# `make city` (README.md, "A real city"): the bundled OpenStreetMap extract
# (assets/networks/osmnx-planet-10.068-48.135.osm, ODbL, assets/networks/README.md) imported
# and simulated under Configs 4 and 6, into outputs/city/:
#   network.graphml   the imported road network (projected to UTM metres, road shapes kept)
#   network-info.txt  its counts, components and west-east free-flow times
#   sweep/            the sweep's tables for Configs 4 and 6 (summary.csv, ..., docs/sweep.md)
#   c6.jsonl          one Config 6 trace; frame.png its frame at t = 20 s; city.mp4 a short video
# The extract is a few streets: the drive filter keeps 4 intersections of its service and
# track roads, so the import takes every road a car can use (--ways drive_private).
set -euo pipefail
bin=${1:-build/cli/loopscope}
out=${2:-outputs/city}
here=$(cd "$(dirname "$0")/.." && pwd)
osm="$here/assets/networks/osmnx-planet-10.068-48.135.osm"
mkdir -p "$out"
net="$out/network.graphml"
"$bin" network import "$osm" --ways drive_private -o "$net"
"$bin" network info "$net" > "$out/network-info.txt"
# TODO(issue 14 part two): --patterns od (trips in proportion to demand) and the city horizon
# once scenarios take them; until then the random pattern and the default horizon.
rm -rf "$out/sweep"
"$bin" sweep --network "$net" --configs 4,6 --patterns random --vehicles 10 --obstacles 3 \
  --trials 3 --seed 1 --out "$out/sweep" --quiet
"$bin" run --network "$net" --pattern random --vehicles 10 --obstacles 3 --config 6 --seed 1 \
  --trace "$out/c6.jsonl" > "$out/c6.txt"
frames=$(mktemp -d)
trap 'rm -rf "$frames"' EXIT
"$bin" render frames "$out/c6.jsonl" --from 20 --to 20 --size 1280x720 --quiet -o "$frames"
mv "$frames/frame_00000.png" "$out/frame.png"
"$bin" render video "$out/c6.jsonl" --to 30 --size 1280x720 --quiet -o "$out/city.mp4"
echo "wrote $out/network.graphml, network-info.txt, sweep/summary.csv, frame.png and city.mp4" >&2
