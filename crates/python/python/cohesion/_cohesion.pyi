"""The extension module (Rust). Use the package's functions: they broadcast and check their
arguments, then call these."""

from typing import Any, final

import numpy as np
import numpy.typing as npt

_F = npt.NDArray[np.float64]

@final
class Scene:
    @staticmethod
    def from_toml_text(text: str, base_dir: str | None = None, origin: str | None = None) -> Scene: ...
    @staticmethod
    def from_json_text(text: str, base_dir: str | None = None) -> Scene: ...
    @staticmethod
    def from_toml_file(path: str) -> Scene: ...
    @staticmethod
    def default() -> Scene: ...
    def to_toml(self) -> str: ...
    def to_json(self) -> str: ...
    def with_number(self, key: str, value: float) -> Scene: ...

def capillary_batch(
    shape: list[int], geometry: str | list[str], r1_m: _F, r2_m: _F | None, volume_m3: _F,
    contact_angle_deg: _F, contact_angle_2_deg: _F | None, surface_tension_n_m: _F,
    separation_m: _F, model: str, tolerance: float | None,
) -> dict[str, Any]: ...
def vdw_batch(
    shape: list[int], geometry: str | list[str], r1_m: _F | None, r2_m: _F | None,
    hamaker_j: _F, separation_m: _F, form: str, roughness_rms_m: _F | None,
    asperity_spacing_m: _F | None,
) -> dict[str, Any]: ...
def viscous_batch(
    shape: list[int], geometry: str | list[str], r1_m: _F, r2_m: _F | None,
    viscosity_pa_s: _F, speed_m_s: _F, separation_m: _F,
) -> dict[str, Any]: ...
def accuracy_json() -> str: ...
def strength_json(scene: Scene) -> str: ...
def sweep_batch(scene: Scene, keys: list[str], values: list[list[float]]) -> dict[str, Any]: ...
def pack_batch(
    n: int, classes: list[tuple[float, float]], seed: int, pressure: float,
    force_tolerance: float, max_iterations: int,
) -> tuple[dict[str, Any], str, list[str]]: ...
def contacts_json(
    positions: _F, radii: _F, box_min: list[float], box_max: list[float],
    periodic: list[bool], gap_tolerance: float, class_edges_m: list[float] | None, backbone: str,
) -> str: ...
def read_dump_frames(path: str, frame: int | None) -> list[tuple[int, dict[str, Any]]]: ...
def mixture_json(
    classes: list[tuple[float, float]], model: str, packing_fraction: float | None,
    packing_model: str, coordination: float | None,
) -> str: ...
def shear_test_json(
    ids: list[str], normal_stress_pa: list[float], shear_stress_pa: list[float], kind: list[str]
) -> str: ...
def fit_perc_json(
    scene: Scene, columns: list[tuple[str, list[float]]], fc_pa: list[float], shear_test: bool,
    parameters: list[str], weighting: str,
) -> str: ...

__all__ = [
    "Scene",
    "capillary_batch",
    "vdw_batch",
    "viscous_batch",
    "accuracy_json",
    "strength_json",
    "sweep_batch",
    "pack_batch",
    "contacts_json",
    "read_dump_frames",
    "mixture_json",
    "shear_test_json",
    "fit_perc_json",
]
