"""tools/fit_backbone_mixing.py refits the committed simulations to the constants of the Rust
mixture model, and its model is the Rust one."""

import json
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import fit_backbone_mixing  # noqa: E402


def rust_constants():
    text = (ROOT / "crates/packing/src/mixture/rattlers.rs").read_text()
    value = lambda name: float(re.search(r"pub const " + name + r": f64 = ([0-9.]+);", text).group(1))
    return tuple(value(n) for n in (
        "CROSS_CONTACT", "BACKBONE_STEEPNESS", "BACKBONE_HALF_COORDINATION", "VOID_CAPACITY"))


def test_the_fit_gives_the_committed_constants():
    sims = json.loads((ROOT / "docs/data/mixture_simulations.json").read_text())
    assert fit_backbone_mixing.fit(sims) == rust_constants()


def test_the_python_model_predicts_the_report_s_rattlers():
    # docs/mixture_vs_simulation.md (written by the Rust code) gives per mixture, in file order,
    # each class's rattler fraction "sim (predicted)" to 3 decimals.
    sims = json.loads((ROOT / "docs/data/mixture_simulations.json").read_text())
    rows = [line for line in (ROOT / "docs/mixture_vs_simulation.md").read_text().splitlines()
            if line.startswith(("| 1:", "| 0."))]
    assert len(rows) == len(sims)
    for sim, row in zip(sims, rows):
        cell = [c.strip() for c in row.split("|")[1:-1]][7]
        predicted = [float(p) for p in re.findall(r"\(([0-9.]+)\)", cell)]
        b, _ = fit_backbone_mixing.predict(
            sim["classes"], fit_backbone_mixing.BACKBONE_COORDINATION, *rust_constants())
        assert len(predicted) == len(b), row
        for p, bi in zip(predicted, b):
            assert abs((1 - bi) - p) <= 5.1e-4, row
