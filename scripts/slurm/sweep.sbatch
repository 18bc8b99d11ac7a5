#!/bin/bash
# One shard of a loopscope sweep per Slurm array task (docs/sweep.md, "Slurm job array").
#
#   sbatch --array=1-N scripts/slurm/sweep.sbatch OUT N [loopscope sweep flags...]
#
# scripts/slurm/submit.sh is the usual way in: it submits this array and the merge after it.
# Array task K runs
#
#   loopscope sweep FLAGS --shard K/N --out OUT/shard-K --resume [--threads CPUS]
#
# --resume: a task that is requeued (preemption, a node failure, `scontrol requeue`) or
# resubmitted continues from its own checkpoint; with no checkpoint it runs the whole shard.
# N is an argument rather than SLURM_ARRAY_TASK_COUNT so that a task resubmitted alone
# (sbatch --array=17 ...) still runs shard 17 of N. A task index outside 1..N is refused by
# loopscope before anything runs (exit 2). --threads defaults to the task's CPUs.
# LOOPSCOPE names the binary (default: loopscope on PATH).
#
# The defaults below suit the paper's grid at a few thousand runs per task; override them on
# the sbatch command line or with SBATCH_PARTITION, SBATCH_TIMELIMIT, SBATCH_MEM_PER_NODE.
#SBATCH --job-name=loopscope-sweep
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=01:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

me="sweep.sbatch"
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=1-N $me OUT N [loopscope sweep flags...]" >&2
  exit 2
fi
out=$1
count=$2
shift 2
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "$me: not an array task (submit with sbatch --array=1-$count)" >&2
  exit 2
fi
if ! [[ "$count" =~ ^[1-9][0-9]*$ ]]; then
  echo "$me: N must be a positive integer (got '$count')" >&2
  exit 2
fi
threads=(--threads "${SLURM_CPUS_PER_TASK:-1}")
for arg in "$@"; do
  case "$arg" in
    --shard | --shard=* | --out | --out=* | --resume)
      echo "$me: $arg is set by this script (--shard K/N --out OUT/shard-K --resume)" >&2
      exit 2
      ;;
    --threads | --threads=*) threads=() ;;
  esac
done

task=$SLURM_ARRAY_TASK_ID
echo "$me: shard $task/$count of job ${SLURM_ARRAY_JOB_ID:-?} on $(hostname)," \
  "attempt $((${SLURM_RESTART_COUNT:-0} + 1)), $(date -u +%FT%TZ)"
# exec: the time limit's SIGTERM reaches loopscope itself, which then saves its checkpoint.
exec "${LOOPSCOPE:-loopscope}" sweep "$@" "${threads[@]}" --shard "$task/$count" \
  --out "$out/shard-$task" --resume
