#!/usr/bin/env python3
"""Fit the compressible packing model (CPM) to frictionless jammed packings.

Reads the simulations of `cohesion mixture --accuracy` (docs/data/mixture_simulations.json by
default), keeps de Larrard's compaction index K = 9 (the packing process) and fits the three
exponents of the interaction functions (the geometry of unlike spheres): p, q of the loosening
a = (1 - (1 - d_fine/d_coarse)^p)^q and s of the wall effect b = 1 - (1 - d_fine/d_coarse)^s, by
least squares in the packing fraction over the fit set. Prints the constants with the error on
the fit set and on the held-out set.

K is not fitted: the least squares is flat along it. With the exponents refitted at each, the
loss at K = 9, 20, 50 and 1000 differs by at most 13 % (at de Larrard's K = 4.1 for poured
grains it doubles), so a fitted K would say nothing.

Fit set: the binary mixtures at 10, 40, 60 and 90 % fines (every size ratio) and the three-class
mixture of equal mass fractions. Held out: the binary mixtures at 25, 50 and 75 % fines and the
other three-class mixtures.

Usage: python3 tools/fit_jammed_cpm.py [SIMULATIONS.json]   (needs numpy and scipy)
"""

import json
import math
import sys

import numpy as np
from scipy.optimize import brentq, minimize

MONOSIZE = 0.64
FIT_FINES = (0.1, 0.4, 0.6, 0.9)
COMPACTION_INDEX = 9.0
# Nelder-Mead from de Larrard's exponents: the fit is deterministic.
START = (1.02, 0.5, 1.5)


def cpm(classes, k, p, q, s, phi0=MONOSIZE):
    """The CPM packing fraction, as crates/packing/src/packing_fraction/cpm.rs computes it."""
    total = sum(x for _, x in classes)
    c = sorted(((d, x / total) for d, x in classes), key=lambda t: -t[0])
    d = [t[0] for t in c]
    y = [t[1] for t in c]
    beta = phi0 * (1 + k) / k
    gamma = []
    for i in range(len(c)):
        acc = 0.0
        for j in range(len(c)):
            if j == i or y[j] == 0:
                continue
            if j < i:
                b = 1 - max(1 - d[i] / d[j], 0.0) ** s
                acc += (1 - beta + b * beta * (1 - 1 / beta)) * y[j]
            else:
                a = (1 - max(1 - d[j] / d[i], 0.0) ** p) ** q
                acc += (1 - a) * y[j]
        gamma.append(beta / (1 - acc))
    g_min = min(gamma)

    def f(phi):
        return sum((y[i] / beta) / (1 / phi - 1 / gamma[i]) for i in range(len(c)) if y[i] > 0) - k

    return brentq(f, 1e-12, g_min * (1 - 1e-14), xtol=1e-15)


def is_fit(sim):
    classes = sim["classes"]
    if len(classes) == 2:
        return any(abs(classes[0][1] - x) < 1e-9 for x in FIT_FINES)
    return all(abs(x - 1 / 3) < 1e-9 for _, x in classes)


def label(sim):
    c = sim["classes"]
    if len(c) == 2:
        return f"1:{c[1][0] / c[0][0]:g} at {100 * c[0][1]:g} % fines"
    return " + ".join(f"{d / c[-1][0]:g}:{100 * x:.0f}%" for d, x in c)


def fit(sims):
    """The fitted exponents (p, q, s) at K = COMPACTION_INDEX, each rounded to 4 decimals."""
    fit_set = [s for s in sims if is_fit(s)]

    def loss(v):
        if min(v) <= 0.05:
            return 1e3
        return sum((cpm(s["classes"], COMPACTION_INDEX, *v) - s["packing_fraction"]) ** 2
                   for s in fit_set)

    res = minimize(loss, START, method="Nelder-Mead",
                   options={"maxiter": 20000, "xatol": 1e-9, "fatol": 1e-16})
    return tuple(round(v, 4) for v in res.x)


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "docs/data/mixture_simulations.json"
    with open(path) as fh:
        sims = json.load(fh)
    p, q, s = fit(sims)
    print(f"K = {COMPACTION_INDEX} (kept), p = {p:.4f}, q = {q:.4f}, s = {s:.4f}")
    params = (COMPACTION_INDEX, p, q, s)
    for name, group in (("fit", [x for x in sims if is_fit(x)]),
                        ("held out", [x for x in sims if not is_fit(x)])):
        err = [(cpm(x["classes"], *params) - x["packing_fraction"], label(x)) for x in group]
        worst = max(err, key=lambda e: abs(e[0]))
        rms = math.sqrt(np.mean([e[0] ** 2 for e in err]))
        print(f"{name}: {len(err)} mixtures, rms {rms:.4f}, largest {worst[0]:+.4f} at {worst[1]}")


if __name__ == "__main__":
    main()
