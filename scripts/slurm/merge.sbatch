#!/bin/bash
# Merges the shards of a sweep array into the unsharded sweep's files (docs/sweep.md).
#
#   sbatch --dependency=afterok:ARRAY_JOB scripts/slurm/merge.sbatch OUT N
#
# runs `loopscope merge OUT/shard-1 ... OUT/shard-N --out OUT/merged`. The shard folders are
# named one by one, not globbed, so a shard that is missing or unfinished is named in the
# error; a failed merge writes nothing. LOOPSCOPE names the binary (default: loopscope).
#SBATCH --job-name=loopscope-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=01:00:00
set -euo pipefail

me="merge.sbatch"
if [ $# -ne 2 ] || ! [[ "$2" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: sbatch --dependency=afterok:ARRAY_JOB $me OUT N (N a positive integer)" >&2
  exit 2
fi
out=$1
count=$2
shards=()
for ((k = 1; k <= count; ++k)); do shards+=("$out/shard-$k"); done
echo "$me: merging $count shards of $out on $(hostname), $(date -u +%FT%TZ)"
exec "${LOOPSCOPE:-loopscope}" merge "${shards[@]}" --out "$out/merged"
