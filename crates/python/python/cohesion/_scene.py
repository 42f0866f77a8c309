"""Scenes, their strength report and sweeps over their keys."""

from __future__ import annotations

import json
import os
import warnings as _warnings

import numpy as np

from . import _cohesion


def _looks_like_toml(text: str) -> bool:
    return "\n" in text or "=" in text or text.lstrip().startswith("[")


class Scene:
    """A validated scene: particles, binder, environment, packing and stress, as in a
    ``cohesion strength SCENE.toml`` file (docs/contract.md gives the keys and their units).

    Build one with :meth:`from_toml`, :meth:`from_dict` or :meth:`default`; it is immutable
    (:meth:`with_number` returns a changed copy).
    """

    __slots__ = ("_inner",)

    def __init__(self, inner):
        if not isinstance(inner, _cohesion.Scene):
            raise TypeError("use Scene.from_toml, Scene.from_dict or Scene.default")
        self._inner = inner

    @classmethod
    def from_toml(cls, path_or_text, base_dir=None) -> "Scene":
        """The scene of a TOML file (a path) or of TOML text. Files the scene names
        (``particles.size_distribution_file``, ``packing.contacts_file``) are read relative to
        the scene file's directory, or to ``base_dir`` (default: the working directory) for
        text."""
        if isinstance(path_or_text, os.PathLike) or (
            isinstance(path_or_text, str) and not _looks_like_toml(path_or_text)
        ):
            path = os.fspath(path_or_text)
            if not os.path.isfile(path):
                raise FileNotFoundError(f"scene file {path}: no such file")
            return cls(_cohesion.Scene.from_toml_file(path))
        if not isinstance(path_or_text, str):
            raise TypeError("Scene.from_toml takes a path or TOML text")
        base = None if base_dir is None else os.fspath(base_dir)
        return cls(_cohesion.Scene.from_toml_text(path_or_text, base, None))

    @classmethod
    def from_dict(cls, d, base_dir=None) -> "Scene":
        """The scene of a nested dict with the TOML file's tables and keys
        (``{"particles": {"diameter_m": 50e-6, ...}, ...}``); keys whose value is None are
        absent."""
        if not isinstance(d, dict):
            raise TypeError(f"Scene.from_dict takes a dict, not {type(d).__name__}")
        base = None if base_dir is None else os.fspath(base_dir)
        text = json.dumps(_drop_none(d), default=_plain, allow_nan=True)
        return cls(_cohesion.Scene.from_json_text(text, base))

    @classmethod
    def default(cls) -> "Scene":
        """The embedded default scene (50 um glass beads, 1 wt% mineral oil)."""
        return cls(_cohesion.Scene.default())

    def to_toml(self) -> str:
        """The scene as TOML; :meth:`from_toml` reads it back to the same scene."""
        return self._inner.to_toml()

    def to_dict(self) -> dict:
        """The scene as a nested dict (:meth:`from_dict` reads it back)."""
        return json.loads(self._inner.to_json())

    def with_number(self, key: str, value: float) -> "Scene":
        """A copy with the numeric ``key`` (dotted, e.g. ``binder.mass_fraction``) set to
        ``value``, validated."""
        return Scene(self._inner.with_number(str(key), float(value)))

    def __eq__(self, other):
        return isinstance(other, Scene) and self._inner == other._inner

    def __repr__(self):
        return repr(self._inner)


def _drop_none(d):
    if isinstance(d, dict):
        return {k: _drop_none(v) for k, v in d.items() if v is not None}
    if isinstance(d, (list, tuple)):
        return [_drop_none(v) for v in d]
    return d


def _plain(x):
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    raise TypeError(f"a scene value cannot be {type(x).__name__}")


def _scene(scene) -> Scene:
    if scene is None:
        return Scene.default()
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, dict):
        return Scene.from_dict(scene)
    return Scene.from_toml(scene)


def strength(scene=None) -> dict:
    """The unconfined yield strength report of a scene (a Scene, a dict, a TOML path or text;
    the default scene when None): exactly ``cohesion strength --format json``'s, with ``fc_pa``
    (Pa), ``terms`` (capillary, van der Waals, friction, viscous, Pa), ``models_used``,
    ``skipped``, ``warnings``, ``assumptions`` and the comparators."""
    s = _scene(scene)
    report = json.loads(_cohesion.strength_json(s._inner))
    for w in report.get("warnings", []):
        _warnings.warn(w, UserWarning, stacklevel=2)
    return report


def sweep(scene, axes) -> dict:
    """f_c and its terms (Pa) over the cartesian grid of ``axes``, a dict from dotted scene
    keys to 1-D arrays of values (the last key varies fastest, as ``cohesion sweep --vary``).

    Returns a dict of 1-D arrays in grid order: each varied key, ``fc_pa``, ``capillary_pa``,
    ``van_der_waals_pa``, ``friction_pa``, ``viscous_pa`` and, when sigma1 is known (the
    scene's or a varied ``stress.major_principal_stress_pa``), ``ffc`` (NaN without cohesion),
    ``flowability`` and ``valid``. ``pandas.DataFrame(result)`` takes it as it is.
    """
    s = _scene(scene)
    if not isinstance(axes, dict) or not axes:
        raise ValueError("sweep: axes must be a non-empty dict {key: values}")
    keys = [str(k) for k in axes]
    values = []
    for k, v in axes.items():
        a = np.asarray(v, dtype=np.float64)
        if a.ndim > 1:
            raise ValueError(f"sweep: {k} must be one-dimensional, not of shape {a.shape}")
        values.append(a.reshape(-1).tolist())
    out = _cohesion.sweep_batch(s._inner, keys, values)
    for w in out.pop("warnings"):
        _warnings.warn(w, UserWarning, stacklevel=2)
    if "flowability" in out:
        out["flowability"] = np.array(out["flowability"], dtype=object)
        out["valid"] = np.array(out["valid"], dtype=bool)
    return out
