#!/usr/bin/env bash
# Regenerates the plots and tables of docs/tutorial.md and docs/shear_test.md with the tool itself.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -p cohesion-cli
c=target/release/cohesion
mkdir -p docs/img docs/data
# f_c against binder content (seed Figure 5-2): basic PERC is exactly ∝ C^1/2.
basic=$(mktemp --suffix=.toml)
trap 'rm -f "$basic"' EXIT
{ cat examples/oiled_glass_beads.toml; printf '\n[model]\nstrength = "perc"\n'; } > "$basic"
$c sweep "$basic" --vary binder.mass_fraction=0.001:0.05:25:log --plot docs/img/fc_vs_c_basic.svg --plot-log-y --output docs/data/fc_vs_c_basic.csv
$c sweep examples/oiled_glass_beads.toml --vary binder.mass_fraction=0.001:0.05:25:log --plot docs/img/fc_vs_c_extended.svg --plot-log-y --output docs/data/fc_vs_c_extended.csv
# f_c against particle size (seed Figure 5-3): ∝ 1/D.
$c sweep examples/oiled_glass_beads.toml --vary particles.diameter_m=10e-6:200e-6:25:log --plot docs/img/fc_vs_d.svg --plot-log-y --output docs/data/fc_vs_d.csv
# The bimodal 45 + 130 µm mixture against fines content: contact-resolved (default) and the
# seed's weighted form.
$c sweep examples/bimodal_glass_beads.toml --vary particles.fines_mass_fraction=0:1:21 --plot docs/img/fc_vs_fines.svg --output docs/data/fc_vs_fines.csv
weighted=$(mktemp --suffix=.toml)
trap 'rm -f "$basic" "$weighted"' EXIT
{ cat examples/bimodal_glass_beads.toml; printf '\n[model]\nstrength = "perc-weighted"\n'; } > "$weighted"
$c sweep "$weighted" --vary particles.fines_mass_fraction=0:1:21 --plot docs/img/fc_vs_fines_weighted.svg --output docs/data/fc_vs_fines_weighted.csv
# Shear-cell analysis of the example data.
$c shear-test examples/shear_test_glass_beads.csv --plot docs/img/shear_test_loci.svg --plot-flow-function docs/img/shear_test_flow_function.svg > docs/data/shear_test.txt
