#!/usr/bin/env bash
# The cross-engine table of docs/liggghts.md: LIGGGHTS' easo/capillary/viscous pull-off curve
# against `--model soulie` (the law it implements) and the exact Young-Laplace solution, over
# V/R^3, contact angle and radius ratio. Needs liggghts on PATH (docs/liggghts.md).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -p cohesion-cli
c=$PWD/target/release/cohesion
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
out=docs/data/liggghts_pair.csv
echo "r1_m,r2_m,volume_ratio,contact_angle_deg,rows,rows_bridged_in_one_only,max_liggghts_vs_soulie,liggghts_last_bridged_gap_m,lian_rupture_m,median_soulie_vs_exact,max_soulie_vs_exact" > "$out.tmp"
r1=25e-6
for ratio in 1 2 4; do
  r2=$(awk -v r="$r1" -v k="$ratio" 'BEGIN { printf "%.6e", r * k }')
  for vr in 1e-4 1e-3 1e-2; do
    # V/R^3 on the larger radius, as the fit is written.
    v=$(awk -v r="$r2" -v x="$vr" 'BEGIN { printf "%.6e", x * r * r * r }')
    for theta in 0 20 40; do
      d="$scratch/p_${ratio}_${vr}_${theta}"
      line=$($c dem pair --r1-m "$r1" --r2-m "$r2" --volume-m3 "$v" --contact-angle-deg "$theta" \
        --surface-tension-n-m 0.072 --points 200 --output "$d" --run)
      lian=$(echo "$line" | sed -E 's/.*Lian.s rupture distance ([0-9.e+-]+) m.*/\1/')
      awk -F, -v r1="$r1" -v r2="$r2" -v vr="$vr" -v th="$theta" -v lian="$lian" -v sorted="$d/errors.txt" '
        NR > 1 {
          n++
          if ($2 != 0 && $3 != 0) { x = $4 + 0; if (x > m) m = x }
          if (($2 == 0) != ($3 == 0)) one++
          if ($2 != 0 && $1 > last) last = $1
          if ($6 != "" && $5 > 0 && $3 > 0) print $6 > sorted
        }
        END { printf "%s,%s,%s,%s,%d,%d,%.2e,%.6e,%s", r1, r2, vr, th, n, one, m, last, lian }' \
        "$d/pair_vs_cohesion.csv" >> "$out.tmp"
      sort -g "$d/errors.txt" | awk '{ a[NR] = $1 } END { printf ",%.3e,%.3e\n", a[int((NR + 1) / 2)], a[NR] }' >> "$out.tmp"
    done
  done
done
mv "$out.tmp" "$out"
# The plot of one case: equal spheres, V/R^3 = 1e-2, 40 degrees.
$c dem pair --r1-m 25e-6 --r2-m 25e-6 --volume-m3 1.5625e-16 --contact-angle-deg 40 \
  --surface-tension-n-m 0.072 --output "$scratch/plot" --run --plot docs/img/liggghts_pair.svg > /dev/null
cat "$out"
