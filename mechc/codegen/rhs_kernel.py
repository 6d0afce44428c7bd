"""``rhs(t, x, p, out)``: the rates ẋ of the state and, when logged quantities use them, the solve's unknowns.

The right-hand side solves ``M a = f`` with an LDLᵀ factorisation (unrolled for small
systems, ``unrolled_solves``) and reports a mass matrix that is not positive definite with
code 5; for a tree of bodies it evaluates the articulated-body recursion's named steps in
order instead (``derive/articulated_body.py``), code 5 when a pivot D_i is not positive.
"""

from __future__ import annotations

from ..derive import EquationsOfMotion
from .kernel_writer import KernelWriter
from .partial_sums import running_sums
from .solve_helpers import LARGEST_UNROLLED_SOLVE, SINGULAR_MASS_MATRIX
from .unrolled_solves import unrolled_ldl_solve, unrolled_lu_solve, unrolled_saddle_solve


def rate_count(eom: EquationsOfMotion) -> int:
    """N_RATES: ẋ, then the unknowns of the solve when logged quantities use them (kernel_abi)."""
    return len(eom.state) + (len(eom.solve.unknowns) if eom.uses_unknowns_after_solve else 0)


def _matrix_entries(solve) -> list[tuple[int, int]]:
    """The entries the kernel evaluates: the lower triangle of a symmetric A, else all of A."""
    k = len(solve.unknowns)
    if solve.positive_definite:
        return [(i, j) for i in range(k) for j in range(i + 1)]
    return [(i, j) for i in range(k) for j in range(k)]


def _rhs_body(eom: EquationsOfMotion, writer: KernelWriter) -> tuple[list[str], dict]:
    """Lines that compute ``u_i`` (the solve's unknowns) and ``dx``; and the unknowns' local names."""
    lines: list[str] = []
    loaded: set = set()
    unknowns: dict = {}
    solve = eom.solve
    recursive = eom.recursive_solve
    if recursive is not None and (solve is None or not solve.positive_definite or len(recursive.values) != len(solve.unknowns)):
        raise AssertionError("a recursive solve stands only for M q̈ = f")  # pragma: no cover - derive never builds one
    if recursive is not None:
        # angle sums of a chain as running sums: O(n) additions instead of O(n²) (``partial_sums``)
        steps = running_sums(recursive.steps)
        body, results = writer.sequence(steps, recursive.pivots + recursive.values, prefix="_a", loaded=loaded)
        lines += body
        for pivot in results[: len(recursive.pivots)]:  # D_i ≥ 0; 0 where a subtree has no inertia about its axis
            lines += [f"    if not {pivot} > 0.0:", f"        return {SINGULAR_MASS_MATRIX}"]
        lines += [f"    u_{i} = {value}" for i, value in enumerate(results[len(recursive.pivots) :])]
        unknowns = {symbol: f"u_{i}" for i, symbol in enumerate(solve.unknowns)}
    elif solve is not None:
        k = len(solve.unknowns)
        pairs = _matrix_entries(solve)
        body, results = writer.body([solve.matrix[i][j] for i, j in pairs] + list(solve.rhs), loaded=loaded)
        lines += body
        matrix, rhs = dict(zip(pairs, results[: len(pairs)])), results[len(pairs) :]
        n_free = k - solve.saddle_point
        if solve.saddle_point and n_free <= LARGEST_UNROLLED_SOLVE and solve.saddle_point <= LARGEST_UNROLLED_SOLVE:
            m = solve.saddle_point
            lines += [f"    m_{i}_{j} = {matrix[i, j]}" for i, j in pairs if i < n_free and j <= i]
            lines += [f"    g_{r}_{i} = {matrix[n_free + r, i]}" for r in range(m) for i in range(n_free)]
            lines += [f"    f_{i} = {value}" for i, value in enumerate(rhs[:n_free])]
            lines += [f"    c_{r} = {value}" for r, value in enumerate(rhs[n_free:])]
            lines += unrolled_saddle_solve(n_free, m)
        elif solve.positive_definite and k <= LARGEST_UNROLLED_SOLVE:
            lines += [f"    m_{i}_{j} = {matrix[i, j]}" for i, j in pairs]
            lines += [f"    f_{i} = {value}" for i, value in enumerate(rhs)]
            lines += unrolled_ldl_solve(k)
        elif solve.positive_real and k <= LARGEST_UNROLLED_SOLVE:
            lines += [f"    m_{i}_{j} = {matrix[i, j]}" for i, j in pairs]
            lines += [f"    f_{i} = {value}" for i, value in enumerate(rhs)]
            lines += unrolled_lu_solve(k)
        else:
            solver = "_solve_positive_definite" if solve.positive_definite else "_solve_general"
            lines += [f"    A = np.empty(({k}, {k}))", f"    b = np.empty({k})"]
            lines += [f"    A[{i}, {j}] = {matrix[i, j]}" for i, j in pairs]
            lines += [f"    b[{i}] = {value}" for i, value in enumerate(rhs)]
            lines += [f"    status = {solver}(A, b)", "    if status != 0:", "        return status"]
            lines += [f"    u_{i} = b[{i}]" for i in range(k)]
        unknowns = {symbol: f"u_{i}" for i, symbol in enumerate(solve.unknowns)}
    body, rates = writer.body(list(eom.rates), known=unknowns, prefix="_r", loaded=loaded)
    lines += body
    lines += [f"    dx[{i}] = {value}" for i, value in enumerate(rates)]
    return lines, unknowns


def rhs_source(eom: EquationsOfMotion, writer: KernelWriter) -> str:
    """``rhs(t, x, p, out)``: the rates ẋ into out[:N_STATE] and, when logged, the unknowns v after them."""
    lines, unknowns = _rhs_body(eom, writer)
    stores = []
    if eom.uses_unknowns_after_solve:
        n = len(eom.state)
        stores = [f"    dx[{n + i}] = {name}" for i, name in enumerate(unknowns.values())]
    return "\n".join(["def rhs(t, x, p, dx):", *lines, *stores, "    return 0"])
