"""cohesion: cohesive powder flow from the forces between particles.

numpy in, numpy out, the same numbers as the ``cohesion`` command line (the same library
calls, so the same bits). Every quantity carries its unit in its name (``radius_m``,
``surface_tension_n_m``), SI throughout.
"""

from ._analysis import fit_perc, shear_test
from ._forces import accuracy, capillary_force, vdw_force, viscous_force
from ._packing import contacts, mixture, pack, read_dump
from ._scene import Scene, strength, sweep

__all__ = [
    "Scene",
    "strength",
    "sweep",
    "capillary_force",
    "vdw_force",
    "viscous_force",
    "accuracy",
    "pack",
    "contacts",
    "read_dump",
    "mixture",
    "shear_test",
    "fit_perc",
]
