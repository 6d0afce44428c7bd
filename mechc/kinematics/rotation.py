"""Rotation matrices (notes §2.8–2.10): skew operator, rotation formula, ZYX Euler angles.

``R`` maps coordinates in the rotated basis {b} to the reference basis {a}:
u^a = R_b^a u^b (eq. 2.63/2.65). Functions take symengine expressions (or numbers)
and return tuples of symengine expressions; ``quaternion_from_matrix`` is numeric.
"""

from __future__ import annotations

from typing import Sequence

import symengine as se

from ..log.quaternion_arrays import quaternion_from_matrix as quaternion_from_matrix  # numeric, kept here too
from ._linear import IDENTITY, Matrix, Vector, basic, mat_mul

_AXES = {(1, 0, 0): "x", (0, 1, 0): "y", (0, 0, 1): "z"}


def skew(v: Sequence) -> Matrix:
    """S(v) with S(v) u = v × u (eq. 2.7)."""
    x, y, z = v
    zero = se.Integer(0)
    return ((zero, -z, y), (z, zero, -x), (-y, x, zero))


def axis_angle(axis: Sequence, angle) -> Matrix:
    """The rotation formula R(n, μ) = (1 − cos μ) n nᵀ + cos μ I + sin μ S(n) (eq. 2.56), n a unit vector.

    Coordinate axes give the single-axis matrices (2.57)–(2.59) exactly (no zero terms).
    """
    n = tuple(basic(c) for c in axis)
    c, s = se.cos(angle), se.sin(angle)
    S = skew(n)
    return tuple(
        tuple((1 - c) * n[i] * n[j] + (c if i == j else 0) + s * S[i][j] for j in range(3)) for i in range(3)
    )  # type: ignore[return-value]


def rotation_x(phi) -> Matrix:
    """R_{x,φ} (eq. 2.59)."""
    c, s = se.cos(phi), se.sin(phi)
    one, zero = se.Integer(1), se.Integer(0)
    return ((one, zero, zero), (zero, c, -s), (zero, s, c))


def rotation_y(theta) -> Matrix:
    """R_{y,θ} (eq. 2.58)."""
    c, s = se.cos(theta), se.sin(theta)
    one, zero = se.Integer(1), se.Integer(0)
    return ((c, zero, s), (zero, one, zero), (-s, zero, c))


def rotation_z(psi) -> Matrix:
    """R_{z,ψ} (eq. 2.57)."""
    c, s = se.cos(psi), se.sin(psi)
    one, zero = se.Integer(1), se.Integer(0)
    return ((c, -s, zero), (s, c, zero), (zero, zero, one))


def zyx(phi, theta, psi) -> Matrix:
    """R_b^a = R_{z,ψ} R_{y,θ} R_{x,φ} for the ZYX Euler angles Θ = (φ, θ, ψ) (eqs. 2.61–2.64)."""
    return mat_mul(mat_mul(rotation_z(psi), rotation_y(theta)), rotation_x(phi))


def about_axis(axis: Sequence, angle) -> Matrix:
    """R(n, μ): the single-axis matrix for a coordinate axis, else the rotation formula (2.56)."""
    key = tuple(int(c) if float(c).is_integer() else None for c in axis) if _is_number_vector(axis) else None
    if key is not None and None in key:  # not a coordinate axis, e.g. (0, 1, 1)/√2
        key = None
    single = {"x": rotation_x, "y": rotation_y, "z": rotation_z}
    if key in _AXES:
        return single[_AXES[key]](angle)
    if key is not None and tuple(-k for k in key) in _AXES:
        return single[_AXES[tuple(-k for k in key)]](-angle)
    return axis_angle(axis, angle)


def _is_number_vector(axis: Sequence) -> bool:
    try:
        [float(c) for c in axis]
    except (TypeError, RuntimeError):
        return False
    return True


def identity() -> Matrix:
    return IDENTITY


