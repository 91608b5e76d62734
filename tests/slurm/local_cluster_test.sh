#!/usr/bin/env bash
# slurm.local_cluster: scripts/slurm-local starts a one-node Slurm that runs a job array, a job
# that depends on it and a scancel, then stops it. Exits 77 (skipped) when not root; missing
# Slurm binaries as root are a failure. Prints the submit-to-done time of 3 trivial tasks.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
slurm_local=$repo/scripts/slurm-local

if [ "$(id -u)" -ne 0 ]; then
  echo "slurm_local: skipped, needs root (slurmd runs the jobs as root)"
  exit 77
fi

fail() { echo "slurm_local: FAIL: $*" >&2; exit 1; }
now_us() { echo "${EPOCHREALTIME//[!0-9]/}"; }
# Seconds since a now_us reading, with DIGITS (1 or 2) decimals.
since() { local d=$(($(now_us) - $1)); printf '%d.%0*d' $((d / 1000000)) "$2" $((d % 1000000 / 10 ** (6 - $2))); }

work=$(mktemp -d /tmp/np-slurm-test.XXXXXX)
cleanup() {
  "$slurm_local" stop "$work/cluster" || true
  rm -rf "$work"
}
trap cleanup EXIT

line=$("$slurm_local" start "$work/cluster") || fail "scripts/slurm-local start failed"
[ "$line" = "export SLURM_CONF=$work/cluster/slurm.conf" ] || fail "start printed '$line'"
eval "$line"
out=$work/out
mkdir "$out"

# Whether any of the jobs (comma-separated) is pending, running or completing; a squeue that
# fails counts as yes, so that a busy controller never reads as done.
queued() { local left; left=$(squeue -h -j "$1" -o %i 2>/dev/null) || return 0; [ -n "$left" ]; }

# Waits until none of the given jobs is queued, for at most $1 s.
wait_gone() {
  local limit_s=$1 t0=$SECONDS
  shift
  local ids
  ids=$(IFS=,; echo "$*")
  while queued "$ids"; do
    [ $((SECONDS - t0)) -lt "$limit_s" ] || fail "jobs $ids still queued after $limit_s s"
    sleep 0.05
  done
}

# JOB's states counted over its records (one per array task), e.g. `3 JobState=COMPLETED`.
job_states() { scontrol -o show job "$1" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c | xargs; }

# A 3-task array and a job that runs after it: the dependent counts the files it sees.
array=$(sbatch --parsable --array=0-2 --output="$out/array_%a.log" \
  --wrap="echo \$SLURM_ARRAY_TASK_ID > $out/task_\$SLURM_ARRAY_TASK_ID")
after=$(sbatch --parsable --dependency="afterany:$array" --output="$out/after.log" \
  --wrap="ls $out/task_* | wc -l > $out/after")
wait_gone 60 "$array" "$after"
for i in 0 1 2; do
  [ "$(cat "$out/task_$i" 2>/dev/null)" = "$i" ] || fail "task $i wrote '$(cat "$out/task_$i" 2>&1)'"
done
[ "$(cat "$out/after" 2>/dev/null)" = 3 ] || fail "the dependent job saw '$(cat "$out/after" 2>&1)' task files, not 3"
[ "$(job_states "$array")" = "3 JobState=COMPLETED" ] || fail "array states: $(job_states "$array")"
[ "$(job_states "$after")" = "1 JobState=COMPLETED" ] || fail "dependent job state: $(job_states "$after")"
echo "slurm_local: array of 3 and its afterany dependent completed"

# scancel of a running task: it and its process end within a few seconds.
sleeper=$(sbatch --parsable --output=/dev/null --wrap="echo \$\$ > $out/sleeper.pid; exec sleep 30")
t0=$SECONDS
until [ "$(squeue -h -j "$sleeper" -o %T)" = RUNNING ] && [ -s "$out/sleeper.pid" ]; do
  [ $((SECONDS - t0)) -lt 20 ] || fail "sleeper job $sleeper not running after 20 s"
  sleep 0.1
done
sleeper_pid=$(cat "$out/sleeper.pid")
kill -0 "$sleeper_pid" || fail "sleeper process $sleeper_pid is not running"
scancel "$sleeper"
t_cancel=$(now_us)
wait_gone 10 "$sleeper"
for ((i = 0; i < 50; i++)); do
  [ -d "/proc/$sleeper_pid" ] || break
  sleep 0.1
done
[ ! -d "/proc/$sleeper_pid" ] || fail "sleeper process $sleeper_pid survived scancel by 5 s"
[ "$(job_states "$sleeper")" = "1 JobState=CANCELLED" ] || fail "sleeper state: $(job_states "$sleeper")"
echo "slurm_local: scancel ended a running task in $(since "$t_cancel" 1) s"

# The per-task overhead a batch bake pays: submit to done of 3 tasks that do nothing.
t_submit=$(now_us)
trivial=$(sbatch --parsable --array=0-2 --output=/dev/null --wrap=true)
wait_gone 60 "$trivial"
took=$(since "$t_submit" 2)
[ "$(job_states "$trivial")" = "3 JobState=COMPLETED" ] || fail "trivial array states: $(job_states "$trivial")"
echo "slurm_local: array of 3 trivial tasks: $took s ($(nproc) CPUs)"
