"""Source of the Jacobian kernel: ẋ, y and the invariants, and their derivatives by x and p.

``jacobian(t, x, p, wanted, value, out) -> int64`` writes the rows ``(ẋ, outputs, invariant
residuals)`` at (t, x, p) into ``value`` and their derivatives by the columns of each group of
``GROUPS`` with ``wanted[group] != 0`` into ``out`` (columns: x, then p), by forward-mode
differentiation of the same straight-line code the rhs kernel runs (:mod:`.tangent`); 0, or
5/6 when the solve is singular. The groups are the positions, the velocities, the other states,
the input perturbations and, only in the variant generated for a trim with free parameters,
the model's parameters (their partials alone cost more to compile than the rest).

The solve ``A v = b`` (M q̈ = f, eq. 4.79, or the KKT system of eq. 4.87) is differentiated
without differentiating the factorisation: ``A v̇ = ḃ − Ȧ v``, so the factors of A, computed
once, serve every direction (``d q̈/dq = M⁻¹(∂f/∂q − ∂M/∂q q̈)``). The articulated-body
recursion, a straight-line program itself, is differentiated step by step, its angle sums as
running sums (``codegen/partial_sums.py``: O(n) additions and tangents for a chain, not O(n²)).

Every local is assigned once and the column seeds have no branch (``(j == i) * 1.0``): numba's
SSA reconstruction renames a local assigned twice (the same tangent in two column loops, or the
two arms of a conditional expression) through every block of the function, 39 % of the n = 10
chain's compile time before. One function per column group was measured and dropped: numba
compiled the n = 20 chain's kernel in 59 s of CPU that way against 28 s as one function.
"""

from __future__ import annotations

import symengine as se

from ..codegen.partial_sums import running_sums
from ..codegen.solve_helpers import KERNEL_DECORATOR, SIGN, SINGULAR_CONSTRAINTS, SINGULAR_MASS_MATRIX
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


def column_groups(eom, n_model_param: int, with_parameters: bool) -> list[tuple[str, int, int]]:
    """(name, first, end) of the column ranges differentiated in loops of their own.

    Seeding one group at a time lets each loop drop statically what that group cannot reach
    (M(q) along the velocities, everything that depends only on parameters along the state)."""
    layout, n = eom.layout, len(eom.state)
    groups = [("positions", 0, layout.nq), ("velocities", layout.nq, layout.nq + layout.nv),
              ("others", layout.nq + layout.nv, n), ("inputs", n + n_model_param, n + len(eom.parameters))]  # fmt: skip
    if with_parameters:
        groups.append(("parameters", n, n + n_model_param))
    return [(name, lo, hi) for name, lo, hi in groups if hi > lo]


def jacobian_source(eom, n_model_param: int, *, with_parameters: bool = False) -> str:
    """The helpers and the ``jacobian`` kernel of ``eom`` (its first ``n_model_param`` parameters are the model's)."""
    n, n_param = len(eom.state), len(eom.parameters)
    groups = column_groups(eom, n_model_param, with_parameters)
    rename, inputs = {}, []
    for i, symbol in enumerate(eom.state):
        rename[symbol] = se.Symbol(f"_x{i}")
        inputs.append(rename[symbol])
    for j, symbol in enumerate(eom.parameters):
        rename[symbol] = se.Symbol(f"_p{j}")
        inputs.append(rename[symbol])
    seeded = {i for _, lo, hi in groups for i in range(lo, hi)}
    rename[eom.time] = se.Symbol("_t")
    names = {symbol: symbol.name for symbol in rename.values()}
    loads = [f"    _x{i} = x[{i}]" for i in range(n)] + [f"    _p{j} = p[{j}]" for j in range(n_param)] + ["    _t = t"]

    program = TangentProgram(names, [inputs[i] for i in sorted(seeded)])
    solve, recursive = eom.solve, eom.recursive_solve
    primal_solve: list[str] = []
    matrix = rhs = unknowns = None
    if solve is not None:
        k = len(solve.unknowns)
        unknowns = [se.Symbol(f"_u{i}") for i in range(k)]
        rename.update(zip(solve.unknowns, unknowns))
        if recursive is not None:
            steps = []
            # angle sums as running sums, as the rhs kernel has them: O(n) sums and tangents, not O(n²)
            for index, (symbol, expression) in enumerate(running_sums(recursive.steps)):
                local = se.Symbol(f"_a{index}")
                steps.append((local, basic(expression).xreplace(rename)))
                rename[symbol] = local
            program.assign(steps)
            pivots = program.outputs([basic(e).xreplace(rename) for e in recursive.pivots], prefix="_piv")
            program.assign([(u, basic(e).xreplace(rename)) for u, e in zip(unknowns, recursive.values)])
            for pivot in pivots:
                program.primal += [f"    if not {pivot.name} > 0.0:", f"        return {SINGULAR_MASS_MATRIX}"]
            unknowns = None  # assigned inside the program: no solve to differentiate
        else:
            entries = [(i, j) for i in range(k) for j in range(k)]
            matrix = program.outputs([basic(solve.matrix[i][j]).xreplace(rename) for i, j in entries], prefix="_A")
            rhs = program.outputs([basic(e).xreplace(rename) for e in solve.rhs], prefix="_b")
            code = SINGULAR_MASS_MATRIX if solve.positive_definite else SINGULAR_CONSTRAINTS
            primal_solve += [f"    b = np.empty({k})"]
            primal_solve += [f"    A[{i}, {j}] = {m.name}" for (i, j), m in zip(entries, matrix)]
            primal_solve += [f"    b[{i}] = {e.name}" for i, e in enumerate(rhs)]
            primal_solve += ["    if _lu_factor(A, pivots) != 0:", f"        return {code}", "    _lu_solve(A, pivots, b)"]
            primal_solve += [f"    _u{i} = b[{i}]" for i in range(k)]
            for u in unknowns:
                program.input(u)
    split_primal, split = len(program.primal), program.mark()
    rows, _ = row_expressions(eom)
    results = program.outputs([basic(e).xreplace(rename) for e in rows], prefix="_y")
    primal = program.primal[:split_primal] + primal_solve + program.primal[split_primal:]
    k = len(solve.unknowns) if solve is not None and recursive is None else 0
    body = [KERNEL_DECORATOR, "def jacobian(t, x, p, wanted, value, out):", *loads]
    if k:
        body += [f"    A = np.empty(({k}, {k}))", f"    pivots = np.empty({k}, dtype=np.int64)", f"    r = np.empty({k})"]
    body += primal
    body += [f"    value[{i}] = {r.name}" for i, r in enumerate(results)]
    for group, (_, lo, hi) in enumerate(groups):
        prefix = f"d{group}"
        active = {inputs[i]: f"{prefix}{inputs[i].name}" for i in range(lo, hi)}
        # the seed e_j without a branch (a conditional expression is two blocks and a merge for numba)
        lines = [f"            {active[inputs[i]]} = (j == {i}) * 1.0" for i in range(lo, hi)]
        lines += program.tangent_lines(active, 0, split, indent=" " * 12, prefix=prefix)
        if unknowns is not None:
            lines += _solve_tangent(matrix, rhs, unknowns, active, prefix)
        lines += program.tangent_lines(active, split, indent=" " * 12, prefix=prefix)
        lines += [f"            out[{i}, j] = {active.get(r, '0.0')}" for i, r in enumerate(results)]
        body += [f"    if wanted[{group}] != 0:", f"        for j in range({lo}, {hi}):", *lines]
    body.append("    return 0")
    # `sign` in the equations (a vehicle's quadratic damping |v| v) prints as the model module's _sign
    return LU_HELPERS + SIGN + "\n\n" + "\n".join(body) + "\n"


def _solve_tangent(matrix, rhs, unknowns, active, prefix: str) -> list[str]:
    """A v̇ = ḃ − Ȧ v with the factors of A; nothing when ḃ and Ȧ vanish for this group."""
    k = len(unknowns)
    rows = []
    for i in range(k):
        terms = [f" - {active[matrix[i * k + l]]} * _u{l}" for l in range(k) if matrix[i * k + l] in active]
        rows.append((active.get(rhs[i], "0.0"), terms))
    if all(b == "0.0" and not terms for b, terms in rows):
        return []
    lines = [f"            r[{i}] = {b}{''.join(terms)}" for i, (b, terms) in enumerate(rows)]
    lines.append("            _lu_solve(A, pivots, r)")
    for i, u in enumerate(unknowns):
        active[u] = f"{prefix}_u{i}"
        lines.append(f"            {prefix}_u{i} = r[{i}]")
    return lines
