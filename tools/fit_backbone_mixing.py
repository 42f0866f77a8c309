#!/usr/bin/env python3
"""Fit the backbone mixing model (`--model shell-area-rattlers`) to frictionless jammed packings.

Reads the simulations of `cohesion mixture --accuracy` (docs/data/mixture_simulations.json by
default) and fits the model's four constants: the cross-contact factor c of the pair weight
w_ij = (d_i + d_j)^2 (1 + c (rho_ij - 1)), the steepness a and half point Z_half of the
coordination law 1 / (1 + exp(-a (Z_i - Z_half))), and the void capacity kappa of the filling
law g_i (below), by least squares in the backbone contact fractions f_ij and the backbone
fractions b_i over the fit set (Nelder-Mead from a fixed start: deterministic). Prints the
constants and the errors on the fit set and on the held-out set.

The filling law: a class-i sphere in the voids of the coarser classes J carries load only where
its void is full. A void cell holds m_i = kappa (d_J / d_i)^3 class-i spheres at jamming (d_J the
Sauter mean diameter of J); the classes not coarser than i fill a fraction
X_i = sum_{k not in J} x_k / ((1 - phi_0) sum_{j in J} x_j) of the voids (phi_0 = 0.64, x by
mass), so a cell holds Poisson(lambda = X_i m_i) of them and a sphere lies in a full cell with
probability g_i = P(Poisson(lambda) >= m_i - 1) (size-biased), the regularized lower incomplete
gamma function P(m_i - 1, lambda); g_i = 1 where m_i <= 1 (a sphere that does not fit a void)
and for the coarsest class. b_i = g_i / (1 + exp(-a (Z_i - Z_half))).

The model, as crates/packing/src/mixture/rattlers.rs computes it: with the backbone number
fractions nu_i = n_i b_i / sum_k n_k b_k, a backbone class-i sphere has Z_ij = Z_b nu_j w_ij / S
backbone class-j neighbours, S = sum_kl nu_k nu_l w_kl, Z_b = 6.07 the backbone coordination of
frictionless jamming, Z_i = sum_j Z_ij; b_i follows from Z_i, iterated from b = 1 (every sphere in
the backbone, as the 4-core is pruned from the whole contact graph) to a fixed point.

Fit set: binary mixtures of size ratio 1.5 and 3 at 10, 25, 40, 50, 60, 75 and 90 % fines and the
three-class mixture of equal mass fractions. Held out: ratios 2, 5 and 10, the 15 and 20 % fines
mixtures of every ratio (added to the grid after the fit) and the other three-class mixtures.

Usage: python3 tools/fit_backbone_mixing.py [SIMULATIONS.json]   (needs numpy and scipy)
"""

import json
import math
import sys

import numpy as np
from scipy.optimize import minimize
from scipy.special import gammainc

START = (0.105, 1.8, 3.4, 0.05)
MONOSIZE = 0.64
# The backbone coordination the laws are evaluated at: the mean over the committed packings
# (6.04-6.10); the model predicts the structure of a frictionless jammed packing.
BACKBONE_COORDINATION = 6.07


FIT_FINES = (0.1, 0.25, 0.4, 0.5, 0.6, 0.75, 0.9)


def in_fit(classes):
    if len(classes) == 2:
        ratio = classes[1][0] / classes[0][0]
        fines = classes[0][1] / (classes[0][1] + classes[1][1])
        return (abs(ratio - 1.5) < 1e-9 or abs(ratio - 3.0) < 1e-9) and any(
            abs(fines - x) < 1e-9 for x in FIT_FINES)
    return all(abs(x - 1 / 3) < 1e-9 for _, x in classes)


def number_fractions(classes):
    w = [x / d**3 for d, x in classes]
    t = sum(w)
    return [v / t for v in w]


def filling(classes, kappa, i):
    """g_i: the probability that a class-i sphere lies in a full void of the coarser classes."""
    d = [c[0] for c in classes]
    x = [c[1] for c in classes]
    coarser = [j for j in range(len(d)) if d[j] > d[i] * (1 + 1e-9)]
    if not coarser:
        return 1.0
    skeleton = sum(x[j] for j in coarser)
    sauter = skeleton / sum(x[j] / d[j] for j in coarser)
    fill = (1 - skeleton) / ((1 - MONOSIZE) * skeleton)
    m = kappa * (sauter / d[i]) ** 3
    if m <= 1:
        return 1.0
    return float(gammainc(m - 1, fill * m))


def predict(classes, zb, c, a, zh, kappa):
    """Backbone fractions b_i and backbone contact fractions f_ij (i <= j, row order)."""
    dmax = max(d for d, _ in classes)
    d = [x / dmax for x, _ in classes]
    n = number_fractions(classes)
    k = len(d)
    w = [[(d[i] + d[j]) ** 2 * (1 + c * (max(d[i], d[j]) / min(d[i], d[j]) - 1)) for j in range(k)]
         for i in range(k)]
    g = [filling(classes, kappa, i) for i in range(k)]
    b = [1.0] * k
    for _ in range(5000):
        t = sum(n[i] * b[i] for i in range(k))
        nu = [n[i] * b[i] / t for i in range(k)]
        s = sum(nu[i] * nu[j] * w[i][j] for i in range(k) for j in range(k))
        z = [zb * sum(nu[j] * w[i][j] for j in range(k)) / s for i in range(k)]
        nxt = [0.5 * (b[i] + g[i] / (1 + math.exp(-a * (z[i] - zh)))) for i in range(k)]
        change = max(abs(x - y) for x, y in zip(nxt, b))
        b = nxt
        if change < 1e-13:
            break
    t = sum(n[i] * b[i] for i in range(k))
    nu = [n[i] * b[i] / t for i in range(k)]
    raw = [nu[i] * nu[j] * w[i][j] * (1 if i == j else 2) for i in range(k) for j in range(i, k)]
    tot = sum(raw)
    return b, [r / tot for r in raw]


def errors(sim, params):
    b, f = predict(sim["classes"], BACKBONE_COORDINATION, *params)
    fs = [v for _, v in sim["backbone_contact_fractions"]]
    return (np.array(f) - np.array(fs), np.array(b) - np.array(sim["backbone_fractions"]))


def loss(params, sims):
    if params[1] <= 0 or params[3] <= 0:
        return 1e9
    total = 0.0
    for s in sims:
        df, db = errors(s, params)
        total += float(np.sum(df**2) + np.sum(db**2))
    return total


def summary(name, sims, params):
    df = np.concatenate([errors(s, params)[0] for s in sims])
    db = np.concatenate([errors(s, params)[1] for s in sims])
    worst = max(sims, key=lambda s: np.max(np.abs(errors(s, params)[0])))
    print(f"{name}: {len(sims)} mixtures, f_ij rms {np.sqrt(np.mean(df**2)):.4f} max "
          f"{np.max(np.abs(df)):.4f} (at {worst['classes']}); b_i rms "
          f"{np.sqrt(np.mean(db**2)):.4f} max {np.max(np.abs(db)):.4f}")


def fit(sims):
    """The four constants, rounded as crates/packing/src/mixture/rattlers.rs states them."""
    fit_set = [s for s in sims if in_fit(s["classes"])]
    r = minimize(loss, START, args=(fit_set,), method="Nelder-Mead",
                 options={"xatol": 1e-6, "fatol": 1e-12, "maxiter": 20000})
    c, a, zh, kappa = r.x
    return (round(c, 4), round(a, 4), round(zh, 4), round(kappa, 5))


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "docs/data/mixture_simulations.json"
    sims = [s for s in json.load(open(path)) if s.get("backbone_contact_fractions")]
    params = fit(sims)
    print("CROSS_CONTACT = {}, BACKBONE_STEEPNESS = {}, BACKBONE_HALF_COORDINATION = {}, "
          "VOID_CAPACITY = {}".format(*params))
    fit_set = [s for s in sims if in_fit(s["classes"])]
    held = [s for s in sims if not in_fit(s["classes"])]
    summary("fit set", fit_set, params)
    summary("held out", held, params)
    for s in sims:
        df, db = errors(s, params)
        ratios = [round(d / s["classes"][-1][0], 3) for d, _ in s["classes"]]
        print(f"  {'fit ' if in_fit(s['classes']) else 'held'} {ratios} "
              f"{[round(x, 2) for _, x in s['classes']]}: max|df| {np.max(np.abs(df)):.3f} "
              f"b sim {np.round(s['backbone_fractions'], 3)} "
              f"pred {np.round(np.array(s['backbone_fractions']) + db, 3)}")


if __name__ == "__main__":
    main()
