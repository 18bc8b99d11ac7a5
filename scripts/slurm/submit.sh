#!/usr/bin/env bash
# Submits a sharded loopscope sweep to Slurm (docs/sweep.md, "Slurm job array"):
#
#   scripts/slurm/submit.sh GRID OUT N [loopscope sweep flags...]
#
# a job array of N tasks (sweep.sbatch: task K writes OUT/shard-K) and, after it
# (--dependency=afterok), the merge (merge.sbatch: OUT/merged). Logs go to OUT/logs/. Prints
# "ARRAY_JOB_ID MERGE_JOB_ID" on stdout. The flags after N (--network, --seed, --threads,
# --vehicles...) go to every task's `loopscope sweep` unchanged, after --grid GRID; relative
# paths in them are read from the current folder, where the jobs run.
#
# Environment: LOOPSCOPE, the binary (default: loopscope on PATH); LOOPSCOPE_CPUS_PER_TASK
# (default 1, also the sweep's --threads); and Slurm's own SBATCH_PARTITION, SBATCH_TIMELIMIT,
# SBATCH_MEM_PER_NODE, SBATCH_ACCOUNT, SBATCH_QOS..., which apply to both jobs.
set -euo pipefail

me="submit.sh"
usage() {
  echo "usage: $me GRID OUT N [loopscope sweep flags...]" >&2
  exit 2
}
[ $# -ge 3 ] || usage
grid=$1
out=$2
count=$3
shift 3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

if [ ! -f "$grid" ] || [ ! -r "$grid" ]; then
  echo "$me: cannot read the grid file $grid" >&2
  exit 2
fi
if ! [[ "$count" =~ ^[1-9][0-9]*$ ]]; then
  echo "$me: N must be a positive integer (got '$count')" >&2
  exit 2
fi
cpus=${LOOPSCOPE_CPUS_PER_TASK:-1}
if ! [[ "$cpus" =~ ^[1-9][0-9]*$ ]]; then
  echo "$me: LOOPSCOPE_CPUS_PER_TASK must be a positive integer (got '$cpus')" >&2
  exit 2
fi
for arg in "$@"; do
  case "$arg" in
    --grid | --grid=* | --shard | --shard=* | --out | --out=* | --resume)
      echo "$me: $arg is set by the scripts (--grid GRID --shard K/N --out OUT/shard-K --resume)" >&2
      exit 2
      ;;
  esac
done
bin=$(command -v "${LOOPSCOPE:-loopscope}" || true)
if [ -z "$bin" ] || [ ! -x "$bin" ]; then
  echo "$me: no loopscope binary: put it on PATH or set LOOPSCOPE (got '${LOOPSCOPE:-loopscope}')" >&2
  exit 2
fi
bin=$(realpath "$bin")
grid=$(realpath "$grid")
mkdir -p "$out/logs"
out=$(realpath "$out")
case "$bin$out" in
  *,*)
    echo "$me: the paths of the binary and of OUT must not contain a comma (sbatch --export)" >&2
    exit 2
    ;;
esac

array=$(sbatch --parsable --array="1-$count" --cpus-per-task="$cpus" \
  --output="$out/logs/sweep-%A_%a.out" --export="ALL,LOOPSCOPE=$bin" \
  "$here/sweep.sbatch" "$out" "$count" --grid "$grid" "$@")
array=${array%%;*}
if ! merge=$(sbatch --parsable --dependency="afterok:$array" --output="$out/logs/merge-%j.out" \
  --export="ALL,LOOPSCOPE=$bin" "$here/merge.sbatch" "$out" "$count"); then
  echo "$me: the sweep array is job $array, but the merge could not be submitted; submit it with:" >&2
  echo "  sbatch --dependency=afterok:$array $here/merge.sbatch $out $count" >&2
  exit 1
fi
merge=${merge%%;*}
echo "$me: sweep array job $array (tasks 1-$count write $out/shard-K)," \
  "merge job $merge after it ($out/merged); logs in $out/logs/" >&2
echo "$array $merge"
