"""The steps of the structure-preserving methods, as real Python pasted into the driver module.

Each runs inside the fixed-step driver (:mod:`._fixed_step_driver`, which documents the
arguments and work arrays); ``known`` says that ``W[0]`` holds f(t, x) on entry, and no
step overwrites ``W[0]``.
"""

from __future__ import annotations

import math

from ..driver_source import address
from ._fixed_step_driver import newton_matrix, newton_update


def implicit_midpoint_step(rhs, gradient, structure, t, x, p, h, tol, n_coordinate, W, A, S, x_new, known):
    """y = x + h f(t + h/2, (x + y)/2) (Hairer–Lubich–Wanner, GNI I.1 and VI.3): symplectic, order 2."""
    n = x.shape[0]
    f0 = W[0]
    mid = W[1]
    fm = W[2]
    residual = W[3][:n]
    pert = W[4]
    fp = W[5]
    if not known:
        code = rhs(t, address(x), address(p), address(f0))
        if code != 0:
            return code
    code = newton_matrix(rhs, t, x, p, h, f0, pert, fp, A[:, :n])
    if code != 0:
        return code
    for i in range(n):
        x_new[i] = x[i] + h * f0[i]
    for _ in range(50):
        for i in range(n):
            mid[i] = 0.5 * (x[i] + x_new[i])
        code = rhs(t + 0.5 * h, address(mid), address(p), address(fm))
        if code != 0:
            return code
        for i in range(n):
            residual[i] = x_new[i] - x[i] - h * fm[i]
        code = newton_update(A[:, :n], residual, A[:, n : 2 * n], x_new, tol)
        if code != 1:
            return code
    return 8


def stormer_verlet_step(rhs, gradient, structure, t, x, p, h, tol, n_coordinate, W, A, S, x_new, known):
    """Störmer–Verlet for H = T(p) + V(q) (GNI I.1.4): p½ = p + h/2 ṗ(q); q' = q + h q̇(p½); p' = p½ + h/2 ṗ(q')."""
    n = x.shape[0]
    f0 = W[0]
    half = W[1]
    f = W[2]
    m = n_coordinate
    if not known:
        code = rhs(t, address(x), address(p), address(f0))
        if code != 0:
            return code
    for i in range(n):
        half[i] = x[i]
    for i in range(m, n):
        half[i] = x[i] + 0.5 * h * f0[i]
    code = rhs(t + 0.5 * h, address(half), address(p), address(f))
    if code != 0:
        return code
    for i in range(m):
        x_new[i] = x[i] + h * f[i]
    for i in range(m, n):
        x_new[i] = half[i]
    code = rhs(t + h, address(x_new), address(p), address(f))
    if code != 0:
        return code
    for i in range(m, n):
        x_new[i] += 0.5 * h * f[i]
    return 0


def discrete_gradient_step(rhs, gradient, structure, t, x, p, h, tol, n_coordinate, W, A, S, x_new, known):
    """Average vector field: y = x + h [S(x̄) ∫₀¹ ∇H(x + s(y − x)) ds + f(t + h/2, x̄)], x̄ = (x + y)/2.

    The integral is 3-point Gauss–Legendre, exact when ∇H is a polynomial of degree <= 5
    along the segment (H of degree <= 6); then H(y) − H(x) = h ḡᵀ(S ḡ + f) = h(ḡᵀf − ḡᵀRḡ)
    exactly (McLachlan–Quispel–Robidoux 1999; Celledoni et al. 2012 for port-Hamiltonian).
    ``structure`` writes S = J − R row by row into ``S[:n²]`` and f into ``S[n²:]``.
    """
    n = x.shape[0]
    f0 = W[0]
    point = W[1]
    grad = W[2]
    gbar = W[3]
    residual = W[4][:n]
    pert = W[5]
    fp = W[6]
    if not known:
        code = rhs(t, address(x), address(p), address(f0))
        if code != 0:
            return code
    code = newton_matrix(rhs, t, x, p, h, f0, pert, fp, A[:, :n])
    if code != 0:
        return code
    for i in range(n):
        x_new[i] = x[i] + h * f0[i]
    offset = math.sqrt(15.0) / 10.0
    for _ in range(50):
        for i in range(n):
            point[i] = 0.5 * (x[i] + x_new[i])
            gbar[i] = 0.0
        code = structure(t + 0.5 * h, address(point), address(p), address(S))
        if code != 0:
            return code
        for k in range(3):
            c = 0.5 - offset if k == 0 else (0.5 if k == 1 else 0.5 + offset)
            w = 8.0 / 18.0 if k == 1 else 5.0 / 18.0
            for i in range(n):
                point[i] = x[i] + c * (x_new[i] - x[i])
            code = gradient(t + 0.5 * h, address(point), address(p), address(grad))
            if code != 0:
                return code
            for i in range(n):
                gbar[i] += w * grad[i]
        for i in range(n):
            total = S[n * n + i]
            for j in range(n):
                total += S[i * n + j] * gbar[j]
            residual[i] = x_new[i] - x[i] - h * total
        code = newton_update(A[:, :n], residual, A[:, n : 2 * n], x_new, tol)
        if code != 1:
            return code
    return 8
