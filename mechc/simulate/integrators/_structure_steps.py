"""The steps of the structure-preserving methods, as real Python pasted into generated modules.

Each is named ``_fs_step`` here and renamed per integrator by
:func:`._fixed_step_loop.fixed_step_loop_source`; work arrays: ``W`` (8, N) rows,
``A`` (N, 3N) = [Newton matrix | its working copy | S = J − R].
"""

from __future__ import annotations

import math

from ..loop_source import N_COORDINATE, N_STATE, hamiltonian_gradient, rhs, structure
from ._fixed_step_loop import newton_matrix, newton_update


def implicit_midpoint_step(t, x, p, h, tol, W, A, x_new):
    """y = x + h f(t + h/2, (x + y)/2) (Hairer–Lubich–Wanner, GNI I.1 and VI.3): symplectic, order 2."""
    f0 = W[0]
    mid = W[1]
    fm = W[2]
    residual = W[3]
    pert = W[4]
    fp = W[5]
    code = rhs(t, x, p, f0)
    if code != 0:
        return code
    code = newton_matrix(t, x, p, h, f0, pert, fp, A[:, :N_STATE])
    if code != 0:
        return code
    for i in range(N_STATE):
        x_new[i] = x[i] + h * f0[i]
    for _ in range(50):
        for i in range(N_STATE):
            mid[i] = 0.5 * (x[i] + x_new[i])
        code = rhs(t + 0.5 * h, mid, p, fm)
        if code != 0:
            return code
        for i in range(N_STATE):
            residual[i] = x_new[i] - x[i] - h * fm[i]
        code = newton_update(A[:, :N_STATE], residual, A[:, N_STATE : 2 * N_STATE], x_new, tol)
        if code != 1:
            return code
    return 8


def stormer_verlet_step(t, x, p, h, tol, W, A, x_new):
    """Störmer–Verlet for H = T(p) + V(q) (GNI I.1.4): p½ = p + h/2 ṗ(q); q' = q + h q̇(p½); p' = p½ + h/2 ṗ(q')."""
    f = W[0]
    half = W[1]
    n = N_COORDINATE
    code = rhs(t, x, p, f)
    if code != 0:
        return code
    for i in range(N_STATE):
        half[i] = x[i]
    for i in range(n, N_STATE):
        half[i] = x[i] + 0.5 * h * f[i]
    code = rhs(t + 0.5 * h, half, p, f)
    if code != 0:
        return code
    for i in range(n):
        x_new[i] = x[i] + h * f[i]
    for i in range(n, N_STATE):
        x_new[i] = half[i]
    code = rhs(t + h, x_new, p, f)
    if code != 0:
        return code
    for i in range(n, N_STATE):
        x_new[i] += 0.5 * h * f[i]
    return 0


def discrete_gradient_step(t, x, p, h, tol, W, A, x_new):
    """Average vector field: y = x + h [S(x̄) ∫₀¹ ∇H(x + s(y − x)) ds + f(t + h/2, x̄)], x̄ = (x + y)/2.

    The integral is 3-point Gauss–Legendre, exact when ∇H is a polynomial of degree <= 5
    along the segment (H of degree <= 6); then H(y) − H(x) = h ḡᵀ(S ḡ + f) = h(ḡᵀf − ḡᵀRḡ)
    exactly (McLachlan–Quispel–Robidoux 1999; Celledoni et al. 2012 for port-Hamiltonian).
    """
    f0 = W[0]
    point = W[1]
    grad = W[2]
    gbar = W[3]
    residual = W[4]
    pert = W[5]
    fp = W[6]
    force = W[7]
    S = A[:, 2 * N_STATE :]
    code = rhs(t, x, p, f0)
    if code != 0:
        return code
    code = newton_matrix(t, x, p, h, f0, pert, fp, A[:, :N_STATE])
    if code != 0:
        return code
    for i in range(N_STATE):
        x_new[i] = x[i] + h * f0[i]
    offset = math.sqrt(15.0) / 10.0
    for _ in range(50):
        for i in range(N_STATE):
            point[i] = 0.5 * (x[i] + x_new[i])
            gbar[i] = 0.0
        code = structure(t + 0.5 * h, point, p, S, force)
        if code != 0:
            return code
        for k in range(3):
            c = 0.5 - offset if k == 0 else (0.5 if k == 1 else 0.5 + offset)
            w = 8.0 / 18.0 if k == 1 else 5.0 / 18.0
            for i in range(N_STATE):
                point[i] = x[i] + c * (x_new[i] - x[i])
            code = hamiltonian_gradient(t + 0.5 * h, point, p, grad)
            if code != 0:
                return code
            for i in range(N_STATE):
                gbar[i] += w * grad[i]
        for i in range(N_STATE):
            total = force[i]
            for j in range(N_STATE):
                total += S[i, j] * gbar[j]
            residual[i] = x_new[i] - x[i] - h * total
        code = newton_update(A[:, :N_STATE], residual, A[:, N_STATE : 2 * N_STATE], x_new, tol)
        if code != 1:
            return code
    return 8
