"""tools/fit_jammed_cpm.py refits the committed simulations to the constants the Rust code uses."""

import json
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import fit_jammed_cpm  # noqa: E402


def rust_constants():
    text = (ROOT / "crates/packing/src/packing_fraction/cpm.rs").read_text()
    block = text[text.index("pub const JAMMED_FRICTIONLESS: CpmParameters"):]
    value = lambda name: float(re.search(name + r": ([0-9.]+),", block).group(1))
    return tuple(value(n) for n in (
        "loosening_inner_exponent", "loosening_outer_exponent", "wall_exponent"))


def test_the_fit_gives_the_committed_constants():
    sims = json.loads((ROOT / "docs/data/mixture_simulations.json").read_text())
    assert fit_jammed_cpm.fit(sims) == rust_constants()


def test_the_python_cpm_is_the_rust_one_at_de_larrards_constants():
    # docs/mixture_vs_simulation.md's CPM column, 1:5 at 25 % fines: 0.7331.
    phi = fit_jammed_cpm.cpm([(20e-6, 0.25), (100e-6, 0.75)], 9.0, 1.02, 0.5, 1.5)
    assert abs(phi - 0.7331) < 5e-5
