"""The matrices of a vehicle model in body-fixed velocities ν = (u, v, w, p, q, r) (notes §2.17, §3.7–3.8).

    M_RB = [[m 𝟙, −m S(r_C)], [m S(r_C), I_B]]                                    (3.79)
    C_RB(ν) = [[m S(ω), −m S(ω) S(r_C)], [m S(r_C) S(ω), −S(I_B ω)]]                (3.80)
    C_A(ν) = [[0, −S(A₁₁ν₁ + A₁₂ν₂)], [−S(A₁₁ν₁ + A₁₂ν₂), −S(A₂₁ν₁ + A₂₂ν₂)]]      (Fossen 2011, eq. 6.43)

with ν₁ = (u, v, w), ν₂ = ω = (p, q, r) and A the symmetric added mass M_A (3.85) in 3 × 3 blocks;
both C matrices are skew-symmetric for every ν, so νᵀ C(ν) ν = 0. The kinematics (2.117):

    η̇ = J(η) ν,  J = diag(R_b^n(Θ), T(Θ)),  T(Θ) = [[1, s_φ t_θ, c_φ t_θ], [0, c_φ, −s_φ], [0, s_φ/c_θ, c_φ/c_θ]]

and with a unit quaternion the attitude moves by q̇ = ½ Ξ(q) ω (``quaternion.py``). A vehicle with
fewer degrees of freedom (4-DOF surge–sway–roll–yaw, 3-DOF horizontal, Example 8) sets the other
velocities and angles to zero and keeps the rows and columns of its own (``restrict``).
Functions take symengine expressions (or numbers) and return tuples.
"""

from __future__ import annotations

from typing import Any, Sequence

import symengine as se

from .rotation import skew, zyx

Matrix6 = tuple[tuple[Any, ...], ...]


def _mat_vec(A: Sequence[Sequence], v: Sequence) -> tuple:
    return tuple(sum((a * x for a, x in zip(row, v)), se.Integer(0)) for row in A)


def _mat_mul(A, B) -> tuple:
    n, k, m = len(A), len(B), len(B[0])
    return tuple(tuple(sum((A[i][j] * B[j][c] for j in range(k)), se.Integer(0)) for c in range(m)) for i in range(n))


def _blocks(a11, a12, a21, a22) -> Matrix6:
    return tuple(tuple(a11[i]) + tuple(a12[i]) for i in range(3)) + tuple(tuple(a21[i]) + tuple(a22[i]) for i in range(3))


def rigid_body_mass(m, r_c: Sequence, inertia_b: Sequence[Sequence]) -> Matrix6:
    """M_RB (3.79): symmetric, positive definite for m > 0 and a physical I_B."""
    S = skew(r_c)
    identity = tuple(tuple(m if i == j else se.Integer(0) for j in range(3)) for i in range(3))
    return _blocks(identity, tuple(tuple(-m * S[i][j] for j in range(3)) for i in range(3)),
                   tuple(tuple(m * S[i][j] for j in range(3)) for i in range(3)), inertia_b)  # fmt: skip


def rigid_body_coriolis(m, r_c: Sequence, inertia_b: Sequence[Sequence], nu: Sequence) -> Matrix6:
    """C_RB(ν) (3.80)."""
    omega = tuple(nu[3:])
    S_w, S_r = skew(omega), skew(r_c)
    S_wr, S_rw = _mat_mul(S_w, S_r), _mat_mul(S_r, S_w)
    S_Iw = skew(_mat_vec(inertia_b, omega))
    return _blocks(tuple(tuple(m * S_w[i][j] for j in range(3)) for i in range(3)),
                   tuple(tuple(-m * S_wr[i][j] for j in range(3)) for i in range(3)),
                   tuple(tuple(m * S_rw[i][j] for j in range(3)) for i in range(3)),
                   tuple(tuple(-S_Iw[i][j] for j in range(3)) for i in range(3)))  # fmt: skip


def added_mass_coriolis(added_mass: Sequence[Sequence], nu: Sequence) -> Matrix6:
    """C_A(ν) of the symmetric added mass A = M_A (3.85): the module docstring's formula."""
    a1 = _mat_vec(tuple(tuple(row[:3]) for row in added_mass[:3]), nu[:3])
    a2 = _mat_vec(tuple(tuple(row[3:]) for row in added_mass[:3]), nu[3:])
    b1 = _mat_vec(tuple(tuple(row[:3]) for row in added_mass[3:]), nu[:3])
    b2 = _mat_vec(tuple(tuple(row[3:]) for row in added_mass[3:]), nu[3:])
    S1 = skew(tuple(x + y for x, y in zip(a1, a2)))
    S2 = skew(tuple(x + y for x, y in zip(b1, b2)))
    zero = tuple((se.Integer(0),) * 3 for _ in range(3))
    neg = lambda S: tuple(tuple(-S[i][j] for j in range(3)) for i in range(3))  # noqa: E731
    return _blocks(zero, neg(S1), neg(S1), neg(S2))


def euler_rates_matrix(phi, theta) -> tuple:
    """T(Θ) of Θ̇ = T(Θ) ω (2.87, 2.117); singular at cos θ = 0."""
    s, c, t = se.sin(phi), se.cos(phi), se.tan(theta)
    one, zero = se.Integer(1), se.Integer(0)
    return ((one, s * t, c * t), (zero, c, -s), (zero, s / se.cos(theta), c / se.cos(theta)))


def euler_kinematics(angles: Sequence, nu: Sequence) -> tuple:
    """η̇ = J(η) ν (2.117) for η = (N, E, D, φ, θ, ψ): (ṗ^n, Θ̇)."""
    phi, theta, psi = angles
    R = zyx(phi, theta, psi)
    return _mat_vec(R, nu[:3]) + _mat_vec(euler_rates_matrix(phi, theta), nu[3:])


def zyx_of_quaternion(q: Sequence) -> tuple:
    """(φ, θ, ψ) of the unit quaternion q = (w, x, y, z), R(q) = R_z(ψ) R_y(θ) R_x(φ) (2.64).

    θ = asin(−R₃₁) with the argument clipped to [−1, 1] (rounding at |θ| = 90° never leaves the domain)."""
    w, x, y, z = q
    R31 = 2 * (x * z - w * y)
    sin_theta = se.Max(se.Integer(-1), se.Min(se.Integer(1), -R31))
    return (se.atan2(2 * (y * z + w * x), 1 - 2 * (x * x + y * y)), se.asin(sin_theta),
            se.atan2(2 * (x * y + w * z), 1 - 2 * (y * y + z * z)))  # fmt: skip


def restrict(matrix: Matrix6, axes: Sequence[int]) -> tuple:
    """The rows and columns ``axes`` of a 6 × 6 matrix (a vehicle with fewer degrees of freedom)."""
    return tuple(tuple(matrix[i][j] for j in axes) for i in axes)


def is_skew_symmetric(matrix: Sequence[Sequence]) -> bool:
    """C + Cᵀ = 0 identically (checked symbolically after expansion)."""
    n = len(matrix)
    return all(se.expand(matrix[i][j] + matrix[j][i]) == 0 for i in range(n) for j in range(i, n))
