"""What the 3D view draws of each body, in the body's own frame, from its declaration in the model.

A body's solid shape (box, sphere, cylinder, rod as a capsule of radius ``ROD_RADIUS`` × its
length; a `point` shape is a marker) sits at its centre of mass; its links are segments from its
joint (the body frame's origin) to each child's joint and to each of its points. Every number is
the model's expression evaluated at the run's parameter values (0 where it cannot be).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from ..expr import evaluate

ROD_RADIUS = 0.035  # × length: a rod shape's radius (it has none of its own)


def link_segments(mechanism: Any, body_name: str, values: Mapping[str, float]) -> list[np.ndarray]:
    """Segments in the body frame from its joint (the origin) to each child's joint and each of its points."""
    ends = [joint_position(child, values) for child in mechanism.bodies if child.parent == body_name]
    ends += [[number_of(e, values) for e in point.position] if point.position else [0.0, 0.0, 0.0]
             for point in mechanism.points if point.body == body_name]  # fmt: skip
    unique = list(dict.fromkeys(tuple(end) for end in ends))  # a point at a child's joint: one segment
    return [np.array([[0.0, 0.0, 0.0], end], dtype=np.float64) for end in unique]


def joint_position(body: Any, values: Mapping[str, float]) -> list[float]:
    """Where the body's joint sits in its parent's frame (``offset``, default 0)."""
    return [number_of(e, values) for e in body.offset] if body.offset else [0.0, 0.0, 0.0]


def segment_length(segment: np.ndarray) -> float:
    """The length of a segment (its two ends as rows)."""
    return float(np.linalg.norm(segment[1] - segment[0]))


def number_of(expression, values, default=0.0) -> float:
    """The model expression's value at ``values``, or ``default`` where it cannot be evaluated."""
    try:
        return float(evaluate(expression, values))
    except (KeyError, ValueError, ArithmeticError, TypeError):
        return default


def centre_of_mass(body, values) -> list[float]:
    """The body's centre of mass in its own frame (default the origin)."""
    return [number_of(e, values) for e in body.centre_of_mass] if body.centre_of_mass else [0.0, 0.0, 0.0]


def shape_reach(body, values) -> float:
    """How far the body's shape reaches from its centre of mass (0 without a shape)."""
    if body.shape is None:
        return 0.0
    dims, kind = body.shape.dimensions, body.shape.kind
    if kind == "box":
        return 0.5 * math.hypot(*(number_of(e, values) for e in dims["size"]))
    if kind == "sphere":
        return number_of(dims["radius"], values)
    if kind == "cylinder":
        return math.hypot(number_of(dims["radius"], values), number_of(dims["length"], values) / 2)
    if kind == "rod":
        return number_of(dims["length"], values) * (0.5 + ROD_RADIUS)
    return 0.0


_TURN_TO = {"x": ([0, 1, 0], 90.0), "y": ([1, 0, 0], -90.0), "z": ([0, 0, 1], 0.0)}  # +z onto the shape's axis


def solid_shape(rr, body, values, colour):
    """The body's shape, solid, in its colour; None without one (a `point` shape is a marker)."""
    if body.shape is None:
        return None
    centre = centre_of_mass(body, values)
    dims, kind = body.shape.dimensions, body.shape.kind
    if kind == "box":
        half = [[number_of(e, values) / 2 for e in dims["size"]]]
        return rr.Boxes3D(half_sizes=half, centers=[centre], fill_mode="solid", colors=[colour])
    if kind == "sphere":
        r = number_of(dims["radius"], values)
        return rr.Ellipsoids3D(half_sizes=[[r, r, r]], centers=[centre], fill_mode="solid", colors=[colour])
    if kind in ("cylinder", "rod"):
        length = number_of(dims["length"], values)
        axis, degrees = _TURN_TO[dims.get("axis") or ("x" if kind == "rod" else "z")]
        turn = rr.RotationAxisAngle(axis=axis, degrees=degrees)
        if kind == "cylinder":
            radius = number_of(dims["radius"], values)
            return rr.Cylinders3D(lengths=[length], radii=[radius], centers=[centre], rotation_axis_angles=[turn],
                                  fill_mode="solid", colors=[colour])  # fmt: skip
        # A capsule runs +z from its translation: start half a length behind the centre, along the axis.
        direction = np.zeros(3)
        direction["xyz".index(dims.get("axis") or "x")] = 1.0
        start = np.asarray(centre) - direction * length / 2
        return rr.Capsules3D(lengths=[length], radii=[ROD_RADIUS * max(length, 1e-3)], translations=[start],
                             rotation_axis_angles=[turn], fill_mode="solid", colors=[colour])  # fmt: skip
    return rr.Points3D([centre], radii=0.03, colors=[colour])
