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


def test_the_python_cpm_is_the_rust_one_on_every_simulated_mixture():
    # docs/mixture_vs_simulation.md (written by the Rust code) gives, per mixture in file order,
    # phi by de Larrard's CPM and by cpm-jammed to 4 decimals: the Python model must agree.
    sims = json.loads((ROOT / "docs/data/mixture_simulations.json").read_text())
    # A mixture's row starts with its label: "1:r at x % fines" or "d:x% + ..." (d < 1).
    rows = [line for line in (ROOT / "docs/mixture_vs_simulation.md").read_text().splitlines()
            if line.startswith(("| 1:", "| 0."))]
    assert len(rows) == len(sims)
    jammed = (9.0,) + rust_constants()
    for sim, row in zip(sims, rows):
        cells = [c.strip() for c in row.split("|")[1:-1]]
        classic, refit = float(cells[3]), float(cells[5].split()[0])
        assert abs(fit_jammed_cpm.cpm(sim["classes"], 9.0, 1.02, 0.5, 1.5) - classic) <= 5.1e-5, row
        assert abs(fit_jammed_cpm.cpm(sim["classes"], *jammed) - refit) <= 5.1e-5, row
