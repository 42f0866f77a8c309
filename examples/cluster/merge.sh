#!/usr/bin/env bash
# Joins the shards of sweep_array.slurm into grid order: the bytes the unsharded sweep writes.
# `cohesion merge` refuses shards of different sweeps, one missing or given twice.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cd "${SLURM_SUBMIT_DIR:-$(cd "$here/../.." && pwd)}"
# shellcheck source=sweep.conf
source "${SWEEP_CONF:-examples/cluster/sweep.conf}"
cohesion=${COHESION:-cohesion}
shards=()
for k in $(seq 1 "$SHARDS"); do shards+=("$OUT/shard_$k.csv"); done
"$cohesion" merge "${shards[@]}" --output "$OUT/sweep.csv" "$@"
echo "merged $SHARDS shards into $OUT/sweep.csv"
