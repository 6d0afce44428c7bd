"""Symbolic kinematics of rigid bodies (notes ch. 2–4): rotations, inertia, frames, energies.

Pure functions of symengine expressions; nothing here knows about YAML. The names below are
loaded on first use (``mechc.lazy_names``): a warm run imports the numeric submodules it needs
(``quaternion``: the initial state of a quaternion attitude) without symengine (45 ms).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_names import lazy_names

_WHERE = {
    "parallel_axis": "inertia",
    "principal_axes": "inertia",
    "shape_inertia": "inertia",
    "rigid_body_energy": "rigid_body_energy",
    "axis_angle": "rotation",
    "quaternion_from_matrix": "rotation",
    "skew": "rotation",
    "zyx": "rotation",
    "Body": "tree",
    "Frame": "tree",
    "Joint": "tree",
    "body_frames": "tree",
}

__all__ = sorted(_WHERE)

if TYPE_CHECKING:  # pragma: no cover
    from .inertia import parallel_axis as parallel_axis
    from .inertia import principal_axes as principal_axes
    from .inertia import shape_inertia as shape_inertia
    from .rigid_body_energy import rigid_body_energy as rigid_body_energy
    from .rotation import axis_angle as axis_angle
    from .rotation import quaternion_from_matrix as quaternion_from_matrix
    from .rotation import skew as skew
    from .rotation import zyx as zyx
    from .tree import Body as Body
    from .tree import Frame as Frame
    from .tree import Joint as Joint
    from .tree import body_frames as body_frames

__getattr__, __dir__ = lazy_names(__name__, _WHERE)
