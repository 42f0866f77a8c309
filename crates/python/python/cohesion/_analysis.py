"""Shear-cell analysis and calibration of the PERC model against measurements."""

from __future__ import annotations

import difflib
import json
import warnings as _warnings

import numpy as np

from . import _cohesion
from ._scene import _scene


def _columns(function, rows):
    """A table as {column: 1-D array}: a pandas DataFrame, a dict of arrays or a list of
    row dicts."""
    if hasattr(rows, "to_dict") and hasattr(rows, "columns"):
        return {str(c): np.asarray(rows[c]) for c in rows.columns}
    if isinstance(rows, dict):
        return {str(k): np.asarray(v).reshape(-1) for k, v in rows.items()}
    if isinstance(rows, (list, tuple)) and all(isinstance(r, dict) for r in rows):
        keys = list(dict.fromkeys(k for r in rows for k in r))
        return {str(k): np.asarray([r.get(k) for r in rows]) for k in keys}
    raise TypeError(f"{function}: give a DataFrame, a dict of columns or a list of row dicts")


def _unknown(function, name, accepted):
    near = difflib.get_close_matches(name, accepted, n=1)
    hint = f" (did you mean {near[0]}?)" if near else ""
    return ValueError(f"{function}: unknown column {name}{hint}; accepted: {', '.join(accepted)}")


def _stress(function, cols, name):
    """A stress column in Pa, from ``name`` (``..._pa``) or its kPa twin (``..._kpa``)."""
    kpa = name[: -len("_pa")] + "_kpa"
    if name in cols and kpa in cols:
        raise ValueError(f"{function}: give {name} or {kpa}, not both")
    if name in cols:
        return np.asarray(cols[name], dtype=np.float64)
    if kpa in cols:
        return np.asarray(cols[kpa], dtype=np.float64) * 1e3
    raise ValueError(f"{function}: column {name} (or {kpa}) is required")


_SHEAR_IN = [
    "consolidation_id",
    "normal_stress_pa",
    "normal_stress_kpa",
    "shear_stress_pa",
    "shear_stress_kpa",
    "kind",
]


def shear_test(rows) -> dict:
    """Shear-cell analysis (ASTM D6773 / Jenike): each consolidation's yield locus, Mohr
    circles, f_c, sigma1, ffc and the flow function. Exactly ``cohesion shear-test --format
    json``'s report.

    ``rows``: a DataFrame, a dict of columns or a list of row dicts with ``consolidation_id``
    (optional: one consolidation when absent), ``normal_stress_pa`` and ``shear_stress_pa``
    (or ``..._kpa``) and ``kind`` ("preshear" or "shear"). Errors name the row (from 0).
    """
    f = "shear_test"
    cols = _columns(f, rows)
    for name in cols:
        if name not in _SHEAR_IN:
            raise _unknown(f, name, _SHEAR_IN)
    normal = _stress(f, cols, "normal_stress_pa")
    shear = _stress(f, cols, "shear_stress_pa")
    if "kind" not in cols:
        raise ValueError(f"{f}: column kind is required (preshear or shear)")
    kind = [str(k) for k in cols["kind"]]
    ids = cols.get("consolidation_id")
    ids = ["1"] * len(kind) if ids is None else [str(i) for i in ids]
    return json.loads(_cohesion.shear_test_json(ids, normal.tolist(), shear.tolist(), kind))


def _from_shear_report(report):
    c = report["consolidations"]
    return {
        "consolidation_id": np.array([x["id"] for x in c]),
        "yield_locus_angle_deg": np.array([x["yield_locus_angle_deg"] for x in c]),
        "sigma1_pa": np.array([x["sigma1_pa"] for x in c]),
        "fc_pa": np.array([x["fc_pa"] for x in c]),
    }


def fit_perc(data, scene=None, parameters="shear_layers", weighting="relative") -> dict:
    """Calibrate the PERC model against measured f_c: exactly ``cohesion fit perc --format
    json``'s report (the fitted values with standard errors and confidence intervals, the
    predictions, residuals, R^2 and warnings).

    ``data``: measured points (a ``fc_pa`` column, Pa, and numeric scene keys such as
    ``binder.mass_fraction``), a shear-test result table (``consolidation_id``,
    ``yield_locus_angle_deg``, ``sigma1_pa``, ``fc_pa``, ...), or the dict
    :func:`shear_test` returns. ``parameters``: ``shear_layers`` (n_l, default) or a list
    with friction coefficients (``friction_dry``, ``friction_wet``); ``weighting``:
    relative or absolute residuals.
    """
    f = "fit_perc"
    if isinstance(data, dict) and "consolidations" in data:
        data = _from_shear_report(data)
    cols = _columns(f, data)
    if "fc_pa" not in cols:
        raise ValueError(f"{f}: column fc_pa (the measured f_c, Pa) is required")
    fc = np.asarray(cols.pop("fc_pa"), dtype=np.float64).reshape(-1)
    shear_table = "consolidation_id" in cols
    columns = []
    for name, v in cols.items():
        if name == "consolidation_id" or (shear_table and name == "flowability"):
            continue
        a = np.asarray(v)
        if a.dtype.kind not in "fiu":
            raise ValueError(f"{f}: column {name} must be numbers, not {a.dtype}")
        columns.append((name, a.astype(np.float64).reshape(-1).tolist()))
    if isinstance(parameters, str):
        parameters = [p for p in parameters.split(",")]
    s = _scene(scene)
    report = json.loads(
        _cohesion.fit_perc_json(
            s._inner, columns, fc.tolist(), shear_table, [str(p) for p in parameters], str(weighting)
        )
    )
    for w in report.get("warnings", []):
        _warnings.warn(w, UserWarning, stacklevel=2)
    return report
