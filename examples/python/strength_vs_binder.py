"""f_c of oiled glass beads against binder content, from Python.

Runs headless: prints a table, and draws f_c against the square root of the binder mass
fraction when matplotlib is installed (the capillary term of PERC grows about as sqrt(C) while
the bridges are small). Run from the repository root:

    pip install ./crates/python
    python examples/python/strength_vs_binder.py
"""

from pathlib import Path

import numpy as np

import cohesion

HERE = Path(__file__).resolve().parent
scene = cohesion.Scene.from_toml(HERE.parent / "oiled_glass_beads.toml")

# The scene's own report: f_c, its terms and the models the planner chose.
report = cohesion.strength(scene)
print(f"f_c = {report['fc_pa']:.4e} Pa with {scene.to_dict()['binder']['mass_fraction']:.3%} binder")
for model in report["models_used"]:
    print(f"  - {model}")

# A sweep over the binder mass fraction, in grid order (the same rows as `cohesion sweep`).
binder = np.geomspace(1e-3, 5e-2, 12)
rows = cohesion.sweep(scene, {"binder.mass_fraction": binder})
print(f"\n{'binder':>8} {'f_c (Pa)':>11} {'capillary':>11} {'friction':>11}")
for c, fc, cap, fr in zip(binder, rows["fc_pa"], rows["capillary_pa"], rows["friction_pa"]):
    print(f"{c:8.4f} {fc:11.4e} {cap:11.4e} {fr:11.4e}")

# The capillary term against sqrt(C): its slope on log axes (1 for f ~ sqrt(C)).
slope = np.polyfit(np.log(np.sqrt(binder)), np.log(rows["capillary_pa"]), 1)[0]
print(f"\nlog-log slope of the capillary term against sqrt(C): {slope:.2f}")

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("(matplotlib not installed: no plot)")
else:
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(np.sqrt(binder), rows["fc_pa"], "o-", label="f_c")
    ax.plot(np.sqrt(binder), rows["capillary_pa"], "s--", label="capillary term")
    ax.set_xlabel("sqrt(binder mass fraction)")
    ax.set_ylabel("unconfined yield strength (Pa)")
    ax.set_title("oiled glass beads: f_c against sqrt(C)")
    ax.legend()
    fig.tight_layout()
    out = Path("strength_vs_binder.png")
    fig.savefig(out, dpi=120)
    print(f"plot written to {out}")
