#!/usr/bin/env bash
# Batch bakes, local against Slurm: bakes SET with `bake set` here and then with `bake set
# --slurm` on a one-node Slurm (scripts/slurm-local, started and stopped here; needs root),
# each from an empty OUTDIR, and prints CSV. Same bytes either way: the script checks set.json.
# A last row times as many empty tasks (and a job after them) on the same cluster: the
# scheduler's own share of the Slurm row.
#   tests/bench/bench_batch.sh BAKE SET [CPUS_PER_TASK]
# e.g. tests/bench/bench_batch.sh build/release/bake/cli/bake configs/sets/paper-seeds.yaml 1
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bake=$(realpath "${1:?usage: bench_batch.sh BAKE SET [CPUS_PER_TASK]}")
set_file=$(realpath "${2:?usage: bench_batch.sh BAKE SET [CPUS_PER_TASK]}")
cpus=${3:-1}
cores=$(nproc)

work=$(mktemp -d /tmp/np-bench-batch.XXXXXX)
cleanup() {
  "$repo/scripts/slurm-local" stop "$work/cluster" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
seconds() { awk -v a="$1" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }'; }

t0=$EPOCHREALTIME
"$bake" set "$set_file" -o "$work/local" -q --threads "$cores"
local_s=$(seconds "$t0")
clips=$(find "$work/local" -mindepth 2 -maxdepth 2 -name clip.h5 | wc -l)

line=$("$repo/scripts/slurm-local" start "$work/cluster" 2>/dev/null)
eval "$line"
t0=$EPOCHREALTIME
read -r array manifest < <("$bake" set "$set_file" -o "$work/slurm" --slurm -q --cpus-per-task "$cpus")
# A squeue that fails (a busy controller) counts as still queued.
while ! left=$(squeue -h -j "$array,$manifest" -o %i 2>/dev/null) || [ -n "$left" ]; do sleep 0.1; done
slurm_s=$(seconds "$t0")
cmp "$work/local/set.json" "$work/slurm/set.json" || { ls "$work/slurm"; cat "$work/slurm/logs/manifest.log"; exit 1; }

# The scheduler's own cost: as many tasks that do nothing, and a job after them, as the set had.
t0=$EPOCHREALTIME
empty=$(sbatch --parsable --array=0-$((clips - 1)) --cpus-per-task="$cpus" --output=/dev/null --wrap=true)
after=$(sbatch --parsable --dependency="afterany:$empty" --output=/dev/null --wrap=true)
while ! left=$(squeue -h -j "$empty,$after" -o %i 2>/dev/null) || [ -n "$left" ]; do sleep 0.1; done
empty_s=$(seconds "$t0")

echo "set,clips,mode,cores,cpus_per_task,wall_s,s_per_clip"
name=$(basename "$set_file" .yaml)
awk -v n="$clips" -v s="$local_s" -v name="$name" -v c="$cores" 'BEGIN { printf "%s,%d,local,%d,,%s,%.3f\n", name, n, c, s, s / n }'
awk -v n="$clips" -v s="$slurm_s" -v name="$name" -v c="$cores" -v k="$cpus" 'BEGIN { printf "%s,%d,slurm,%d,%d,%s,%.3f\n", name, n, c, k, s, s / n }'
awk -v n="$clips" -v s="$empty_s" -v name="$name" -v c="$cores" -v k="$cpus" 'BEGIN { printf "%s,%d,slurm-empty-tasks,%d,%d,%s,%.3f\n", name, n, c, k, s, s / n }'
