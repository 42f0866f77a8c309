"""Jammed packings, their contact statistics, LAMMPS/LIGGGHTS dumps and mixtures."""

from __future__ import annotations

import json
import os
import warnings as _warnings

import numpy as np

from . import _cohesion


def _classes(function, diameter_m=None, classes=None):
    """Size classes as [(diameter m, mass fraction)] from one of the two arguments."""
    if (diameter_m is None) == (classes is None):
        raise ValueError(f"{function}: give exactly one of diameter_m or classes")
    if diameter_m is not None:
        return [(float(diameter_m), 1.0)]
    if isinstance(classes, dict):
        classes = list(classes.items())
    out = []
    for c in classes:
        try:
            d, x = c
        except (TypeError, ValueError):
            raise ValueError(
                f"{function}: a class is (diameter_m, mass_fraction), not {c!r}"
            ) from None
        out.append((float(d), float(x)))
    if not out:
        raise ValueError(f"{function}: classes is empty")
    return out


def _arrays(d):
    d["positions"] = np.asarray(d["positions"])
    d["radii"] = np.asarray(d["radii"])
    return d


def pack(
    n,
    diameter_m=None,
    classes=None,
    seed=1,
    pressure=1e-4,
    force_tolerance=1e-2,
    max_iterations=2_000_000,
) -> dict:
    """A random jammed packing of ``n`` frictionless spheres in a periodic box, as
    ``cohesion pack`` makes it (the same seed gives the same packing, whatever the thread
    count).

    Give ``diameter_m`` (monosize, m) or ``classes``, a list of (diameter m, mass fraction)
    or a dict {diameter m: mass fraction}. ``pressure`` is P d_min / k.

    Returns ``positions`` (N, 3) and ``radii`` (N,) in m, ``box`` ({"min", "max",
    "periodic"}), and ``report`` (packing fraction, coordination, rattlers, pressure, virial
    stress, iterations). Raises RuntimeError when the minimiser does not converge.
    """
    mass = _classes("pack", diameter_m, classes)
    n = int(n)
    if n < 2:
        raise ValueError(f"pack: n = {n} is out of range: must be in [2, 5000000]")
    packing, report, warnings = _cohesion.pack_batch(
        n, mass, int(seed), float(pressure), float(force_tolerance), int(max_iterations)
    )
    for w in warnings:
        _warnings.warn(w, UserWarning, stacklevel=2)
    out = _arrays(packing)
    out["report"] = json.loads(report)
    return out


def _box(function, box, periodic):
    """Box corners and periodicity from a dict (as pack and read_dump give it), a (2, 3)
    array of corners, or three edge lengths (a box from the origin)."""
    box_periodic = None
    if isinstance(box, dict):
        if "min" not in box or "max" not in box:
            raise ValueError(f"{function}: a box dict needs min and max (corners, m), as pack and read_dump give it")
        lo, hi = box["min"], box["max"]
        box_periodic = box.get("periodic")
    else:
        b = np.asarray(box, dtype=np.float64)
        if b.shape == (3,):
            lo, hi = [0.0, 0.0, 0.0], b.tolist()
        elif b.shape == (2, 3):
            lo, hi = b[0].tolist(), b[1].tolist()
        else:
            raise ValueError(
                f"{function}: box must be a dict with min and max, a (2, 3) array of corners or 3 edge lengths, not of shape {b.shape}"
            )
    if periodic is None:
        periodic = box_periodic if box_periodic is not None else True
    p = np.broadcast_to(np.asarray(periodic, dtype=bool), (3,)).tolist()
    return [float(v) for v in lo], [float(v) for v in hi], p


def contacts(positions, radii, box, periodic=None, gap_tolerance=1e-3, classes=None, backbone="frictionless") -> dict:
    """Contact statistics of a packing: exactly ``cohesion contacts --format json``'s report
    (packing fraction, mean and mechanical coordination, rattlers, per-class and partial
    coordination numbers, contact fractions, histograms, fabric).

    ``positions`` (N, 3) and ``radii`` (N,) in m; ``box`` as :func:`pack` gives it, corners
    (2, 3) or edge lengths (3,); ``periodic`` a bool or three (default: the box's, else
    True); a gap below ``gap_tolerance`` x the smaller diameter is a contact; ``classes`` are
    class edges (diameters, m) for a continuous distribution; ``backbone`` the rule of the
    load-bearing spheres, "frictionless" (at least 4 overlapping contacts, the default) or
    "frictional" (at least 2, a packing made with sliding friction).
    """
    f = "contacts"
    pos = np.ascontiguousarray(np.asarray(positions, dtype=np.float64))
    if pos.ndim != 2 or pos.shape[1:] != (3,):
        raise ValueError(f"{f}: positions must have shape (N, 3), not {pos.shape}")
    r = np.ascontiguousarray(np.asarray(radii, dtype=np.float64).reshape(-1))
    lo, hi, p = _box(f, box, periodic)
    edges = None if classes is None else [float(c) for c in classes]
    return json.loads(_cohesion.contacts_json(pos, r, lo, hi, p, float(gap_tolerance), edges, str(backbone)))


def read_dump(path, frame="last"):
    """A LAMMPS/LIGGGHTS text dump (columns id, x, y, z, radius; any order): ``frame`` an
    index from 0, "last" (default) or "all". Returns a dict with ``positions`` (N, 3),
    ``radii`` (N,), ``box`` and ``timestep``; a list of them for "all"."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"dump file {path}: no such file")
    if frame == "last":
        index = -1
    elif frame == "all":
        index = None
    elif isinstance(frame, (int, np.integer)) and not isinstance(frame, bool) and frame >= 0:
        index = int(frame)
    else:
        raise ValueError(f"read_dump: frame = {frame!r} is not valid: must be an index >= 0, 'last' or 'all'")
    frames = _cohesion.read_dump_frames(path, index)
    out = []
    for t, d in frames:
        d = _arrays(d)
        d["timestep"] = t
        out.append(d)
    return out if frame == "all" else out[0]


def mixture(
    classes,
    model="shell-area-rattlers",
    packing_fraction=None,
    packing_model="cpm",
    coordination=None,
) -> dict:
    """Predicted contact statistics of a size distribution (no simulation): exactly
    ``cohesion mixture --format json``'s report (packing fraction, mean, per-class and partial
    coordination numbers, contact fractions, rattler fractions, Furnas limit, models).

    ``classes`` a list of (diameter m, mass fraction) or a dict; ``model`` shell-area-rattlers
    (default), shell-area, surface-area or number; ``packing_fraction`` given or predicted by
    ``packing_model`` (cpm, yu-standish or cpm-jammed); ``coordination`` given or Rumpf's pi/porosity.
    """
    mass = _classes("mixture", classes=classes)
    return json.loads(
        _cohesion.mixture_json(
            mass,
            str(model),
            None if packing_fraction is None else float(packing_fraction),
            str(packing_model),
            None if coordination is None else float(coordination),
        )
    )
