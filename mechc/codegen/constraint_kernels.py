"""Kernels of the constraints: residuals, Jacobian G, and the projection onto the manifold.

A model with constraints defines the kernel ``project(t, x, p, out) -> int``
(:mod:`mechc.codegen.kernel_abi`; ``out`` is unused) that

1. moves q onto f(q, t) = 0 (holonomic rows) by Gauss–Newton with the minimum-norm step
   Δq = −G_hᵀ (G_h G_hᵀ)⁻¹ f, up to ``PROJECTION_ITERATIONS`` times (quadratic
   convergence: two or three iterations reach round-off from the drift of one step);
2. moves q̇ onto G q̇ + G_t = 0 (every row, eq. 4.4) with the minimum-norm step
   Δq̇ = −Gᵀ (G Gᵀ)⁻¹ (G q̇ + G_t), one linear solve.

It returns 6 (singular constraints) when G Gᵀ is singular. ``constraint_residuals`` and
``constraint_jacobian`` are also emitted as plain numpy (no JIT) for the checks at the
initial state (``mechc.derive.constraint_checks``).
"""

from __future__ import annotations

from ..derive import EquationsOfMotion
from .kernels import KERNEL_DECORATOR, _KernelWriter, _quietly

PROJECTION_ITERATIONS = 6
# Stop Gauss–Newton when every holonomic residual is below this (relative to 1 + |q|).
PROJECTION_TOLERANCE = 1e-15

PROJECT = f'''
def project(t, x, p, out):
    """Project q onto f(q, t) = 0 and then q_dot onto G q_dot + G_t = 0; 0, or 6 if G Gᵀ is singular."""
    n = N_COORDINATE
    m = N_CONSTRAINT
    h = HOLONOMIC_ROWS.shape[0]
    position = np.empty(max(h, 1))
    velocity = np.empty(m)
    G = np.empty((m, n))
    if h > 0:
        for _ in range({PROJECTION_ITERATIONS}):
            constraint_residuals_jit(t, x, p, position, velocity)
            size = 0.0
            worst = 0.0
            for i in range(n):
                size = max(size, abs(x[i]))
            for a in range(h):
                worst = max(worst, abs(position[a]))
            if worst <= {PROJECTION_TOLERANCE!r} * (1.0 + size):
                break
            constraint_jacobian_jit(t, x, p, G)
            A = np.empty((h, h))
            for a in range(h):
                for b in range(h):
                    s = 0.0
                    for i in range(n):
                        s += G[HOLONOMIC_ROWS[a], i] * G[HOLONOMIC_ROWS[b], i]
                    A[a, b] = s
            mu = position[:h].copy()
            status = _solve_general(A, mu)
            if status != 0:
                return status
            for i in range(n):
                for a in range(h):
                    x[i] -= G[HOLONOMIC_ROWS[a], i] * mu[a]
    constraint_residuals_jit(t, x, p, position, velocity)
    constraint_jacobian_jit(t, x, p, G)
    A = np.empty((m, m))
    for a in range(m):
        for b in range(m):
            s = 0.0
            for i in range(n):
                s += G[a, i] * G[b, i]
            A[a, b] = s
    status = _solve_general(A, velocity)
    if status != 0:
        return status
    for i in range(n):
        for a in range(m):
            x[n + i] -= G[a, i] * velocity[a]
    return 0
'''


def constraint_sources(eom: EquationsOfMotion) -> str:
    """Constants and kernels of the constraints of ``eom`` (only ``N_CONSTRAINT = 0`` when there are none)."""
    rows = eom.constraints
    if rows is None:
        return "N_CONSTRAINT = 0\n"
    constants = [
        f"N_CONSTRAINT = {len(rows.names)}",
        f"N_COORDINATE = {len(eom.coordinate_names)}",
        f"CONSTRAINT_NAMES = {rows.names!r}",
        f"CONSTRAINT_KINDS = {rows.kinds!r}",
        f"HOLONOMIC_ROWS = np.array({list(rows.holonomic_rows)!r}, dtype=np.int64)",
    ]
    parts = ["\n".join(constants)]
    for name, arrays, decorator in (("", True, None), ("_jit", False, KERNEL_DECORATOR)):
        parts.append(_residuals(eom, name, arrays, decorator))
        parts.append(_jacobian(eom, name, arrays, decorator))
    parts.append(PROJECT.strip("\n"))
    return "\n\n\n".join(parts) + "\n"


def _residuals(eom: EquationsOfMotion, suffix: str, arrays: bool, decorator: str | None) -> str:
    """``constraint_residuals(t, x, p, position, velocity)``: f of the holonomic rows, g of every row."""
    rows = eom.constraints
    holonomic = [rows.position_residuals[k] for k in rows.holonomic_rows]
    lines, results = _KernelWriter(eom, arrays=arrays).body(holonomic + list(rows.velocity_residuals))
    body = list(lines)
    body += [f"    position[{a}] = {value}" for a, value in enumerate(results[: len(holonomic)])]
    body += [f"    velocity[{k}] = {value}" for k, value in enumerate(results[len(holonomic) :])]
    return _function(f"constraint_residuals{suffix}(t, x, p, position, velocity)", body, arrays, decorator)


def _jacobian(eom: EquationsOfMotion, suffix: str, arrays: bool, decorator: str | None) -> str:
    """``constraint_jacobian(t, x, p, out)``: G, one row per constraint (eqs. 4.4, 4.88)."""
    rows = eom.constraints
    n = len(eom.coordinate_names)
    entries = [rows.jacobian[k][i] for k in range(len(rows.names)) for i in range(n)]
    lines, results = _KernelWriter(eom, arrays=arrays).body(entries)
    body = list(lines) + [f"    out[{e // n}, {e % n}] = {value}" for e, value in enumerate(results)]
    return _function(f"constraint_jacobian{suffix}(t, x, p, out)", body, arrays, decorator)


def _function(signature: str, body: list[str], arrays: bool, decorator: str | None) -> str:
    if arrays:  # plain numpy, for the checks at the initial state: inf and NaN are reported there
        body = _quietly(body)
    head = [decorator] if decorator else []
    return "\n".join(head + [f"def {signature}:", *body, "    return None"])
