"""The ``project`` kernel of a few position and velocity rows, unrolled into straight-line code.

The general ``project`` (``constraint_kernels.PROJECT``) loops over the rows and solves
J Jᵀ μ = φ and G Gᵀ ρ = g by LU with partial pivoting (``_solve_general``): numba compiles it
as a cfunc, 0.9-1.1 s of CPU for each model (measured on the three shipped models with a
quaternion attitude), paid again after every edit of the model. With at most ``MOST_ROWS``
rows of each kind (a body's unit quaternion, a few constraints) nothing in it needs a loop:
the Gauss–Newton iterations are a fixed number and the sizes are known. This module writes
that same computation out, operation for operation in the order of the loops, as a kernel
in the subset of ``llvm_kernel`` (straight-line statements, ``if`` blocks, early returns),
which is compiled through LLVM in milliseconds and computes bit for bit what the loops
compute (tested against them on every shipped model that projects, and on models of two and
three rows). The LU's row exchanges become a decision tree of ``if`` blocks over the pivot
comparisons, in the order the loop makes them.

The bodies of the residuals and Jacobians are the very lines of ``constraint_residuals_jit``,
``position_jacobian_jit`` and ``constraint_jacobian_jit`` (the same CSE, the same order of
operations), emitted where the loops call them: the state is read again after each move.
"""

from __future__ import annotations

from .solve_helpers import PIVOT_TOLERANCE, SINGULAR_CONSTRAINTS

# Most rows of each kind written out (the LU's decision tree has 2^(n-1) leaves in its first column).
MOST_ROWS = 3


def fits(h: int, m: int) -> bool:
    """Whether ``project`` of h position rows and m velocity rows is written out here."""
    return h <= MOST_ROWS and m <= MOST_ROWS and h + m > 0


def unrolled_project(*, h: int, nq: int, m: int, nv: int, residuals: tuple[list[str], list[str]],
                     position_jacobian: tuple[list[str], list[str]],
                     velocity_jacobian: tuple[list[str], list[str]], iterations: int, tolerance: float) -> str:  # fmt: skip
    """The source of ``project`` (see the module docstring). ``residuals`` is (lines, results) of the body
    of ``constraint_residuals_jit`` (results: the h position rows, then the m velocity rows); the
    Jacobians' are (lines, results) of theirs (results row by row, h × nq and m × nv)."""
    if not fits(h, m):
        raise ValueError(f"{h} position rows and {m} velocity rows are not written out (at most {MOST_ROWS} each)")
    velocity = _velocity_part(nq, nv, m, residuals, velocity_jacobian, h) if m else []
    lines = ['    """Project q onto the position rows φ(t, q) = 0 and then v onto the velocity rows g = 0 '
             '(unrolled); 0, or 6 if singular."""']  # fmt: skip
    if h:
        for _ in range(iterations):
            lines += _position_iteration(nq, h, residuals, position_jacobian, tolerance, velocity)
    lines += velocity + ["    return 0"]
    return "def project(t, x, p, out):\n" + "\n".join(lines)


def _position_iteration(nq: int, h: int, residuals, jacobian, tolerance: float, velocity: list[str]) -> list[str]:
    """One pass of the loop over Gauss–Newton iterations: the residuals, the test, J, J Jᵀ, the solve, the move."""
    body, results = residuals
    lines = list(body) + [f"    phi_{a} = {results[a]}" for a in range(h)] + ["    size = 0.0"]
    lines += [f"    size = max(size, abs(x[{i}]))" for i in range(nq)]
    lines += ["    worst = 0.0"] + [f"    worst = max(worst, abs(phi_{a}))" for a in range(h)]
    lines += [f"    if worst <= {tolerance!r} * (1.0 + size):"]
    lines += ["    " + line for line in velocity] + ["        return 0"]
    body, entries = jacobian
    lines += list(body) + [f"    j_{a}_{i} = {entries[a * nq + i]}" for a in range(h) for i in range(nq)]
    lines += _gram(h, nq, "j") + [f"    mu_{a} = phi_{a}" for a in range(h)] + _solve(h, "mu")
    lines += [f"    x[{i}] = x[{i}] - j_{a}_{i} * mu_{a}" for i in range(nq) for a in range(h)]
    return lines


def _velocity_part(nq: int, nv: int, m: int, residuals, jacobian, h: int) -> list[str]:
    """The velocity rows' projection: g and G at the moved q, G Gᵀ, the solve, the move of v."""
    body, results = residuals
    lines = list(body) + [f"    g_{k} = {results[h + k]}" for k in range(m)]
    body, entries = jacobian
    lines += list(body) + [f"    k_{a}_{i} = {entries[a * nv + i]}" for a in range(m) for i in range(nv)]
    lines += _gram(m, nv, "k") + [f"    rho_{a} = g_{a}" for a in range(m)] + _solve(m, "rho")
    lines += [f"    x[{nq + i}] = x[{nq + i}] - k_{a}_{i} * rho_{a}" for i in range(nv) for a in range(m)]
    return lines


def _gram(n: int, width: int, row: str) -> list[str]:
    """A = R Rᵀ of the n × width rows ``<row>_a_i``, each entry summed from 0 in the loops' order."""
    lines = []
    for a in range(n):
        for b in range(n):
            lines += ["    s = 0.0"] + [f"    s = s + {row}_{a}_{i} * {row}_{b}_{i}" for i in range(width)]
            lines.append(f"    a_{a}_{b} = s")
    return lines


def _solve(n: int, b: str) -> list[str]:
    """``_solve_general(A, b)`` of n unknowns written out (A in ``a_r_c``, b in ``<b>_r``, solved in place)."""
    lines = ["    scale = 0.0"] + [f"    scale = max(scale, abs(a_{i}_{j}))" for i in range(n) for j in range(n)]
    for j in range(n):
        lines += _pivot(n, j, b, list(range(j + 1, n)), j, "    ")
        lines += [f"    if not abs(a_{j}_{j}) > {PIVOT_TOLERANCE!r} * scale:", f"        return {SINGULAR_CONSTRAINTS}"]
        for i in range(j + 1, n):
            lines.append(f"    factor = a_{i}_{j} / a_{j}_{j}")
            lines += [f"    a_{i}_{k} = a_{i}_{k} - factor * a_{j}_{k}" for k in range(j, n)]
            lines.append(f"    {b}_{i} = {b}_{i} - factor * {b}_{j}")
    for i in range(n - 1, -1, -1):
        lines += [f"    {b}_{i} = {b}_{i} - a_{i}_{k} * {b}_{k}" for k in range(i + 1, n)]
        lines.append(f"    {b}_{i} = {b}_{i} / a_{i}_{i}")
    return lines


def _pivot(n: int, j: int, b: str, candidates: list[int], pivot: int, indent: str) -> list[str]:
    """The loop's pivot search of column j as nested ``if`` blocks (``abs(A[i, j]) > abs(A[pivot, j])`` for
    each later row in turn), each leaf exchanging rows j and its pivot (every column, and b). The singularity
    test then reads ``a_j_j``: the pivot's entry, as the loop's test before its exchange."""
    if not candidates:
        if pivot == j:
            return [f"{indent}pass"]
        lines = []
        for k in range(n):
            lines += [f"{indent}swap = a_{j}_{k}", f"{indent}a_{j}_{k} = a_{pivot}_{k}", f"{indent}a_{pivot}_{k} = swap"]
        return lines + [f"{indent}swap = {b}_{j}", f"{indent}{b}_{j} = {b}_{pivot}", f"{indent}{b}_{pivot} = swap"]
    i, rest = candidates[0], candidates[1:]
    return ([f"{indent}if abs(a_{i}_{j}) > abs(a_{pivot}_{j}):"] + _pivot(n, j, b, rest, i, indent + "    ")
            + [f"{indent}else:"] + _pivot(n, j, b, rest, pivot, indent + "    "))  # fmt: skip
