#!/usr/bin/env bash
# Frictional packings of binary mixtures in LIGGGHTS (`cohesion dem deck` + `dem run`): the
# contact fractions of their load-bearing contacts (the backbone: the 4-core of the overlapping
# contacts without friction, the 2-core with it, as `dem run` reports it) against the mixture
# model at the measured mean coordination, and the fines' rattler fractions: where the
# frictionless-calibrated model holds for friction 0.3 and 0.5, and where it stops
# (docs/packing.md, "Frictional packings"). Dry glass, 50 um coarse class, 4000 spheres,
# 10 kPa, np 2; about 25 minutes on 2 cores. Needs liggghts and mpirun on PATH.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -p cohesion-cli
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# A copy: a rebuild during the run does not pull the binary from under it.
cp target/release/cohesion "$scratch/cohesion"
c=$scratch/cohesion
out=docs/data/frictional_mixtures.csv
rows="$scratch/rows.jsonl"
for mu in 0 0.3 0.5; do
  for case in "2 0.25" "2 0.5" "2 0.75" "3 0.25" "3 0.5"; do
    set -- $case
    ratio=$1 fines=$2
    small=$(python3 -c "print(50e-6 / $ratio)")
    d="$scratch/r${ratio}_f${fines}_mu${mu}"
    mkdir -p "$d"
    cat > "$d/scene.toml" <<TOML
[particles]
density_kg_m3 = 2500
[[particles.classes]]
diameter_m = $small
mass_fraction = $fines
[[particles.classes]]
diameter_m = 50e-6
mass_fraction = $(python3 -c "print(1 - $fines)")
[packing]
shear_layers = 3.3
[stress]
yield_locus_angle_deg = 30
[dem]
friction = $mu
pressure_pa = 10000
TOML
    $c dem deck "$d/scene.toml" --n 4000 --output "$d/run" 2> /dev/null
    if ! $c dem run "$d/run" --np 2 --format json > "$d/report.json" 2> "$d/progress.txt"; then
      cat "$d/progress.txt" >&2
      exit 1
    fi
    z=$(python3 -c "import json; print(json.load(open('$d/report.json'))['mean_coordination'])")
    $c mixture --class "$small:$fines" --class "50e-6:$(python3 -c "print(1 - $fines)")" \
      --coordination "$z" --format json > "$d/model.json"
    python3 - "$ratio" "$fines" "$mu" "$d/report.json" "$d/model.json" >> "$rows" <<'PY'
import json, sys
ratio, fines, mu, rep, mod = sys.argv[1:]
r, m = json.load(open(rep)), json.load(open(mod))
c = r["contacts"]
print(json.dumps({"ratio": float(ratio), "fines": float(fines), "friction": float(mu),
    "packing_fraction": r["packing_fraction"], "mean_coordination": r["mean_coordination"],
    "min_contacts": c["backbone_min_contacts"], "backbone_coordination": c["backbone_coordination"],
    "fines_rattlers_sim": 1 - c["backbone_fractions"][0], "fines_rattlers_model": m["rattler_fractions"][0],
    "counts": [k["count"] for k in c["classes"]],
    "all": c["contact_fractions"], "sim": c["backbone_contact_fractions"], "model": m["contact_fractions"],
    "pressure_pa": r["engine_pressure_pa"], "steps": r["steps"], "seconds": r["wall_time_s"]}))
PY
  done
done
python3 - "$rows" > "$out" <<'PY'
import csv, json, sys
w = csv.writer(sys.stdout, lineterminator="\n")
w.writerow(["size_ratio", "fines_mass_fraction", "friction", "packing_fraction", "mean_coordination",
            "backbone_min_contacts", "backbone_coordination", "fines_rattlers_sim", "fines_rattlers_model",
            "coarse_spheres", "f00_all", "f01_all", "f11_all", "f00_sim", "f01_sim", "f11_sim",
            "f00_model", "f01_model", "f11_model", "max_abs_df", "pressure_pa", "steps", "wall_time_s"])
for line in open(sys.argv[1]):
    r = json.loads(line)
    a, s, m = r["all"], r["sim"], r["model"]
    keys = ["0-0", "0-1", "1-1"]
    df = max(abs(s.get(k, 0.0) - m.get(k, 0.0)) for k in keys)
    w.writerow([r["ratio"], r["fines"], r["friction"], f"{r['packing_fraction']:.4f}", f"{r['mean_coordination']:.3f}",
                r["min_contacts"], f"{r['backbone_coordination']:.3f}", f"{r['fines_rattlers_sim']:.3f}",
                f"{r['fines_rattlers_model']:.3f}", r["counts"][1],
                *[f"{a.get(k, 0.0):.4f}" for k in keys], *[f"{s.get(k, 0.0):.4f}" for k in keys],
                *[f"{m.get(k, 0.0):.4f}" for k in keys],
                f"{df:.4f}", f"{r['pressure_pa']:.4e}", r["steps"], f"{r['seconds']:.1f}"])
PY
cat "$out"
