"""Spatial (6-D) vector algebra in world-aligned axes, as in Featherstone, *Rigid Body Dynamics Algorithms* (2008).

Motion vectors are (ω; v) and force vectors (n; f), both taken at a node's origin; the only
transform between nodes is the translation r of the origin (no rotation), so X m is
(ω; v − r × ω), Xᵀ f is (n + r × f; f) and Xᵀ I X shifts the blocks of I by r (eq. 2.66
without rotation). Vectors and 6×6 matrices are plain tuples of symengine expressions, and
products skip exact zeros, so that the recursions' expressions stay short.
"""

from __future__ import annotations

from ..kinematics._linear import ZERO, add, cross, mat_mul, transpose
from ..kinematics.rotation import skew
from .named_steps import Recorder


def block_matrix(A, B, Bt, C) -> tuple:
    """The 6×6 matrix [[A, B], [Bt, C]] of four 3×3 blocks."""
    return tuple(tuple(A[i]) + tuple(B[i]) for i in range(3)) + tuple(tuple(Bt[i]) + tuple(C[i]) for i in range(3))


def motion_transform(r, m):
    """X m for the motion vector m = (ω; v) seen from a point r further on: (ω; v − r × ω)."""
    w, v = m[:3], m[3:]
    return tuple(w) + tuple(a - b for a, b in zip(v, cross(r, w)))


def force_to_parent(r, f):
    """Xᵀ f: the force (n; f) at the node origin, seen from the parent's origin: (n + r × f; f)."""
    return add(f[:3], cross(r, f[3:])) + tuple(f[3:])


def inertia_to_parent(record: Recorder, r, inertia):
    """Xᵀ I X for the shift r of the origin (Featherstone eq. 2.66 without rotation):
    B' = B + r× C, A' = A + r× Bᵀ − B' r×, C' = C."""
    A = [row[:3] for row in inertia[:3]]
    B = [row[3:] for row in inertia[:3]]
    C = [row[3:] for row in inertia[3:]]
    if all(c == ZERO for c in r):
        return inertia
    rx = skew(r)
    B_shift = tuple(tuple(record(e) for e in row) for row in matrix_sum(B, mat_mul(rx, C)))
    A_shift = matrix_sum(matrix_sum(A, mat_mul(rx, transpose(B))), _neg(mat_mul(B_shift, rx)))
    return block_matrix(A_shift, B_shift, transpose(B_shift), C)


def matrix_sum(P, Q):
    """P + Q, entry by entry."""
    return tuple(tuple(a + b for a, b in zip(p, q)) for p, q in zip(P, Q))


def _neg(P):
    return tuple(tuple(-a for a in p) for p in P)


def sum_all(own, incoming):
    """``own`` plus every matrix of ``incoming`` (a node's own inertia and its children's)."""
    total = own
    for extra in incoming:
        total = matrix_sum(total, extra)
    return total


def cross_motion(v, m):
    """v × m for motion vectors (Featherstone eq. 2.31)."""
    w, u = v[:3], v[3:]
    return cross(w, m[:3]) + add(cross(w, m[3:]), cross(u, m[:3]))


def cross_force(v, f):
    """v ×* f for a motion v and a force f (Featherstone eq. 2.32)."""
    w, u = v[:3], v[3:]
    return add(cross(w, f[:3]), cross(u, f[3:])) + cross(w, f[3:])


def mat6_vec(M, v):
    """M v for a 6×6 M, skipping exact zeros."""
    return tuple(sum((M[i][j] * v[j] for j in range(6) if M[i][j] != ZERO and v[j] != ZERO), ZERO) for i in range(6))


def dot6(u, v):
    """uᵀ v of 6-vectors, skipping exact zeros."""
    return sum((a * b for a, b in zip(u, v) if a != ZERO and b != ZERO), ZERO)
