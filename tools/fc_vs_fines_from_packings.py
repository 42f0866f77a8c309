#!/usr/bin/env python3
"""f_c of the seed's bimodal mixture (45 + 130 um glass beads, 1 wt% oil) against fines content,
with the packing statistics measured in simulated packings instead of the packing models.

For each fines mass fraction: `cohesion pack --scene` (frictionless, jammed), then
`cohesion strength` on a copy of examples/bimodal_glass_beads.toml without packing fraction and
coordination that names the packing as `packing.contacts_file`, next to the same scene with the
packing from the composition (de Larrard's CPM, Rumpf's coordination) and with the example's
fixed packing (phi = 0.64, Z = 6). Writes docs/data/fc_vs_fines_packed.csv and prints a Markdown
table (pasted into docs/tutorial.md).

Usage: cargo build --release -p cohesion-cli && python3 tools/fc_vs_fines_from_packings.py [N]
"""
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "cohesion")
EXAMPLE = os.path.join(ROOT, "examples", "bimodal_glass_beads.toml")
N = int(sys.argv[1]) if len(sys.argv) > 1 else 4000
FINES = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]


def run(args):
    out = subprocess.run([BIN] + args, check=True, capture_output=True, text=True)
    return out.stdout


def scene_text(fines, contacts_file=None, fixed_packing=True):
    lines = []
    for line in open(EXAMPLE, encoding="utf-8").read().splitlines():
        if not fixed_packing and (line.startswith("packing_fraction") or line.startswith("coordination")):
            continue
        lines.append(line)
    text = "\n".join(lines) + "\n"
    # The two class mass fractions (fines first), then the packing file.
    text = text.replace("mass_fraction = 0.6\n", "mass_fraction = FINES\n", 1)
    text = text.replace("mass_fraction = 0.4\n", "mass_fraction = COARSE\n", 1)
    text = text.replace("FINES", f"{fines}").replace("COARSE", f"{1 - fines:.12g}")
    if contacts_file:
        text = text.replace("[packing]\n", f'[packing]\ncontacts_file = "{contacts_file}"\n', 1)
    return text


def strength(path):
    r = json.loads(run(["strength", path, "--format", "json"]))
    used = r["models_used"]
    phi = r["details"]["packing_fraction"]
    z = r["details"]["coordination"]
    return r["fc_pa"], phi, z, used


def main():
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for x in FINES:
            fixed = os.path.join(tmp, f"fixed{x}.toml")
            with open(fixed, "w", encoding="utf-8") as f:
                f.write(scene_text(x))
            cpm = os.path.join(tmp, f"cpm{x}.toml")
            with open(cpm, "w", encoding="utf-8") as f:
                f.write(scene_text(x, fixed_packing=False))
            packing = os.path.join(tmp, f"packing{x}.txt")
            run(["pack", "--scene", cpm, "--n", str(N), "--seed", "1", "--output", packing])
            packed = os.path.join(tmp, f"packed{x}.toml")
            with open(packed, "w", encoding="utf-8") as f:
                f.write(scene_text(x, contacts_file=os.path.basename(packing), fixed_packing=False))
            row = (x, strength(fixed), strength(cpm), strength(packed))
            rows.append(row)
            print(f"fines {x}: f_c packed {row[3][0]:.4g} Pa (phi {row[3][1]:.4f}, Z {row[3][2]:.3f})", file=sys.stderr)
    csv = os.path.join(ROOT, "docs", "data", "fc_vs_fines_packed.csv")
    with open(csv, "w", encoding="utf-8") as f:
        f.write("fines_mass_fraction,fc_fixed_pa,fc_cpm_rumpf_pa,phi_cpm,z_rumpf,fc_packed_pa,phi_packed,z_packed\n")
        for x, a, b, c in rows:
            f.write(f"{x},{a[0]:.6e},{b[0]:.6e},{b[1]:.4f},{b[2]:.3f},{c[0]:.6e},{c[1]:.4f},{c[2]:.3f}\n")
    print(f"| fines wt% | f_c, φ = 0.64 and Z = 6 (kPa) | f_c, CPM φ + Rumpf Z (kPa) | φ, Z | f_c, packed (kPa) | φ, Z packed |")
    print("|---:|---:|---:|---:|---:|---:|")
    for x, a, b, c in rows:
        print(f"| {100 * x:.0f} | {a[0] / 1e3:.1f} | {b[0] / 1e3:.1f} | {b[1]:.3f}, {b[2]:.2f} | {c[0] / 1e3:.1f} | {c[1]:.3f}, {c[2]:.2f} |")
    best = max(rows, key=lambda r: r[3][0])
    print(f"\nPacked maximum: {best[3][0] / 1e3:.1f} kPa at {100 * best[0]:.0f} % fines (N = {N}, seed 1).")


if __name__ == "__main__":
    main()
