#!/bin/bash
# Test-only stand-in for the loopscope binary in tests/slurm/test-slurm.sh (LOOPSCOPE=this).
# On the first attempt of array task HOLD_SHARD it sets loopscope's test hook
# LOOPSCOPE_TEST_HOLD_AFTER_CELLS=HOLD_AFTER_CELLS (cli/sweep_command.cpp): the sweep waits
# once that many cells are in its checkpoint until a signal comes, so the test cancels the
# task mid-run on any machine. A requeued attempt (SLURM_RESTART_COUNT > 0) runs straight on.
set -euo pipefail
if [ "${SLURM_ARRAY_TASK_ID:-}" = "${HOLD_SHARD:?}" ] && [ "${SLURM_RESTART_COUNT:-0}" = 0 ]; then
  export LOOPSCOPE_TEST_HOLD_AFTER_CELLS="${HOLD_AFTER_CELLS:?}"
fi
exec "${LOOPSCOPE_REAL:?}" "$@"
