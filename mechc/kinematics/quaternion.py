"""Unit quaternions q = (w, x, y, z) for attitudes: rotation matrix, kinematics, conversions.

The notes give the Poisson kinematics Ṙ = R S(ω^b) (eq. 2.88) and the ZYX angles (2.61–2.64);
the quaternion form follows Stevens and Lewis (2003), sec. 1.3:

    R(q) = [[1 − 2(y² + z²), 2(xy − wz),     2(xz + wy)],
            [2(xy + wz),     1 − 2(x² + z²), 2(yz − wx)],
            [2(xz − wy),     2(yz + wx),     1 − 2(x² + y²)]]       (u^world = R u^body)
    q̇ = ½ q ⊗ (0, ω^b) = ½ Ξ(q) ω^b,
    Ξ(q) = [[−x, −y, −z], [w, −z, y], [z, w, −x], [−y, x, w]]

which keeps |q| constant (qᵀ Ξ(q) = 0) and gives Ṙ = R S(ω^b) on |q| = 1. Functions take
numbers or symengine expressions and return tuples; nothing here knows about YAML.
"""

from __future__ import annotations

import math
from typing import Sequence


def xi(q: Sequence) -> tuple:
    """Ξ(q) (4 × 3) of q̇ = ½ Ξ(q) ω^b: the quaternion product q ⊗ (0, ω) as a matrix."""
    w, x, y, z = q
    return ((-x, -y, -z), (w, -z, y), (z, w, -x), (-y, x, w))


def rotation(q: Sequence) -> tuple:
    """R(q) from the body to the reference frame for a unit quaternion (module docstring)."""
    w, x, y, z = q
    return (
        (1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
        (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
        (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)),
    )


def from_zyx(phi: float, theta: float, psi: float) -> tuple[float, float, float, float]:
    """The unit quaternion of R = R_z(ψ) R_y(θ) R_x(φ) (eq. 2.64), with w ≥ 0 at zero angles."""
    cf, sf = math.cos(phi / 2), math.sin(phi / 2)
    ct, st = math.cos(theta / 2), math.sin(theta / 2)
    cp, sp = math.cos(psi / 2), math.sin(psi / 2)
    return (cp * ct * cf + sp * st * sf, cp * ct * sf - sp * st * cf,
            cp * st * cf + sp * ct * sf, sp * ct * cf - cp * st * sf)  # fmt: skip


def normalised(q: Sequence[float]) -> tuple[float, float, float, float]:
    """q / |q|; raises ValueError for a quaternion of zero (or non-finite) norm."""
    norm = math.sqrt(sum(float(c) * float(c) for c in q))
    if not math.isfinite(norm) or norm == 0.0:
        raise ValueError("the quaternion has no direction (norm 0 or not finite)")
    return tuple(float(c) / norm for c in q)  # type: ignore[return-value]
