#!/usr/bin/env bash
# Runs every cargo-fuzz target of fuzz/ for a bounded time (default 300 s each), starting from the
# committed seeds (fuzz/seeds/<target>) plus whatever corpus earlier runs left in fuzz/corpus/.
# Crashes land in fuzz/artifacts/<target>/; turn each into a regression case in
# tests/fuzz_regressions/ (see docs/robustness.md).
#
#   tools/fuzz.sh            # all targets, 300 s each
#   tools/fuzz.sh 60 scene   # one target, 60 s
#
# Needs cargo-fuzz (`cargo install cargo-fuzz`) and a nightly toolchain; on a stable-only machine
# RUSTC_BOOTSTRAP=1 lets the stable compiler take cargo-fuzz's -Z flags.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-300}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
    targets=(scene csv_commands packing_file lammps_dump)
fi
if rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
    fuzz=(cargo +nightly fuzz)
else
    export RUSTC_BOOTSTRAP=1
    fuzz=(cargo fuzz)
fi
if ! "${fuzz[@]}" --help > /dev/null 2>&1; then
    echo "tools/fuzz.sh: cargo-fuzz is not installed (cargo install cargo-fuzz)" >&2
    exit 1
fi
for t in "${targets[@]}"; do
    mkdir -p "fuzz/corpus/$t"
    cp -n fuzz/seeds/"$t"/* "fuzz/corpus/$t/" 2>/dev/null || true
    echo "== $t: ${seconds} s"
    "${fuzz[@]}" run -O "$t" "fuzz/corpus/$t" -- \
        -max_total_time="$seconds" -timeout=60 -rss_limit_mb=4096 -print_final_stats=1 2>&1 |
        grep -E '^(#[0-9]+ +DONE|Done|stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==|SUMMARY|thread .* panicked|artifact_prefix|Test unit written)' || true
done
