#!/usr/bin/env bash
# One shard of a cohesion sweep per Slurm array task:
#   sbatch --array=1-8 examples/cluster/sweep_array.slurm      (8 = SHARDS in sweep.conf)
# then, when every task has ended:
#   examples/cluster/merge.sh                                  (the unsharded bytes, in grid order)
# A task that was cut off rerun with the same array index resumes from its .partial file.
#SBATCH --job-name=cohesion-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Slurm copies the script; SLURM_SUBMIT_DIR is where sbatch ran (the repository root).
root=${SLURM_SUBMIT_DIR:-$(cd "$here/../.." && pwd)}
cd "$root"
# shellcheck source=sweep.conf
source "${SWEEP_CONF:-examples/cluster/sweep.conf}"
cohesion=${COHESION:-cohesion}
k=${SLURM_ARRAY_TASK_ID:?run as a Slurm array task (sbatch --array=1-$SHARDS), or set SLURM_ARRAY_TASK_ID}
if (( k < 1 || k > SHARDS )); then
  echo "SLURM_ARRAY_TASK_ID = $k is outside 1..$SHARDS (SHARDS in sweep.conf)" >&2
  exit 2
fi
mkdir -p "$OUT"
args=()
for v in "${VARY[@]}"; do args+=(--vary "$v"); done
threads=${SLURM_CPUS_PER_TASK:-1}
resume=()
[[ -e "$OUT/shard_$k.csv.partial" ]] && resume=(--resume)
"$cohesion" sweep "$SCENE" "${args[@]}" --shard "$k/$SHARDS" --threads "$threads" \
  --format csv --output "$OUT/shard_$k.csv" "${resume[@]}"
