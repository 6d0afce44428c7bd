"""A tree of bodies as single-axis joint nodes in world-aligned spatial coordinates, parents first.

Coordinates: each joint's spatial vectors are taken at its origin with the world's axes,
so that the transform from a parent to a child is a translation r (in world axes) and no
rotation is applied along the passes; the rotations enter once per body, in S_i and I_i.

Free and planar joints become chains of single-axis joints through massless frames:
free = translations x, y, z, then rotations about z (ψ), y (θ), x (φ) (ZYX, eq. 2.64),
planar = translations x, y, then the rotation about z, as ``kinematics/tree.py`` places
them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import symengine as se

from ..kinematics._linear import IDENTITY, ZERO, ZERO_VECTOR, add, mat_mul, mat_vec, transpose
from ..kinematics.rotation import skew
from ..kinematics.tree import Body, ChainRotation, parents_first
from .named_steps import Recorder
from .spatial_algebra import block_matrix

_X, _Y, _Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)


@dataclass(frozen=True)
class JointNode:
    """One single-axis (or fixed) joint and what it carries, in world-aligned axes at its origin.

    ``origin``: the node origin minus the parent node's, in world axes (the only transform
    between nodes is this translation); ``axis``: S, None for a fixed joint; ``inertia``: the
    6×6 spatial inertia about the node origin in world axes, None when massless."""

    parent: int | None
    origin: tuple
    axis: tuple | None
    coordinate: int | None  # index into q
    inertia: tuple | None
    # the body's mass, centre of mass (from the node origin) and I_C, in world axes: for T
    mass: Any = None
    centre: tuple | None = None
    inertia_c: tuple | None = None


def tree_nodes(record: Recorder, bodies: Sequence[Body], coordinates: Sequence, time) -> list[JointNode] | None:
    """The bodies as single-axis nodes, parents first; None when a joint does not move on one
    coordinate of its own (prescribed motion, a coordinate shared or unused) or a placement or
    mass property moves (depends on q or t)."""
    index = {q: k for k, q in enumerate(coordinates)}
    moving = set(coordinates) | {time}
    used: set[int] = set()
    for body in bodies:
        constants = (*body.offset, *(e for row in body.orientation for e in row), body.mass, *body.centre_of_mass,
                     *(e for row in body.inertia for e in row))  # fmt: skip
        if any(isinstance(c, se.Basic) and moving & c.free_symbols for c in constants):
            return None
        for c in body.joint.coordinates:
            if c not in index or index[c] in used:
                return None
            used.add(index[c])
    if len(used) != len(coordinates):
        return None
    nodes: list[JointNode] = []
    frames: list[ChainRotation] = []
    last: dict[str | None, int | None] = {None: None}  # body -> its last node
    for body in parents_first(bodies):
        last[body.name] = _add_body(record, nodes, frames, last[body.parent], body, index)
    return nodes


def _add_body(record, nodes: list[JointNode], frames: list, parent: int | None, body: Body, index: dict) -> int:
    joint = body.joint
    q = [index[c] for c in joint.coordinates]
    coords = joint.coordinates
    if joint.kind == "revolute":
        chain = [("revolute", joint.axis, coords[0], q[0])]
    elif joint.kind == "prismatic":
        chain = [("prismatic", joint.axis, coords[0], q[0])]
    elif joint.kind == "planar":
        chain = [("prismatic", _X, coords[0], q[0]), ("prismatic", _Y, coords[1], q[1]), ("revolute", _Z, coords[2], q[2])]
    elif joint.kind == "free":
        x, y, z, phi, theta, psi = coords
        chain = [("prismatic", _X, x, q[0]), ("prismatic", _Y, y, q[1]), ("prismatic", _Z, z, q[2]),
                 ("revolute", _Z, psi, q[5]), ("revolute", _Y, theta, q[4]), ("revolute", _X, phi, q[3])]  # fmt: skip
    else:  # fixed
        chain = [("fixed", None, None, None)]
    for k, (kind, axis, value, coordinate) in enumerate(chain):
        above = frames[parent] if parent is not None else ChainRotation(IDENTITY)
        offset = tuple(body.offset) if k == 0 else ZERO_VECTOR
        # R_p R_o: the joint frame's axes in the world (named, so that products stay short)
        placed = _named(record, above.then_matrix(body.orientation)) if k == 0 else above
        placed_matrix = record.matrix(placed.matrix())
        parent_matrix = record.matrix(above.matrix())
        unit = tuple(se.Integer(a) if isinstance(a, int) else a for a in axis) if axis is not None else None
        shift = mat_vec(parent_matrix, offset)
        rotation = placed
        if kind == "revolute":
            rotation = _named(record, placed.then_axis(axis, value))
            motion = record.vector(mat_vec(placed_matrix, unit)) + ZERO_VECTOR
        elif kind == "prismatic":
            direction = record.vector(mat_vec(placed_matrix, unit))
            shift = add(shift, tuple(value * d for d in direction))
            motion = ZERO_VECTOR + direction
        else:
            motion = None
        frames.append(rotation)
        inertia = mass = centre = inertia_c = None
        if k == len(chain) - 1:
            R = record.matrix(rotation.matrix())
            mass, centre, inertia_c = body.mass, mat_vec(R, body.centre_of_mass), mat_mul(R, mat_mul(body.inertia, transpose(R)))
            inertia = _spatial_inertia(record, mass, centre, inertia_c)
        nodes.append(JointNode(parent, record.vector(shift), motion, coordinate, inertia, mass, centre, inertia_c))
        parent = len(nodes) - 1
    return parent


def _named(record, rotation: ChainRotation) -> ChainRotation:
    """``rotation`` with its folded product named, so that the next product is of named entries
    (a chain of k rotations about different axes stays k small products, not one deep one)."""
    return ChainRotation(record.matrix(rotation.folded), rotation.axis, rotation.angle)


def _spatial_inertia(record, mass, centre, inertia_c) -> tuple | None:
    """[[I_C − m c×c×, m c×], [−m c×, m 1]] about the node origin (Featherstone eq. 2.63)."""
    if mass == ZERO and all(e == ZERO for row in inertia_c for e in row):
        return None
    cx = skew(record.vector(centre))
    m_cx = tuple(tuple(record(mass * e) for e in row) for row in cx)
    rot = tuple(tuple(inertia_c[i][j] - sum((m_cx[i][k] * cx[k][j] for k in range(3)), ZERO) for j in range(3)) for i in range(3))
    mass_block = tuple(tuple(mass if i == j else ZERO for j in range(3)) for i in range(3))
    return block_matrix(record.symmetric(rot), m_cx, transpose(m_cx), mass_block)
