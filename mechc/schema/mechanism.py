"""The validated rigid-body sections: a :class:`Mechanism` of bodies on joints, points and loads.

The declarations hold the sections as written, every expression parsed (parents before
children); ``bodies_section.py`` reads and checks them. ``JOINT_COORDINATES`` is the number
of coordinates of each joint type; a spherical joint, and a free joint with a quaternion
attitude, have states of their own (``<body>_qw..qz``, ``<body>_wx..wz``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..expr import Expression

WORLD = "world"
JOINT_COORDINATES = {"revolute": 1, "prismatic": 1, "fixed": 0, "free": 6, "planar": 3, "spherical": 0}
QUATERNION_SUFFIXES = ("qw", "qx", "qy", "qz")
ANGULAR_VELOCITY_SUFFIXES = ("wx", "wy", "wz")
POINT_SUFFIXES = ("x", "y", "z", "vx", "vy", "vz")
ACCELERATION_SUFFIXES = ("ax", "ay", "az")


Axis = tuple[Any, Any, Any]
"""Three components, each a float or an ``Expression`` of the parameters."""


def has_spherical_joint(data) -> bool:
    """Whether the file has a body on a spherical joint: its states are its own, so no coordinate is needed."""
    bodies = data.get("bodies") if isinstance(data, dict) else None
    return isinstance(bodies, dict) and any(
        isinstance(b, dict) and isinstance(b.get("joint"), dict) and b["joint"].get("type") == "spherical"
        for b in bodies.values())  # fmt: skip


@dataclass(frozen=True)
class JointDecl:
    """``attitude`` is "quaternion" for a spherical joint and a quaternion free joint (states of their own,
    initial values in ``initial``: "quaternion" or "zyx" -> 4 or 3, "angular_velocity" -> 3 floats or
    Expressions of the parameters), "euler_zyx" for a free joint on six coordinates, None otherwise."""

    kind: str
    axis: Axis | None
    coordinates: tuple[Expression, ...]
    attitude: str | None = None
    initial: tuple = ()  # ((key, values), ...)

    def state_names(self, body: str) -> tuple[str, ...]:
        """The states of a quaternion attitude: ``<body>_qw..qz`` then ``<body>_wx..wz`` (empty otherwise)."""
        if self.attitude != "quaternion":
            return ()
        return tuple(f"{body}_{s}" for s in QUATERNION_SUFFIXES + ANGULAR_VELOCITY_SUFFIXES)


@dataclass(frozen=True)
class ShapeDecl:
    kind: str
    dimensions: dict  # size -> tuple[Expression], radius/length -> Expression, axis -> str


@dataclass(frozen=True)
class BodyDecl:
    """One body as written; ``inertia`` is (about, 3x3 Expressions), "shape", or None (a point mass)."""

    name: str
    parent: str | None
    joint: JointDecl
    offset: tuple | None
    orientation_axis: Axis | None
    orientation_angle: Expression | None
    orientation_zyx: tuple | None
    mass: Expression
    centre_of_mass: tuple | None
    inertia: Any
    shape: ShapeDecl | None


@dataclass(frozen=True)
class PointDecl:
    name: str
    body: str
    position: tuple | None
    frame: str | None
    acceleration: bool

    @property
    def output_names(self) -> tuple[str, ...]:
        suffixes = POINT_SUFFIXES + (ACCELERATION_SUFFIXES if self.acceleration else ())
        return tuple(f"{self.name}_{s}" for s in suffixes)


@dataclass(frozen=True)
class LoadDecl:
    name: str
    body: str
    point: tuple | None
    force: tuple | None
    torque: tuple | None
    frame: str


@dataclass(frozen=True)
class Mechanism:
    """The validated ``bodies``, ``gravity``, ``points`` and ``loads`` (parents before children)."""

    bodies: tuple[BodyDecl, ...]
    gravity: tuple | None
    points: tuple[PointDecl, ...] = field(default_factory=tuple)
    loads: tuple[LoadDecl, ...] = field(default_factory=tuple)
