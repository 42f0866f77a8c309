"""The force laws over numpy arrays: broadcasting, then the Rust batch (GIL released)."""

from __future__ import annotations

import json

import numpy as np

from . import _cohesion

def _broadcast(function, names, arrays):
    """The broadcast shape of ``arrays`` (None entries skipped) and each as a flat float64
    column of one value (a scalar or any size-1 array) or one value per element."""
    given = {k: np.asarray(v) for k, v in arrays.items() if v is not None}
    for k, a in given.items():
        if a.dtype.kind not in "fiub":
            raise ValueError(f"{function}: {k} must be numbers, not {a.dtype}")
    try:
        shape = np.broadcast_shapes(*(a.shape for a in given.values()), *(n.shape for n in names))
    except ValueError as e:
        shapes = ", ".join(f"{k} {a.shape}" for k, a in given.items())
        raise ValueError(f"{function}: the inputs do not broadcast together ({shapes})") from e
    columns = {}
    for k in arrays:
        a = given.get(k)
        if a is None:
            columns[k] = None
        elif a.size == 1:
            columns[k] = np.ascontiguousarray(a, dtype=np.float64).reshape(1)
        else:
            columns[k] = np.ascontiguousarray(np.broadcast_to(a.astype(np.float64, copy=False), shape)).ravel()
    return shape, columns


def _require(function, columns, keys):
    for k in keys:
        if columns[k] is None:
            raise ValueError(f"{function}: {k} is required")


def _names(function, geometry):
    g = np.asarray(geometry)
    if g.dtype.kind not in "US":
        raise ValueError(f"{function}: geometry must be a name or an array of names, not {g.dtype}")
    return g


def _geometry_arg(g, shape):
    if g.size == 1:
        return str(g.reshape(-1)[0])
    return np.broadcast_to(g, shape).ravel().tolist()


def _shaped(out, shape, keys):
    return {k: out[k].reshape(shape) for k in keys if k in out}


def capillary_force(
    geometry,
    r1_m,
    r2_m,
    volume_m3,
    contact_angle_deg,
    surface_tension_n_m,
    separation_m,
    model="auto",
    tolerance=None,
    contact_angle_2_deg=None,
):
    """Liquid-bridge force, element by element (numpy broadcasting).

    Parameters carry their units: radii, volume and separation in m, angles in degrees,
    surface tension in N/m. ``r2_m`` is None (or NaN) for ``sphere-plane``. ``model`` is
    ``auto`` (the cheapest model within ``tolerance``, default 1e-3, else the exact solver) or
    a model name of ``cohesion force capillary --model``.

    Returns a dict of arrays of the broadcast shape: ``force_n`` (attractive > 0),
    ``rupture_distance_m``, ``half_filling_angle_rad`` and ``model`` (the model used at each
    element). Raises ValueError naming the parameter, the first bad element, its value and the
    valid range.
    """
    f = "capillary_force"
    g = _names(f, geometry)
    shape, c = _broadcast(
        f,
        [g],
        {
            "r1_m": r1_m,
            "r2_m": r2_m,
            "volume_m3": volume_m3,
            "contact_angle_deg": contact_angle_deg,
            "contact_angle_2_deg": contact_angle_2_deg,
            "surface_tension_n_m": surface_tension_n_m,
            "separation_m": separation_m,
        },
    )
    _require(f, c, ["r1_m", "volume_m3", "contact_angle_deg", "surface_tension_n_m", "separation_m"])
    out = _cohesion.capillary_batch(
        list(shape),
        _geometry_arg(g, shape),
        c["r1_m"],
        c["r2_m"],
        c["volume_m3"],
        c["contact_angle_deg"],
        c["contact_angle_2_deg"],
        c["surface_tension_n_m"],
        c["separation_m"],
        str(model),
        None if tolerance is None else float(tolerance),
    )
    result = _shaped(out, shape, ["force_n", "rupture_distance_m", "half_filling_angle_rad"])
    names = np.array(out["model_names"])
    result["model"] = names[out["model_code"]].reshape(shape)
    return result


def vdw_force(
    geometry,
    hamaker_j,
    separation_m,
    r1_m=None,
    r2_m=None,
    form="full",
    roughness_rms_m=None,
    asperity_spacing_m=None,
):
    """van der Waals force and energy, element by element (numpy broadcasting).

    ``geometry`` is plate-plate, sphere-plane, sphere-sphere, crossed-cylinders or
    parallel-cylinders (radii in m as each needs them; None or NaN where not used); Hamaker
    constant in J, separation in m (> 0); ``form`` full (Hamaker integration) or derjaguin; a
    plane roughness (``roughness_rms_m`` with ``asperity_spacing_m``, m) selects Rabinovich's
    rough sphere-plane law.

    Returns a dict of arrays named as ``cohesion force vdw``'s columns: ``force_n`` and
    ``energy_j`` between bodies, ``pressure_pa`` and ``energy_per_area_j_m2`` between plates,
    ``force_per_length_n_m`` and ``energy_per_length_j_m`` between parallel cylinders (only
    those of the geometries present, NaN where an element is of another), and ``form`` (the law
    used).
    """
    f = "vdw_force"
    g = _names(f, geometry)
    shape, c = _broadcast(
        f,
        [g],
        {
            "r1_m": r1_m,
            "r2_m": r2_m,
            "hamaker_j": hamaker_j,
            "separation_m": separation_m,
            "roughness_rms_m": roughness_rms_m,
            "asperity_spacing_m": asperity_spacing_m,
        },
    )
    _require(f, c, ["hamaker_j", "separation_m"])
    out = _cohesion.vdw_batch(
        list(shape),
        _geometry_arg(g, shape),
        c["r1_m"],
        c["r2_m"],
        c["hamaker_j"],
        c["separation_m"],
        str(form),
        c["roughness_rms_m"],
        c["asperity_spacing_m"],
    )
    # The quantity columns of the geometries present, as the batch named them.
    result = {k: v.reshape(shape) for k, v in out.items() if not k.startswith("form_")}
    result["form"] = np.array(out["form_names"], dtype=str)[out["form_code"]].reshape(shape)
    return result


def viscous_force(geometry, r1_m, r2_m, viscosity_pa_s, speed_m_s, separation_m):
    """Reynolds lubrication force of the bridge liquid, element by element.

    Radii and separation in m (``r2_m`` None or NaN for sphere-plane), viscosity in Pa s,
    speed in m/s along the line of centres (> 0 separating). Returns ``{"force_n": array}``.
    """
    f = "viscous_force"
    g = _names(f, geometry)
    shape, c = _broadcast(
        f,
        [g],
        {
            "r1_m": r1_m,
            "r2_m": r2_m,
            "viscosity_pa_s": viscosity_pa_s,
            "speed_m_s": speed_m_s,
            "separation_m": separation_m,
        },
    )
    _require(f, c, ["r1_m", "viscosity_pa_s", "speed_m_s", "separation_m"])
    out = _cohesion.viscous_batch(
        list(shape),
        _geometry_arg(g, shape),
        c["r1_m"],
        c["r2_m"],
        c["viscosity_pa_s"],
        c["speed_m_s"],
        c["separation_m"],
    )
    return _shaped(out, shape, ["force_n"])


def accuracy() -> dict:
    """Speed against error of the capillary models: exactly ``cohesion accuracy --format
    json``'s report. ``rows`` give each model's median and largest relative error against the
    exact solver (fixed volume, or constant pressure for the constant-radius models) per regime
    (contact, mid-range, near-rupture, all) on the accuracy grid; ``time_per_evaluation_ns``
    each model's time per evaluation, measured in this call (single thread; it varies with the
    machine, the errors do not); ``exact_failures`` the grid families the exact solver could not
    solve (left out). Takes about a second."""
    return json.loads(_cohesion.accuracy_json())
