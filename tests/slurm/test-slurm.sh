#!/usr/bin/env bash
# make test-slurm: the cluster recipes of docs/sweep.md, run for real on this machine.
#
#   tests/slurm/test-slurm.sh LOOPSCOPE_BINARY
#
# 1. The unsharded sweep of tests/slurm/grid.json (the paper's grid, 30 trials: 2,160 runs).
# 2. GNU parallel: the docs' recipe over 4 shards. Shard 3 fails on the first go (a file where
#    its folder goes), so --halt stops the run; the same command again runs only the shards
#    that had not finished (--joblog, --resume-failed), then merge. Byte-identical to 1.
# 3. Slurm: a real single-node cluster (munged, slurmctld, slurmd on localhost, configured
#    from tests/slurm/slurm.conf.in). Everything it writes (state, spool, logs, pid files, the
#    munge key and socket) is under one temporary folder, removed at the end.
#    a. scripts/slurm/submit.sh: a 4-task array and the merge job; merged == 1.
#    b. A second array in which task 2 holds mid-run (tests/slurm/hold-shard.sh): it is
#       cancelled, requeued and resumes its checkpoint; the merge job, left waiting by the
#       failed dependency, is pointed at the requeued task as docs/sweep.md says; merged == 1.
# Every daemon it starts is stopped on exit, also on failure; a failure prints their logs.
# Exits 0 with a SKIPPED line when slurm-wlm or munge (or parallel) are not installed.
# TEST_SLURM_WAIT_SECONDS bounds each wait for a job (default 300); TEST_SLURM_KEEP=1 keeps
# the temporary folder (configs, logs, outputs) for a look afterwards.
set -euo pipefail

if [ $# -ne 1 ]; then
  echo "usage: $0 LOOPSCOPE_BINARY" >&2
  exit 2
fi
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
bin=$(realpath -m "$1")
PATH=$PATH:/usr/sbin:/sbin  # the daemons, off a user's PATH on Debian
shards=4
sweep_flags=(--network paper86.graphml --seed 7)  # relative: the jobs run in the work folder
wait_limit=${TEST_SLURM_WAIT_SECONDS:-300}        # per job waited for
start=$SECONDS

say() { echo "test-slurm: $*"; }

[ -x "$bin" ] || {
  say "FAILED: no loopscope binary at $1"
  exit 1
}
missing_slurm=()
for tool in munged munge unmunge slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$tool" >/dev/null || missing_slurm+=("$tool")
done
have_parallel=1
command -v parallel >/dev/null || have_parallel=0
if [ ${#missing_slurm[@]} -gt 0 ] && [ $have_parallel = 0 ]; then
  say "SKIPPED: slurm-wlm, munge and parallel are not installed (scripts/install-deps.sh adds them)"
  exit 0
fi

tmp=$(mktemp -d /tmp/slurm-test.XXXXXX)
chmod 755 "$tmp"  # munged wants every folder above its socket searchable
mkdir -p "$tmp/work" "$tmp/log" "$tmp/run"
cd "$tmp/work"
daemon_pids=()  # in start order
jobs=()         # every job id submitted

dump_logs() {
  echo "---- logs (test-slurm, $tmp) ----" >&2
  if [ -n "${SLURM_CONF:-}" ] && [ -f "${SLURM_CONF}" ]; then
    squeue -t all -o "%.12i %.10T %.20r %j" >&2 2>&1 || true
    for id in "${jobs[@]}"; do
      scontrol show job -o "$id" 2>&1 | tr ' ' '\n' |
        grep -E '^(JobId|ArrayTaskId|JobState|Reason|Dependency|ExitCode|Restarts)=' | paste -sd ' ' >&2
    done
  fi
  for f in "$tmp"/log/* "$tmp"/work/*/logs/*; do
    [ -f "$f" ] || continue
    echo "---- $f (last 40 lines)" >&2
    tail -n 40 "$f" >&2
  done
}

fail() {
  say "FAILED: $*" >&2
  dump_logs
  exit 1
}

# Stops what this script started, by process id: jobs first (slurmstepd outlives slurmd),
# then slurmd, slurmctld, munged; then anything still running in the temporary folder.
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if [ ${#jobs[@]} -gt 0 ] && [ -n "${SLURM_CONF:-}" ]; then
    scancel "${jobs[@]}" 2>/dev/null || true
    local deadline=$((SECONDS + 20))
    while [ $SECONDS -lt $deadline ] && [ -n "$(squeue -h -o %i 2>/dev/null)" ]; do sleep 0.5; done
  fi
  local i pid
  cd /
  for ((i = ${#daemon_pids[@]} - 1; i >= 0; --i)); do
    pid=${daemon_pids[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    local deadline=$((SECONDS + 10))
    while kill -0 "$pid" 2>/dev/null && [ $SECONDS -lt $deadline ]; do sleep 0.2; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  local proc
  for proc in /proc/[0-9]*; do
    pid=${proc#/proc/}
    [ "$pid" != $$ ] || continue
    case "$(readlink "$proc/cwd" 2>/dev/null)" in
      "$tmp" | "$tmp"/*) kill -KILL "$pid" 2>/dev/null || true ;;
    esac
  done
  if [ -n "${TEST_SLURM_KEEP:-}" ]; then
    say "kept $tmp (TEST_SLURM_KEEP)" >&2
  else
    rm -rf "$tmp"
  fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

daemons_alive() {  # $1: what is being waited for
  local pid
  for pid in "${daemon_pids[@]}"; do
    kill -0 "$pid" 2>/dev/null || fail "daemon $pid died while waiting for $1"
  done
}

# Waits up to $1 seconds for the command after it to succeed; $2 names what is awaited.
wait_for() {
  local limit=$1 what=$2
  shift 2
  local deadline=$((SECONDS + limit))
  until "$@" >/dev/null 2>&1; do
    daemons_alive "$what"
    [ $SECONDS -lt $deadline ] || fail "$what: not after $limit s"
    sleep 0.5
  done
}

# Same files, same bytes: the reference sweep in whole/ and a merge.
expect_identical() {
  local dir=$1 what=$2
  diff -r whole "$dir" >"$tmp/log/diff.txt" 2>&1 || fail "$what differs from the unsharded sweep: $(head -c 2000 "$tmp/log/diff.txt")"
  local files
  files=$(find "$dir" -type f | wc -l)
  [ "$files" -eq 9 ] || fail "$what has $files files, expected 9"
}

cp "$repo/assets/networks/paper86.graphml" paper86.graphml
cp "$here/grid.json" grid.json
"$bin" sweep --grid grid.json "${sweep_flags[@]}" --threads 2 --quiet --out whole ||
  fail "the unsharded sweep failed"
runs=$(($(wc -l <whole/runs.csv) - 1))
say "unsharded sweep: $runs runs in $((SECONDS - start)) s"
[ "$runs" -eq 2160 ] || fail "the unsharded sweep has $runs runs, expected 2160"

# ---- GNU parallel (docs/sweep.md, "GNU parallel") -------------------------------------------
parallel_sweep() {
  parallel --jobs 2 --halt now,fail=1 --termseq TERM,5000,KILL,25 --joblog par/joblog \
    --resume-failed "$bin" sweep --grid grid.json "${sweep_flags[@]}" --threads 1 --quiet \
    --resume --shard "{}/$shards" --out "par/shard-{}" ::: $(seq "$shards")
}
if [ $have_parallel = 1 ]; then
  mkdir -p par
  touch par/shard-3  # a file where shard 3's folder goes: the shard fails, parallel halts
  if parallel_sweep 2>"$tmp/log/parallel-1.err"; then
    fail "parallel: the first go should have failed on shard 3"
  fi
  grep -q "par/shard-3" "$tmp/log/parallel-1.err" ||
    fail "parallel: shard 3's error does not name its folder: $(cat "$tmp/log/parallel-1.err")"
  rm par/shard-3
  parallel_sweep || fail "parallel: the second go failed"
  # The second go ran only what had not finished: every shard succeeded exactly once.
  finished=$(awk 'NR > 1 && $7 == 0 && $8 == 0 { n[$1]++ } END { for (k in n) if (n[k] == 1) c++; print c + 0 }' par/joblog)
  [ "$finished" -eq "$shards" ] || fail "parallel: not every shard finished exactly once: $(cat par/joblog)"
  "$bin" merge $(seq -f 'par/shard-%g' "$shards") --out par/merged --quiet ||
    fail "parallel: merge failed"
  expect_identical par/merged "parallel"
  say "GNU parallel: $shards shards (shard 3 failing on the first go) merged byte-identical" \
    "to the unsharded sweep ($((SECONDS - start)) s)"
  checked="the GNU parallel merge and"
else
  say "SKIPPED the GNU parallel part: parallel is not installed (scripts/install-deps.sh)"
  checked=""
fi

if [ ${#missing_slurm[@]} -gt 0 ]; then
  say "SKIPPED the Slurm part: slurm-wlm/munge are not installed (missing: ${missing_slurm[*]};" \
    "scripts/install-deps.sh adds them)"
  exit 0
fi

# ---- A single-node Slurm cluster --------------------------------------------------------------
free_port() {  # a TCP port on 127.0.0.1 that nothing listens on
  local port
  for _ in $(seq 50); do
    port=$((20000 + RANDOM % 30000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return
    fi
  done
  fail "no free TCP port"
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))

mkdir -p "$tmp/munge/key" "$tmp/munge/socket" "$tmp/slurmctld" "$tmp/slurmd"
chmod 700 "$tmp/munge/key"
chmod 755 "$tmp/munge" "$tmp/munge/socket"
dd if=/dev/urandom of="$tmp/munge/key/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/key/munge.key"
socket="$tmp/munge/socket/munge.socket"
munged --foreground --socket="$socket" --key-file="$tmp/munge/key/munge.key" \
  --log-file="$tmp/log/munged.log" --pid-file="$tmp/run/munged.pid" \
  --seed-file="$tmp/munge/key/munged.seed" >"$tmp/log/munged.out" 2>&1 &
daemon_pids+=($!)
munge_ok() { munge -n -S "$socket" | unmunge -S "$socket"; }
wait_for 20 "munged" munge_ok

hardware=$(slurmd -C | head -n 1 | sed 's/^NodeName=[^ ]* //')  # CPUs=... RealMemory=...
export SLURM_CONF="$tmp/slurm.conf"
sed -e "s|@DIR@|$tmp|g" -e "s|@SLURMCTLD_PORT@|$ctld_port|" -e "s|@SLURMD_PORT@|$slurmd_port|" \
  -e "s|@USER@|$(id -un)|g" -e "s|@CRED_EXPIRE@|5|" -e "s|@NODE_HARDWARE@|$hardware|" \
  "$here/slurm.conf.in" >"$SLURM_CONF"
: >"$tmp/plugstack.conf"  # no SPANK plugins (not the system's /etc/slurm/plugstack.conf)

slurmctld -D -f "$SLURM_CONF" >"$tmp/log/slurmctld.out" 2>&1 &
daemon_pids+=($!)
ctld_up() { scontrol ping | grep -q "is UP"; }
wait_for 30 "slurmctld" ctld_up
slurmd -D -N localhost -f "$SLURM_CONF" >"$tmp/log/slurmd.out" 2>&1 &
daemon_pids+=($!)
node_idle() { [ "$(sinfo -h -n localhost -o %T)" = idle ]; }
wait_for 30 "slurmd (node localhost idle)" node_idle
say "Slurm up on localhost ($hardware; ports $ctld_port, $slurmd_port) after $((SECONDS - start)) s"

job_field() {  # job_field JOB FIELD: e.g. JobState from scontrol show job
  scontrol show job -o "$1" 2>/dev/null | head -n 1 | tr ' ' '\n' | sed -n "s/^$2=//p"
}
# Waits for job $1 to end; fails unless it ends $2 (COMPLETED, CANCELLED...).
wait_job() {
  local job=$1 want=$2 state reason
  local deadline=$((SECONDS + wait_limit))
  while :; do
    state=$(job_field "$job" JobState)
    reason=$(job_field "$job" Reason)
    case "$state" in
      COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE | PREEMPTED)
        [ "$state" = "$want" ] || fail "job $job ended $state, expected $want"
        return
        ;;
      PENDING)
        [ "$reason" != DependencyNeverSatisfied ] || fail "job $job: dependency never satisfied"
        ;;
    esac
    daemons_alive "job $job"
    [ $SECONDS -lt $deadline ] || fail "job $job still $state ($reason) after $wait_limit s"
    sleep 1
  done
}
submit() {  # submit OUT [env...]: scripts/slurm/submit.sh; sets $array and $merge
  local out=$1 ids
  shift
  ids=$(env "$@" "$repo/scripts/slurm/submit.sh" grid.json "$out" "$shards" "${sweep_flags[@]}") ||
    fail "submit.sh failed"
  read -r array merge <<<"$ids"
  [[ "$array" =~ ^[0-9]+$ && "$merge" =~ ^[0-9]+$ ]] || fail "submit.sh printed '$ids'"
  jobs+=("$array" "$merge")
}

# a. The array and the merge, as submitted by submit.sh.
submit sl1 LOOPSCOPE="$bin"
wait_job "$merge" COMPLETED
for ((k = 1; k <= shards; ++k)); do
  [ "$(job_field "${array}_$k" JobState)" = COMPLETED ] || fail "task ${array}_$k did not complete"
done
expect_identical sl1/merged "Slurm array"
say "Slurm: a $shards-task array and its merge job: byte-identical ($((SECONDS - start)) s)"

# b. Task 2 holds after 3 cells (18 runs) on its first attempt; cancel it there, requeue it.
submit sl2 LOOPSCOPE="$here/hold-shard.sh" LOOPSCOPE_REAL="$bin" HOLD_SHARD=2 HOLD_AFTER_CELLS=3
task="${array}_2"
held() { [ -f sl2/shard-2/checkpoint/runs.csv ] && [ "$(wc -l <sl2/shard-2/checkpoint/runs.csv)" -ge 19 ]; }
wait_for "$wait_limit" "task $task to hold mid-run" held
[ "$(job_field "$task" JobState)" = RUNNING ] || fail "task $task is not running at its hold"
scancel "$task"
wait_job "$task" CANCELLED
log2="sl2/logs/sweep-${task}.out"
grep -q "interrupted: 18 of 540 runs finished" "$log2" || fail "task $task: no interruption in $log2"
[ ! -e sl2/shard-2/manifest.json ] || fail "the cancelled shard 2 wrote its final files"
merge_stuck() { [ "$(job_field "$merge" Reason)" = DependencyNeverSatisfied ]; }
wait_for 30 "merge job $merge to wait on the failed dependency" merge_stuck
requeue() { scontrol requeue "$task"; }
wait_for 30 "scontrol requeue $task" requeue
scontrol update JobId="$merge" Dependency="afterok:$task,afterany:$array" ||
  fail "cannot point merge job $merge at the requeued task"
wait_job "$merge" COMPLETED
grep -q "resumed: 18 of 540 runs were in" "$log2" || fail "task $task did not resume: see $log2"
expect_identical sl2/merged "Slurm array with a cancelled and requeued task"
say "Slurm: a task cancelled mid-run, requeued and resumed ($((SECONDS - start)) s)"
say "OK in $((SECONDS - start)) s: $checked both Slurm merges are byte-identical" \
  "to the unsharded $runs-run sweep"
