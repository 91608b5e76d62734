#!/usr/bin/env bash
# slurm.bake_set: `bake set --slurm` on a real one-node Slurm (scripts/slurm-local) against a
# local `bake set` of the same three tiny clips (tests/slurm/fixtures): the slow clip's task is
# cancelled while it runs, the final job then refuses to write set.json, the rerun submits only
# that clip, and the result is byte for byte the local bake. Then a clean Slurm run for timing.
#   set_slurm_test.sh BAKE
# Exits 77 (skipped) when not root.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
bake=$(realpath "$1")
set_file=$here/fixtures/tiny-set.yaml

if [ "$(id -u)" -ne 0 ]; then
  echo "set_slurm: skipped, needs root (slurmd runs the jobs as root)"
  exit 77
fi
fail() { echo "set_slurm: FAIL: $*" >&2; exit 1; }

work=$(mktemp -d /tmp/np-set-slurm.XXXXXX)
cleanup() {
  "$repo/scripts/slurm-local" stop "$work/cluster" || true
  rm -rf "$work"
}
trap cleanup EXIT
line=$("$repo/scripts/slurm-local" start "$work/cluster") || fail "scripts/slurm-local start failed"
eval "$line"

# Waits (at most $1 s) until squeue lists none of the jobs; a failing squeue counts as queued.
wait_gone() {
  local limit_s=$1 t0=$SECONDS ids
  shift
  ids=$(IFS=,; echo "$*")
  while left=$(squeue -h -j "$ids" -o %i 2>/dev/null) && [ -n "$left" ] || ! squeue -h -j "$ids" >/dev/null 2>&1; do
    [ $((SECONDS - t0)) -lt "$limit_s" ] || fail "jobs $ids still queued after $limit_s s"
    sleep 0.1
  done
}
status_of() { "$bake" set --status "$1" | sed -n "s/^$2: \([a-z]*\).*/\1/p"; }

t0=$EPOCHREALTIME
"$bake" set "$set_file" -o "$work/local" -q --threads 1
local_s=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }')

# First run: cancel the slow clip's task once it is baking.
read -r array manifest < <("$bake" set "$set_file" -o "$work/slurm" --slurm -q)
[ -n "$array" ] && [ -n "$manifest" ] || fail "bake set --slurm printed no job ids"
grep -q '^#SBATCH --array=0-2$' "$work/slurm/slurm/clips.sbatch" || fail "the first array is not 0-2"
t_wait=$SECONDS
until [ "$(status_of "$work/slurm" slow)" = running ]; do
  [ $((SECONDS - t_wait)) -lt 60 ] || fail "the slow clip never showed as running: $("$bake" set --status "$work/slurm")"
  [ "$(status_of "$work/slurm" slow)" != complete ] || fail "the slow clip finished before it could be cancelled"
  sleep 0.1
done
scancel "${array}_2"
wait_gone 60 "$array" "$manifest"
status=$("$bake" set --status "$work/slurm")
echo "$status"
[ "$(status_of "$work/slurm" rest)" = complete ] || fail "rest is not complete after the first run"
case $(status_of "$work/slurm" slow) in interrupted|failed) ;; *) fail "slow is not shown as stopped: $status" ;; esac
[ ! -e "$work/slurm/set.json" ] || fail "the manifest job wrote set.json with a clip missing"
grep -q "set.json not written, clips not complete: slow" "$work/slurm/logs/manifest.log" ||
  fail "the manifest job's log does not name the missing clip: $(cat "$work/slurm/logs/manifest.log")"

# The rerun submits only what is missing and completes the set.
read -r array2 manifest2 < <("$bake" set "$set_file" -o "$work/slurm" --slurm -q)
grep -q '^#SBATCH --array=2$' "$work/slurm/slurm/clips.sbatch" || fail "the rerun's array is not just task 2"
wait_gone 120 "$array2" "$manifest2"
[ -s "$work/slurm/set.json" ] || fail "no set.json after the rerun: $(cat "$work/slurm/logs/manifest.log")"

# Byte for byte: every file of the local bake, and nothing else but the run's own records.
(cd "$work/local" && find . -type f ! -name bake-set.json | sort) > "$work/local.files"
(cd "$work/slurm" && find . -type f ! -name bake-set.json ! -path './logs/*' ! -path './slurm/*' | sort) > "$work/slurm.files"
diff "$work/local.files" "$work/slurm.files" || fail "the Slurm bake holds other files than the local one"
while read -r f; do cmp -s "$work/local/$f" "$work/slurm/$f" || fail "$f differs from the local bake"; done < "$work/local.files"
n=$(wc -l < "$work/local.files")
echo "set_slurm: after a cancelled task and a rerun, $n files identical to the local bake"

# A clean Slurm run of the same set, submit to set.json, for the figures.
t0=$EPOCHREALTIME
read -r array3 manifest3 < <("$bake" set "$set_file" -o "$work/clean" --slurm -q)
wait_gone 120 "$array3" "$manifest3"
slurm_s=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }')
[ -s "$work/clean/set.json" ] && cmp -s "$work/clean/set.json" "$work/local/set.json" || fail "the clean run's set.json differs"
echo "set_slurm: 3 clips: local $local_s s (1 thread), Slurm $slurm_s s (submit to set.json, $(nproc) CPUs)"
