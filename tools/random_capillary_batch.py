#!/usr/bin/env python3
"""A seeded random batch of capillary bridges for `cohesion force capillary --input`.

The batch behind the speed and accuracy figures of docs/forces.md ("Speed"): R1 = 10 um; a
quarter of the rows sphere-plane, a quarter equal spheres, half R2/R1 log-uniform in [1, 10];
V/R1^3 log-uniform in [1e-8, 1e-2]; theta uniform in [0, 80] deg; the gap uniform between
contact and Lian's rupture estimate (1 + theta/2) V^(1/3) (rows beyond the exact rupture are
ruptured bridges, as in a DEM contact list).

    python3 tools/random_capillary_batch.py ROWS SEED > batch.csv
"""
import csv
import math
import sys

import numpy as np


def main() -> None:
    rows = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    rng = np.random.default_rng(seed)
    r1 = 10e-6
    kind = rng.integers(0, 4, rows)
    ratio = 10.0 ** rng.uniform(0.0, 1.0, rows)
    volume = r1**3 * 10.0 ** rng.uniform(-8.0, -2.0, rows)
    theta = rng.uniform(0.0, 80.0, rows)
    frac = rng.uniform(0.0, 1.0, rows)
    kind, ratio, volume, theta, frac = (a.tolist() for a in (kind, ratio, volume, theta, frac))
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["geometry", "r1_m", "r2_m", "volume_m3", "contact_angle_deg",
                  "surface_tension_n_m", "separation_m"])
    for k in range(rows):
        lian = (1.0 + 0.5 * math.radians(theta[k])) * volume[k] ** (1.0 / 3.0)
        if kind[k] == 0:
            geometry, r2 = "sphere-plane", ""
        else:
            geometry = "sphere-sphere"
            r2 = repr(r1) if kind[k] == 1 else repr(r1 * ratio[k])
        out.writerow([geometry, repr(r1), r2, repr(volume[k]), repr(theta[k]), "0.072",
                      repr(frac[k] * lian)])


if __name__ == "__main__":
    main()
