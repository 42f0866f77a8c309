"""Type stubs of the cohesion package. Every quantity carries its SI unit in its name."""

import os
from typing import Any, Literal, Mapping, Sequence, TypedDict, Union, overload

import numpy as np
import numpy.typing as npt

_ArrayLike = npt.ArrayLike
_FloatArray = npt.NDArray[np.float64]
_Names = Union[str, Sequence[str], npt.NDArray[np.str_]]
_Classes = Union[Sequence[tuple[float, float]], Mapping[float, float]]
_Table = Union[Mapping[str, _ArrayLike], Sequence[Mapping[str, Any]], Any]
_SceneLike = Union["Scene", Mapping[str, Any], str, os.PathLike[str], None]

_CapillaryModel = Literal[
    "auto",
    "rabinovich",
    "laplace-constant-volume",
    "laplace-constant-radius",
    "willett",
    "willett-simple",
    "soulie",
    "toroidal",
    "toroidal-boundary",
    "young-laplace",
    "young-laplace-constant-pressure",
    "young-laplace-table",
]

class _CapillaryResult(TypedDict):
    force_n: _FloatArray
    """Force (N), attractive > 0."""
    rupture_distance_m: _FloatArray
    """Separation at which the bridge ruptures (m)."""
    half_filling_angle_rad: _FloatArray
    """Half-filling angle on the first solid (rad)."""
    model: npt.NDArray[np.str_]
    """The model that answered each element."""

def capillary_force(
    geometry: _Names,
    r1_m: _ArrayLike,
    r2_m: _ArrayLike | None,
    volume_m3: _ArrayLike,
    contact_angle_deg: _ArrayLike,
    surface_tension_n_m: _ArrayLike,
    separation_m: _ArrayLike,
    model: _CapillaryModel = "auto",
    tolerance: float | None = None,
    contact_angle_2_deg: _ArrayLike | None = None,
) -> _CapillaryResult: ...
def vdw_force(
    geometry: _Names,
    hamaker_j: _ArrayLike,
    separation_m: _ArrayLike,
    r1_m: _ArrayLike | None = None,
    r2_m: _ArrayLike | None = None,
    form: Literal["full", "derjaguin"] = "full",
    roughness_rms_m: _ArrayLike | None = None,
    asperity_spacing_m: _ArrayLike | None = None,
) -> dict[str, Any]:
    """Keys: force_n (N) and energy_j (J) between bodies, pressure_pa and
    energy_per_area_j_m2 between plates, force_per_length_n_m and energy_per_length_j_m
    between parallel cylinders (those of the geometries present), form (the law used)."""

def viscous_force(
    geometry: _Names,
    r1_m: _ArrayLike,
    r2_m: _ArrayLike | None,
    viscosity_pa_s: _ArrayLike,
    speed_m_s: _ArrayLike,
    separation_m: _ArrayLike,
) -> dict[str, _FloatArray]:
    """Key: force_n (N)."""

def accuracy() -> dict[str, Any]:
    """Keys as `cohesion accuracy --format json`: grid, rows (model, reference, regime, points,
    refused, median_relative_error, max_relative_error), time_per_evaluation_ns (model, ns),
    exact_failures."""

class Scene:
    def __init__(self, inner: Any) -> None: ...
    @classmethod
    def from_toml(cls, path_or_text: str | os.PathLike[str], base_dir: str | os.PathLike[str] | None = None) -> Scene: ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any], base_dir: str | os.PathLike[str] | None = None) -> Scene: ...
    @classmethod
    def default(cls) -> Scene: ...
    def to_toml(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...
    def with_number(self, key: str, value: float) -> Scene: ...
    def __eq__(self, other: object) -> bool: ...

def strength(scene: _SceneLike = None) -> dict[str, Any]:
    """Keys as `cohesion strength --format json`: fc_pa (Pa), terms (capillary_pa,
    van_der_waals_pa, friction_pa, viscous_pa), ffc, flowability, models_used, skipped,
    warnings, invalid, assumptions, details, comparators."""

def sweep(scene: _SceneLike, axes: Mapping[str, _ArrayLike]) -> dict[str, npt.NDArray[Any]]:
    """Keys: each varied key, fc_pa, capillary_pa, van_der_waals_pa, friction_pa, viscous_pa
    (Pa) and, when sigma1 is known, ffc, flowability, valid; grid order, the last key
    fastest."""

class _Box(TypedDict):
    min: list[float]
    """Lower corner (m)."""
    max: list[float]
    """Upper corner (m)."""
    periodic: list[bool]

class _PackingResult(TypedDict):
    positions: _FloatArray
    """Sphere centres, shape (N, 3) (m)."""
    radii: _FloatArray
    """Sphere radii, shape (N,) (m)."""
    box: _Box
    report: dict[str, Any]

class _DumpFrame(TypedDict):
    positions: _FloatArray
    radii: _FloatArray
    box: _Box
    timestep: int

def pack(
    n: int,
    diameter_m: float | None = None,
    classes: _Classes | None = None,
    seed: int = 1,
    pressure: float = 1e-4,
    force_tolerance: float = 1e-2,
    max_iterations: int = 2_000_000,
) -> _PackingResult: ...
def contacts(
    positions: _ArrayLike,
    radii: _ArrayLike,
    box: _Box | _ArrayLike,
    periodic: bool | Sequence[bool] | None = None,
    gap_tolerance: float = 1e-3,
    classes: Sequence[float] | None = None,
    backbone: Literal["frictionless", "frictional"] = "frictionless",
) -> dict[str, Any]: ...
@overload
def read_dump(path: str | os.PathLike[str], frame: Literal["all"]) -> list[_DumpFrame]: ...
@overload
def read_dump(path: str | os.PathLike[str], frame: int | Literal["last"] = "last") -> _DumpFrame: ...
def mixture(
    classes: _Classes,
    model: Literal["shell-area-rattlers", "shell-area", "surface-area", "number"] = "shell-area-rattlers",
    packing_fraction: float | None = None,
    packing_model: Literal["cpm", "yu-standish", "cpm-jammed"] = "cpm",
    coordination: float | None = None,
) -> dict[str, Any]: ...
def shear_test(rows: _Table) -> dict[str, Any]:
    """Columns consolidation_id, normal_stress_pa (or _kpa), shear_stress_pa (or _kpa), kind
    (preshear or shear); the report of `cohesion shear-test --format json`."""

def fit_perc(
    data: _Table | Mapping[str, Any],
    scene: _SceneLike = None,
    parameters: str | Sequence[str] = "shear_layers",
    weighting: Literal["relative", "absolute"] = "relative",
) -> dict[str, Any]: ...

__all__ = [
    "Scene",
    "strength",
    "sweep",
    "fit_perc",
    "shear_test",
    "capillary_force",
    "vdw_force",
    "viscous_force",
    "accuracy",
    "pack",
    "contacts",
    "read_dump",
    "mixture",
]
