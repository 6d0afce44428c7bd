"""Source of the Jacobian kernel: ẋ, y and the invariants, and their derivatives by x and p.

``jacobian(t, x, p, ncol, value, out) -> int64`` writes the rows ``(ẋ, outputs, invariant
residuals)`` at (t, x, p) into ``value`` and their derivatives by the first ``ncol`` of the
columns ``(x, p)`` into ``out[:, :ncol]``, by forward-mode differentiation of the same
straight-line code the rhs kernel runs (:mod:`.tangent`); 0, or 5/6 when the solve is singular.

The solve ``A v = b`` (M q̈ = f, eq. 4.79, or the KKT system of eq. 4.87) is differentiated
without differentiating the factorisation: ``A v̇ = ḃ − Ȧ v``, so the factors of A, computed
once, serve every direction (``d q̈/dq = M⁻¹(∂f/∂q − ∂M/∂q q̈)``). The articulated-body
recursion, a straight-line program itself, is differentiated step by step.
"""

from __future__ import annotations

import symengine as se

from ..codegen.solve_helpers import KERNEL_DECORATOR, SINGULAR_CONSTRAINTS, SINGULAR_MASS_MATRIX
from .tangent import TangentProgram, basic

LU_HELPERS = f'''
{KERNEL_DECORATOR}
def _lu_factor(A, pivots):
    """A = P L U in place with partial pivoting; 0, or 1 when a pivot is zero."""
    n = A.shape[0]
    for k in range(n):
        best = k
        for i in range(k + 1, n):
            if abs(A[i, k]) > abs(A[best, k]):
                best = i
        pivots[k] = best
        if best != k:
            for j in range(n):
                A[k, j], A[best, j] = A[best, j], A[k, j]
        if A[k, k] == 0.0:
            return 1
        for i in range(k + 1, n):
            A[i, k] /= A[k, k]
            for j in range(k + 1, n):
                A[i, j] -= A[i, k] * A[k, j]
    return 0


{KERNEL_DECORATOR}
def _lu_solve(A, pivots, b):
    """Solve A y = b in place with the factors of ``_lu_factor``."""
    n = A.shape[0]
    for k in range(n):
        j = pivots[k]
        if j != k:
            b[k], b[j] = b[j], b[k]
    for i in range(n):
        for k in range(i):
            b[i] -= A[i, k] * b[k]
    for i in range(n - 1, -1, -1):
        for k in range(i + 1, n):
            b[i] -= A[i, k] * b[k]
        b[i] /= A[i, i]
'''


def row_expressions(eom) -> tuple[list, list[str]]:
    """The rows of the kernel: ẋ, then the outputs, then the invariant residuals; and their names."""
    rows = list(eom.rates) + list(eom.outputs.values()) + [row.residual for row in eom.layout.invariants]
    names = [f"d({n})/dt" for n in eom.state_names] + list(eom.outputs)
    names += [f"{row.level}:{row.name}" for row in eom.layout.invariants]
    return rows, names


def jacobian_source(eom) -> str:
    """The helpers and the ``jacobian`` kernel of ``eom``."""
    n, n_param = len(eom.state), len(eom.parameters)
    rename, names, active = {}, {}, {}
    for i, symbol in enumerate(eom.state):
        rename[symbol] = se.Symbol(f"_x{i}")
        active[rename[symbol]] = f"_dx{i}"
    for j, symbol in enumerate(eom.parameters):
        rename[symbol] = se.Symbol(f"_p{j}")
        active[rename[symbol]] = f"_dp{j}"
    rename[eom.time] = se.Symbol("_t")
    for symbol in rename.values():
        names[symbol] = symbol.name
    loads = [f"    _x{i} = x[{i}]" for i in range(n)] + [f"    _p{j} = p[{j}]" for j in range(n_param)] + ["    _t = t"]
    seeds = [f"        _dx{i} = 1.0 if j == {i} else 0.0" for i in range(n)]
    seeds += [f"        _dp{k} = 1.0 if j == {n + k} else 0.0" for k in range(n_param)]

    program = TangentProgram(names, active)
    solve, recursive = eom.solve, eom.recursive_solve
    primal_solve: list[str] = []
    tangent_solve: list[str] = []
    if solve is not None:
        k = len(solve.unknowns)
        unknowns = [se.Symbol(f"_u{i}") for i in range(k)]
        rename.update(zip(solve.unknowns, unknowns))
        if recursive is not None:
            steps = []
            for index, (symbol, expression) in enumerate(recursive.steps):
                local = se.Symbol(f"_a{index}")
                steps.append((local, basic(expression).xreplace(rename)))
                rename[symbol] = local
            program.assign(steps)
            pivots = program.outputs([basic(e).xreplace(rename) for e in recursive.pivots], prefix="_piv")
            program.assign([(u, basic(e).xreplace(rename)) for u, e in zip(unknowns, recursive.values)])
            for pivot in pivots:
                program.primal += [f"    if not {pivot.name} > 0.0:", f"        return {SINGULAR_MASS_MATRIX}"]
        else:
            entries = [(i, j) for i in range(k) for j in range(k)]
            matrix = program.outputs([basic(solve.matrix[i][j]).xreplace(rename) for i, j in entries], prefix="_A")
            rhs = program.outputs([basic(e).xreplace(rename) for e in solve.rhs], prefix="_b")
            code = SINGULAR_MASS_MATRIX if solve.positive_definite else SINGULAR_CONSTRAINTS
            primal_solve += [f"    A = np.empty(({k}, {k}))", f"    b = np.empty({k})", f"    r = np.empty({k})",
                             f"    pivots = np.empty({k}, dtype=np.int64)"]  # fmt: skip
            primal_solve += [f"    A[{i}, {j}] = {m.name}" for (i, j), m in zip(entries, matrix)]
            primal_solve += [f"    b[{i}] = {e.name}" for i, e in enumerate(rhs)]
            primal_solve += ["    if _lu_factor(A, pivots) != 0:", f"        return {code}", "    _lu_solve(A, pivots, b)"]
            primal_solve += [f"    _u{i} = b[{i}]" for i in range(k)]
            for i in range(k):
                terms = "".join(
                    f" - {program.tangent_of(matrix[i * k + l])} * _u{l}"
                    for l in range(k) if program.tangent_of(matrix[i * k + l]) != "0.0"
                )  # fmt: skip
                tangent_solve.append(f"        r[{i}] = {program.tangent_of(rhs[i])}{terms}")
            tangent_solve.append("        _lu_solve(A, pivots, r)")
            tangent_solve += [f"        d_u{i} = r[{i}]" for i in range(k)]
            for u in unknowns:
                names[u] = u.name
                program.names[u] = u.name
                program.active[u] = f"d{u.name}"
    split_primal, split_tangent = len(program.primal), len(program.tangent)
    rows, _ = row_expressions(eom)
    results = program.outputs([basic(e).xreplace(rename) for e in rows], prefix="_y")
    primal = program.primal[:split_primal] + primal_solve + program.primal[split_primal:]
    tangent = [" " * 4 + line for line in program.tangent[:split_tangent]] + tangent_solve
    tangent += [" " * 4 + line for line in program.tangent[split_tangent:]]
    body = ["@njit(cache=True, nogil=True, error_model=\"numpy\")", "def jacobian(t, x, p, ncol, value, out):", *loads, *primal]
    body += [f"    value[{i}] = {r.name}" for i, r in enumerate(results)]
    body += ["    for j in range(ncol):", *seeds, *tangent]
    body += [f"        out[{i}, j] = {program.tangent_of(r)}" for i, r in enumerate(results)]
    body.append("    return 0")
    return LU_HELPERS + "\n\n" + "\n".join(body) + "\n"
