#!/usr/bin/env python3
"""Oracle values of Yu and Standish's linear packing model (Powder Technol. 52 (1987) 233),
written independently of the Rust code from the published equations, in exact rational
arithmetic (fractions) so that the printed values carry no rounding of their own beyond the
final conversion. Pinned in crates/packing/src/packing_fraction/yu_standish.rs (doctest) and
tests/packing.rs.

Usage: python3 tools/oracles/yu_standish.py
"""
from fractions import Fraction as F


def linear_packing(classes, phi0):
    """classes: [(diameter, volume fraction)], phi0: monosize packing fraction (Fractions)."""
    c = sorted(classes, key=lambda t: -t[0])
    total = sum(x for _, x in c)
    best = None
    for i, (di, _) in enumerate(c):
        s = F(0)
        for j, (dj, xj) in enumerate(c):
            if j == i:
                continue
            r = min(di, dj) / max(di, dj)
            # No interaction from the root 1/1.35 of (1 - r)(1 - 1.35 r) (the paper rounds it
            # to 0.741, between which and the root the polynomial would be negative).
            if r >= F(100, 135):
                continue
            p = phi0 + phi0 * (1 - phi0) * (1 - F(235, 100) * r + F(135, 100) * r * r)
            coarse = (1 - r * r) / (2 - phi0)
            at_max = coarse if dj > di else 1 - coarse
            s += (1 - phi0 / p) * (xj / total) / at_max
        if s < 1:
            v = phi0 / (1 - s)
            best = v if best is None else min(best, v)
    return best


CASES = [
    ("100 um 0.7 + 50 um 0.3, phi0 0.64", [(F(100), F(7, 10)), (F(50), F(3, 10))], F(64, 100)),
    ("130 um 0.5 + 45 um 0.5, phi0 0.64", [(F(130), F(1, 2)), (F(45), F(1, 2))], F(64, 100)),
    (
        "ternary 1000/200/40 um 0.5/0.3/0.2, phi0 0.6",
        [(F(1000), F(1, 2)), (F(200), F(3, 10)), (F(40), F(1, 5))],
        F(6, 10),
    ),
]

if __name__ == "__main__":
    for name, classes, phi0 in CASES:
        print(f"{name}: {float(linear_packing(classes, phi0))!r}")
