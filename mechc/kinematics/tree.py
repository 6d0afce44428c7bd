"""Frames down a tree of rigid bodies (notes §2.8–2.16): world poses and angular velocities.

Each body's frame sits at its joint. With the parent's world pose (R_p, r_p), the
joint placed at ``offset`` with constant orientation R_o in the parent frame, and
the joint's motion (R_j(q), d_j(q)):

    R = R_p R_o R_j,      r = r_p + R_p (offset + R_o d_j)                 (2.63, 2.101)
    ω^b = (R_o R_j)ᵀ ω_p^p + ω_j                                             (2.51, 2.81)

where ω_j is n q̇ for a revolute joint about n, E_d(Θ) Θ̇ for ZYX angles (2.85) and the
joint's own velocity states ω (body axes) for a quaternion attitude, R_j = R(q) (``quaternion.py``);
ω is kept in body coordinates so that T_rot = ½ ωᵀ I_C ω needs no R I Rᵀ (4.49).

Consecutive rotations about the same axis are merged before multiplying out,
R(n, a) R(n, b) = R(n, a + b), so a planar chain of n links has world rotations
R_z(θ1 + … + θk) instead of products with 2^k terms.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import symengine as se

from ._linear import IDENTITY, basic, ZERO, ZERO_VECTOR, Matrix, Vector, add, is_identity, mat_mul, mat_vec, scale, transpose
from .euler_rates import body_rate_matrix
from .quaternion import rotation as quaternion_rotation
from .rotation import about_axis

JOINT_TYPES = ("revolute", "prismatic", "fixed", "free", "planar", "spherical")
JOINT_COORDINATES = {"revolute": 1, "prismatic": 1, "fixed": 0, "free": 6, "planar": 3, "spherical": 0}


@dataclass(frozen=True)
class Joint:
    """How a body moves in its parent: ``kind`` in JOINT_TYPES; ``axis`` a numeric unit vector
    (revolute, prismatic); ``coordinates`` expressions of q and t: one for revolute and
    prismatic, (x, y, z, φ, θ, ψ) for free, (x, y, θ) for planar (in the joint's xy plane).

    A quaternion attitude (``spherical``, and ``free`` with coordinates (x, y, z)) has the state
    symbols ``quaternion`` (w, x, y, z) and ``angular_velocity`` ω of the body relative to its
    parent in body axes."""

    kind: str
    axis: tuple[float, float, float] | None = None
    coordinates: tuple[Any, ...] = ()
    quaternion: tuple[Any, ...] = ()
    angular_velocity: tuple[Any, ...] = ()


@dataclass(frozen=True)
class Body:
    """A rigid body; ``inertia`` is about the centre of mass in body coordinates."""

    name: str
    parent: str | None
    joint: Joint
    offset: Vector
    orientation: Matrix
    mass: Any
    centre_of_mass: Vector
    inertia: Matrix


@dataclass(frozen=True)
class Frame:
    """World pose (R, r) of a body frame and its angular velocity ω^b in body coordinates."""

    rotation: Matrix
    origin: Vector
    angular_velocity: Vector
    _rotation: "ChainRotation"


@dataclass(frozen=True)
class ChainRotation:
    """A product of rotations, ``folded`` · R(axis, angle), with the last single-axis factor
    kept open so that a following rotation about the same axis merges into it."""

    folded: Matrix
    axis: tuple[float, float, float] | None = None
    angle: Any = ZERO

    def then_axis(self, axis, angle) -> "ChainRotation":
        if self.axis is not None and axis == self.axis:
            return ChainRotation(self.folded, axis, self.angle + angle)
        return ChainRotation(self.matrix(), tuple(axis), angle)

    def then_matrix(self, matrix: Matrix) -> "ChainRotation":
        return self if is_identity(matrix) else ChainRotation(mat_mul(self.matrix(), matrix), None, ZERO)

    def matrix(self) -> Matrix:
        if self.axis is None:
            return self.folded
        single = about_axis(self.axis, self.angle)
        return single if is_identity(self.folded) else mat_mul(self.folded, single)


WORLD = Frame(IDENTITY, ZERO_VECTOR, ZERO_VECTOR, ChainRotation(IDENTITY))


def time_derivative(expression, coordinates: Sequence, rates: Sequence, time):
    """d/dt e(t, q) = Σ ∂e/∂q_i q̇_i + ∂e/∂t, differentiating only along the symbols e uses."""
    used = expression.free_symbols
    total = expression.diff(time) if time in used else ZERO
    for q, qd in zip(coordinates, rates):
        if q in used:
            total += expression.diff(q) * qd
    return total


def parents_first(bodies: Sequence[Body]) -> list[Body]:
    """``bodies`` (in any order) with every body after its parent."""
    ordered: list[Body] = []
    placed: set[str] = set()
    pending = list(bodies)
    while pending:
        ready = [b for b in pending if b.parent is None or b.parent in placed]
        if not ready:  # pragma: no cover - validation refuses cycles and unknown parents
            raise AssertionError(f"bodies without a path to the world: {[b.name for b in pending]}")
        for body in ready:
            ordered.append(body)
            placed.add(body.name)
            pending.remove(body)
    return ordered


def body_frames(bodies: Sequence[Body], coordinates, rates, time) -> dict[str, Frame]:
    """The frame of every body, parents before children (``bodies`` in any order)."""
    frames: dict[str, Frame] = {}
    for body in parents_first(bodies):
        parent = WORLD if body.parent is None else frames[body.parent]
        frames[body.name] = _child_frame(parent, body, coordinates, rates, time)
    return frames


def _child_frame(parent: Frame, body: Body, coordinates, rates, time) -> Frame:
    joint = body.joint
    rate = lambda e: time_derivative(basic(e), coordinates, rates, time)  # noqa: E731
    rotation = parent._rotation.then_matrix(body.orientation)
    origin = add(parent.origin, mat_vec(parent.rotation, body.offset))
    placed = rotation.matrix()  # R_p R_o: the joint frame in the world
    omega_joint = ZERO_VECTOR
    joint_rotation = IDENTITY
    if joint.kind == "revolute":
        (angle,) = joint.coordinates
        rotation = rotation.then_axis(joint.axis, angle)
        joint_rotation = about_axis(joint.axis, angle)
        omega_joint = scale(rate(angle), joint.axis)
    elif joint.kind == "prismatic":
        (distance,) = joint.coordinates
        origin = add(origin, mat_vec(placed, scale(distance, joint.axis)))
    elif joint.kind == "planar":
        x, y, angle = joint.coordinates
        origin = add(origin, mat_vec(placed, (x, y, ZERO)))
        rotation = rotation.then_axis((0, 0, 1), angle)
        joint_rotation = about_axis((0, 0, 1), angle)
        omega_joint = (ZERO, ZERO, rate(angle))
    elif joint.quaternion:
        if joint.kind == "free":
            origin = add(origin, mat_vec(placed, tuple(joint.coordinates)))
        joint_rotation = quaternion_rotation(joint.quaternion)
        rotation = rotation.then_matrix(joint_rotation)
        omega_joint = tuple(joint.angular_velocity)
    elif joint.kind == "free":
        x, y, z, phi, theta, psi = joint.coordinates
        origin = add(origin, mat_vec(placed, (x, y, z)))
        rotation = rotation.then_axis((0, 0, 1), psi).then_axis((0, 1, 0), theta).then_axis((1, 0, 0), phi)
        joint_rotation = mat_mul(mat_mul(about_axis((0, 0, 1), psi), about_axis((0, 1, 0), theta)),
                                 about_axis((1, 0, 0), phi))  # fmt: skip
        omega_joint = mat_vec(body_rate_matrix(phi, theta, psi), (rate(phi), rate(theta), rate(psi)))
    relative = mat_mul(body.orientation, joint_rotation)
    carried = parent.angular_velocity
    if any(w != ZERO for w in carried):
        carried = mat_vec(transpose(relative), carried)
    omega = add(carried, omega_joint)
    return Frame(rotation.matrix(), origin, omega, rotation)
