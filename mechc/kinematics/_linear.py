"""3-vectors and 3×3 matrices of symengine expressions as plain tuples.

Plain tuples keep every product unexpanded (symengine's ``DenseMatrix`` would do
the same arithmetic, but tuples make the sharing of sub-expressions explicit).
"""

from __future__ import annotations

from typing import Any, Sequence

import symengine as se

Vector = tuple[Any, Any, Any]
Matrix = tuple[Vector, Vector, Vector]

ZERO = se.Integer(0)
ONE = se.Integer(1)
IDENTITY: Matrix = ((ONE, ZERO, ZERO), (ZERO, ONE, ZERO), (ZERO, ZERO, ONE))
ZERO_VECTOR: Vector = (ZERO, ZERO, ZERO)


def basic(value):
    """A symengine number for a Python number (no text is ever converted); symengine objects pass."""
    if isinstance(value, se.Basic):
        return value
    return se.Integer(value) if isinstance(value, int) else se.Float(value)


def vector(values: Sequence) -> Vector:
    return tuple(basic(v) for v in values)  # type: ignore[return-value]


def add(u: Sequence, v: Sequence) -> Vector:
    return (u[0] + v[0], u[1] + v[1], u[2] + v[2])


def scale(c, v: Sequence) -> Vector:
    return (c * v[0], c * v[1], c * v[2])


def dot(u: Sequence, v: Sequence):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def cross(u: Sequence, v: Sequence) -> Vector:
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def mat_vec(A: Sequence, v: Sequence) -> Vector:
    return tuple(dot(row, v) for row in A)  # type: ignore[return-value]


def transpose(A: Sequence) -> Matrix:
    return tuple(tuple(A[j][i] for j in range(3)) for i in range(3))  # type: ignore[return-value]


def mat_mul(A: Sequence, B: Sequence) -> Matrix:
    Bt = transpose(B)
    return tuple(tuple(dot(row, column) for column in Bt) for row in A)  # type: ignore[return-value]


def is_identity(A: Sequence) -> bool:
    return all(A[i][j] == (ONE if i == j else ZERO) for i in range(3) for j in range(3))


def diff_vector(v: Sequence, symbol) -> Vector:
    return tuple(component.diff(symbol) for component in v)  # type: ignore[return-value]
