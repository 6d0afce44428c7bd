"""Straight-line solves of small linear systems, as lines of generated source.

The right-hand side solves ``M a = f`` with an LDLᵀ factorisation, unrolled for systems of
at most ``LARGEST_UNROLLED_SOLVE`` unknowns (``solve_helpers``), and reports a mass matrix that
is not positive definite with code 5: LDLᵀ for a symmetric positive definite M, Doolittle LU
for an A whose symmetric part is positive definite, and the Schur complement for the saddle
point of a constrained solve (code 6 when the constraints are singular).
"""

from __future__ import annotations

from .solve_helpers import PIVOT_TOLERANCE, SINGULAR_CONSTRAINTS, SINGULAR_MASS_MATRIX


def unrolled_ldl_solve(n: int) -> list[str]:
    """LDLᵀ of the symmetric ``m_i_j`` (i ≥ j) and the solve of ``M u = f``, as straight-line code."""
    return _ldl("m", "l", "d", n, SINGULAR_MASS_MATRIX) + _ldl_solve("l", "d", n, lambda i: f"f_{i}", lambda i: f"u_{i}", "y")


def unrolled_lu_solve(n: int) -> list[str]:
    """Doolittle LU without pivoting of the full ``m_i_j`` and the solve of ``A u = f``, as straight-line code.

    For an A whose symmetric part is positive definite (``LinearSolve.positive_real``) every pivot
    is non-zero in exact arithmetic; one below round-off returns SINGULAR_MASS_MATRIX."""
    lines = []
    for j in range(n):
        for c in range(j, n):
            terms = "".join(f" - ll_{j}_{k}*lu_{k}_{c}" for k in range(j))
            lines.append(f"    lu_{j}_{c} = m_{j}_{c}{terms}")
        lines.append(f"    if not abs(lu_{j}_{j}) > {PIVOT_TOLERANCE!r} * abs(m_{j}_{j}):")
        lines.append(f"        return {SINGULAR_MASS_MATRIX}")
        for i in range(j + 1, n):
            terms = "".join(f" - ll_{i}_{k}*lu_{k}_{j}" for k in range(j))
            lines.append(f"    ll_{i}_{j} = (m_{i}_{j}{terms}) / lu_{j}_{j}")
    for i in range(n):
        terms = "".join(f" - ll_{i}_{k}*ly_{k}" for k in range(i))
        lines.append(f"    ly_{i} = f_{i}{terms}")
    for i in reversed(range(n)):
        terms = "".join(f" - lu_{i}_{k}*u_{k}" for k in range(i + 1, n))
        lines.append(f"    u_{i} = (ly_{i}{terms}) / lu_{i}_{i}")
    return lines


def _ldl(prefix_matrix: str, prefix_l: str, prefix_d: str, n: int, code: int) -> list[str]:
    """Straight-line LDLᵀ of the symmetric n×n ``<prefix_matrix>_i_j`` (i ≥ j); ``code`` on a bad pivot."""
    lines = []
    for j in range(n):
        terms = "".join(f" - {prefix_l}_{j}_{k}*{prefix_l}_{j}_{k}*{prefix_d}_{k}" for k in range(j))
        lines.append(f"    {prefix_d}_{j} = {prefix_matrix}_{j}_{j}{terms}")
        lines.append(f"    if not {prefix_d}_{j} > {PIVOT_TOLERANCE!r} * abs({prefix_matrix}_{j}_{j}):")
        lines.append(f"        return {code}")
        for i in range(j + 1, n):
            terms = "".join(f" - {prefix_l}_{i}_{k}*{prefix_l}_{j}_{k}*{prefix_d}_{k}" for k in range(j))
            lines.append(f"    {prefix_l}_{i}_{j} = ({prefix_matrix}_{i}_{j}{terms}) / {prefix_d}_{j}")
    return lines


def _ldl_solve(prefix_l: str, prefix_d: str, n: int, rhs, result, temporary: str) -> list[str]:
    """Straight-line solve with an LDLᵀ factor: ``result(i)`` = (L D Lᵀ)⁻¹ ``rhs(i)``."""
    lines = []
    for i in range(n):
        terms = "".join(f" - {prefix_l}_{i}_{k}*{temporary}_{k}" for k in range(i))
        lines.append(f"    {temporary}_{i} = {rhs(i)}{terms}")
    for i in reversed(range(n)):
        terms = "".join(f" - {prefix_l}_{k}_{i}*{result(k)}" for k in range(i + 1, n))
        lines.append(f"    {result(i)} = {temporary}_{i} / {prefix_d}_{i}{terms}")
    return lines


def unrolled_saddle_solve(n: int, m: int) -> list[str]:
    """[[M, −Gᵀ], [G, 0]] [q̈; λ] = [f; c] by the Schur complement, as straight-line code.

    M q̈ = f + Gᵀλ and G q̈ = c give S λ = c − G M⁻¹f with S = G M⁻¹ Gᵀ, then
    q̈ = M⁻¹f + (M⁻¹Gᵀ) λ. Unknowns: ``u_0..u_{n-1}`` = q̈, ``u_n..`` = λ.
    """
    lines = _ldl("m", "l", "d", n, SINGULAR_MASS_MATRIX)
    lines += _ldl_solve("l", "d", n, lambda i: f"f_{i}", lambda i: f"xf_{i}", "yf")
    for r in range(m):
        lines += _ldl_solve("l", "d", n, lambda i, r=r: f"g_{r}_{i}", lambda i, r=r: f"xg{r}_{i}", f"yg{r}")
    for r in range(m):
        for s in range(r + 1):
            lines.append(f"    s_{r}_{s} = " + " + ".join(f"g_{r}_{i}*xg{s}_{i}" for i in range(n)))
        lines.append(f"    e_{r} = c_{r} - (" + " + ".join(f"g_{r}_{i}*xf_{i}" for i in range(n)) + ")")
    lines += _ldl("s", "ls", "ds", m, SINGULAR_CONSTRAINTS)
    lines += _ldl_solve("ls", "ds", m, lambda r: f"e_{r}", lambda r: f"u_{n + r}", "ye")
    for i in range(n):
        lines.append(f"    u_{i} = xf_{i} + " + " + ".join(f"xg{r}_{i}*u_{n + r}" for r in range(m)))
    return lines
