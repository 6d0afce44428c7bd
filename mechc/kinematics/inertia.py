"""Inertia matrices (notes §3.4–3.5): parallel axis theorem, principal axes, shapes.

The inertia matrix about a point is I = ∫ (rᵀr 𝟙 − r rᵀ) dm (eqs. 3.35–3.36): the
diagonal holds the moments, the off-diagonal entries the negated products of
inertia I_xy = ∫ x y dm.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
import symengine as se

from ._linear import Matrix
from .rotation import skew

SHAPES = ("box", "cylinder", "sphere", "rod", "point")
_AXIS_INDEX = {"x": 0, "y": 1, "z": 2}


def inertia_matrix(moments: Sequence, products: Sequence = (0, 0, 0)) -> Matrix:
    """I from the moments (I_xx, I_yy, I_zz) and products (I_xy, I_xz, I_yz) of eq. 3.36."""
    (xx, yy, zz), (xy, xz, yz) = moments, products
    return ((xx, -xy, -xz), (-xy, yy, -yz), (-xz, -yz, zz))


def parallel_axis(inertia_c: Sequence, mass, r_c_from_b: Sequence) -> Matrix:
    """I_B = I_C − m S²(r_{C/B}) (eq. 3.42), symbolic or numeric.

    −S²(r) = rᵀr 𝟙 − r rᵀ, so the moments grow with the distance from C; the notes print
    the bracket of (3.42) as rᵀr 𝟙 + r rᵀ, a sign slip (check: r = (d, 0, 0) must leave
    I_xx unchanged).
    """
    S = skew(r_c_from_b)
    return tuple(
        tuple(inertia_c[i][j] - mass * sum((S[i][k] * S[k][j] for k in range(3)), se.Integer(0)) for j in range(3))
        for i in range(3)
    )  # type: ignore[return-value]


def centre_of_mass_inertia(inertia_b: Sequence, mass, r_c_from_b: Sequence) -> Matrix:
    """I_C from I_B: eq. 3.42 solved for I_C (I_C = I_B + m S²(r_{C/B}))."""
    S = skew(r_c_from_b)
    return tuple(
        tuple(inertia_b[i][j] + mass * sum((S[i][k] * S[k][j] for k in range(3)), se.Integer(0)) for j in range(3))
        for i in range(3)
    )  # type: ignore[return-value]


def principal_axes(inertia: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Principal moments (ascending) and axes (columns) of a numeric inertia matrix (eqs. 3.43–3.44).

    I = V diag(λ) Vᵀ with V orthogonal, det V = +1 (a right-handed principal basis).
    """
    moments, axes = np.linalg.eigh(np.asarray(inertia, dtype=np.float64))
    if np.linalg.det(axes) < 0:
        axes[:, -1] = -axes[:, -1]
    return moments, axes


def shape_inertia(kind: str, mass, dimensions: dict) -> Matrix:
    """Inertia about the centre of a uniform solid ``kind`` (centred at its centre of mass).

    box {size: [a, b, c]}: m/12 (b²+c², a²+c², a²+b²); cylinder {radius r, length h, axis}:
    m r²/2 about the axis, m (3r² + h²)/12 across it; sphere {radius r}: 2 m r²/5;
    rod {length L, axis}: a thin rod, m L²/12 across it, 0 along it; point: 0.
    """
    zero = se.Integer(0)
    if kind == "box":
        a, b, c = dimensions["size"]
        moments = [mass * (b**2 + c**2) / 12, mass * (a**2 + c**2) / 12, mass * (a**2 + b**2) / 12]
    elif kind == "sphere":
        r = dimensions["radius"]
        moments = [se.Rational(2, 5) * mass * r**2] * 3
    elif kind in ("cylinder", "rod"):
        r = dimensions.get("radius", zero) if kind == "cylinder" else zero
        h = dimensions["length"]
        along = mass * r**2 / 2
        across = mass * (3 * r**2 + h**2) / 12
        moments = [across] * 3
        moments[_AXIS_INDEX[dimensions.get("axis", "z" if kind == "cylinder" else "x")]] = along
    else:
        moments = [zero] * 3
    return inertia_matrix(moments)
