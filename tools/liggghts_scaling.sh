#!/usr/bin/env bash
# The scaling figures of docs/liggghts.md: `cohesion dem run` at np 1 and 2 for 10^4 and 10^5
# spheres, and LIGGGHTS' frictionless packing beside `cohesion pack` at the same N. Full runs
# where the machine allows (10^4), the first LIMIT seconds of a run otherwise (10^5: the time
# to reach the same step on both rank counts is compared). Needs liggghts and mpirun on PATH.
# Usage: tools/liggghts_scaling.sh [LIMIT_SECONDS]   (default 600; about 40 minutes in all)
set -euo pipefail
cd "$(dirname "$0")/.."
limit=${1:-600}
cargo build --release -p cohesion-cli
c=$PWD/target/release/cohesion
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
out=docs/data/liggghts_scaling.csv
echo "scene,n,np,run,steps,wall_time_s,particle_steps_per_s,packing_fraction,mean_coordination,pressure_pa" > "$out.tmp"

# One run: scene n np full|partial. A partial run is stopped by SIGINT after $limit s; its
# steps and time are those of its last progress line.
run() {
  local scene=$1 n=$2 np=$3 kind=$4 d="$scratch/$(basename "$1" .toml)_$2_$3"
  $c dem deck "examples/$scene" --n "$n" --output "$d" 2> /dev/null
  if [ "$kind" = full ]; then
    $c dem run "$d" --np "$np" --format json > "$d/report.json" 2> "$d/progress.txt"
    python3 - "$scene" "$n" "$np" "$d/report.json" >> "$out.tmp" <<'PY'
import json, sys
scene, n, np, path = sys.argv[1:]
r = json.load(open(path))
print(f"{scene},{n},{np},full,{r['steps']},{r['wall_time_s']:.1f},{r['particle_steps_per_s']:.4e},"
      f"{r['packing_fraction']:.5f},{r['mean_coordination']:.4f},{r['engine_pressure_pa']:.4e}")
PY
  else
    timeout -s INT "$limit" $c dem run "$d" --np "$np" > /dev/null 2> "$d/progress.txt" || true
    python3 - "$scene" "$n" "$np" "$d/progress.txt" >> "$out.tmp" <<'PY'
import re, sys
scene, n, np, path = sys.argv[1:]
rows = [m for m in (re.match(r"cohesion:\s+(\d+) s\s+step\s+(\d+)\s+packing fraction (\S+)\s+pressure (\S+) Pa", l)
        for l in open(path)) if m]
t, step, phi, p = rows[-1].groups()
print(f"{scene},{n},{np},first {t} s,{step},{t},{int(n) * int(step) / float(t):.4e},{phi},,{p}")
PY
  fi
}

run oiled_glass_beads.toml 10000 1 full
run oiled_glass_beads.toml 10000 2 full
run frictionless_glass_beads.toml 10000 2 full
run oiled_glass_beads.toml 100000 1 partial
run oiled_glass_beads.toml 100000 2 partial

# cohesion pack at the same N: frictionless jammed spheres (FIRE), at its default pressure (at
# jamming) and at the mean overlap of LIGGGHTS' 2 kPa packing (delta/d about 1.2e-3; pack's
# pressure is about 1/0.8 of its mean relative overlap).
for p in 1e-4 1.5e-3; do
  start=$(date +%s.%N)
  $c pack --n 10000 --diameter 50e-6 --seed 1 --pressure "$p" --output "$scratch/pack_$p.txt" 2> /dev/null
  end=$(date +%s.%N)
  $c contacts "$scratch/pack_$p.txt" --format json > "$scratch/pack_$p.json"
  python3 - "$scratch/pack_$p.json" "$start" "$end" "$p" "$(nproc)" >> "$out.tmp" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t = float(sys.argv[3]) - float(sys.argv[2])
print(f"cohesion pack --pressure {sys.argv[4]} (threads {sys.argv[5]}),10000,,full,,{t:.1f},,{r['packing_fraction']:.5f},{r['mean_coordination']:.4f},")
PY
done
mv "$out.tmp" "$out"
cat "$out"
