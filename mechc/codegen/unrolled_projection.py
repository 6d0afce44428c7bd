"""The ``project`` kernel of at most one position row and one velocity row, unrolled into straight-line code.

The general ``project`` (``constraint_kernels.PROJECT``) loops over the rows and solves
J Jᵀ μ = φ and G Gᵀ ρ = g by LU with partial pivoting (``_solve_general``): numba compiles it
as a cfunc, 0.9-1.1 s of CPU for each model (measured on the three shipped models with a
quaternion attitude, each one row |q|² − 1 = 0), paid again after every edit of the model.
With h ≤ 1 position rows and m ≤ 1 velocity rows (a body's unit quaternion, or one
constraint) nothing in it needs a loop: the Gauss–Newton iterations are a fixed number,
J Jᵀ is 1 × 1 and LU leaves only its singularity test and one division. This module writes
that same computation out, operation for operation in the order of the loops, as a kernel in
the subset of ``llvm_kernel`` (straight-line statements, ``if`` blocks, early returns), which
is compiled through LLVM in milliseconds and computes bit for bit what the loops compute
(tested against them on every shipped model that projects).

The bodies of the residuals and Jacobians are the very lines of ``constraint_residuals_jit``,
``position_jacobian_jit`` and ``constraint_jacobian_jit`` (the same CSE, the same order of
operations), emitted where the loops call them: the state is read again after each move.
"""

from __future__ import annotations

from .solve_helpers import PIVOT_TOLERANCE, SINGULAR_CONSTRAINTS

# Largest row counts written out (one of each); more rows keep the loops and the LU solve.
MOST_ROWS = 1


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
    velocity = _velocity_part(nq, nv, residuals, velocity_jacobian, h) if m else []
    lines = ['    """Project q onto the position row φ(t, q) = 0 and then v onto the velocity row g = 0 '
             '(unrolled); 0, or 6 if singular."""']  # fmt: skip
    if h:
        for _ in range(iterations):
            lines += _position_iteration(nq, residuals, position_jacobian, tolerance, velocity)
    lines += velocity + ["    return 0"]
    return "def project(t, x, p, out):\n" + "\n".join(lines)


def _position_iteration(nq: int, residuals, jacobian, tolerance: float, velocity: list[str]) -> list[str]:
    """One pass of the loop over Gauss–Newton iterations: the residual, the test, J, J Jᵀ, the solve, the move."""
    body, results = residuals
    lines = list(body) + [f"    phi_0 = {results[0]}", "    size = 0.0"]
    lines += [f"    size = max(size, abs(x[{i}]))" for i in range(nq)]
    lines += ["    worst = 0.0", "    worst = max(worst, abs(phi_0))",
              f"    if worst <= {tolerance!r} * (1.0 + size):"]  # fmt: skip
    lines += ["    " + line for line in velocity] + ["        return 0"]
    body, entries = jacobian
    lines += list(body) + [f"    j_0_{i} = {entries[i]}" for i in range(nq)]
    lines += _solve(nq, "j_0_", "phi_0", "mu_0")
    lines += [f"    x[{i}] = x[{i}] - j_0_{i} * mu_0" for i in range(nq)]
    return lines


def _velocity_part(nq: int, nv: int, residuals, jacobian, h: int) -> list[str]:
    """The velocity row's projection: g and G at the moved q, G Gᵀ, the solve, the move of v."""
    body, results = residuals
    lines = list(body) + [f"    g_0 = {results[h]}"]
    body, entries = jacobian
    lines += list(body) + [f"    k_0_{i} = {entries[i]}" for i in range(nv)]
    lines += _solve(nv, "k_0_", "g_0", "rho_0")
    lines += [f"    x[{nq + i}] = x[{nq + i}] - k_0_{i} * rho_0" for i in range(nv)]
    return lines


def _solve(width: int, row: str, right: str, result: str) -> list[str]:
    """A A = row rowᵀ (``s += J[a, i] * J[b, i]`` from 0), then ``_solve_general`` of one unknown: its scale,
    the singularity test, the division of back substitution."""
    lines = ["    s = 0.0"] + [f"    s = s + {row}{i} * {row}{i}" for i in range(width)]
    lines += ["    a_0_0 = s", f"    {result} = {right}", "    scale = 0.0", "    scale = max(scale, abs(a_0_0))",
              f"    if not abs(a_0_0) > {PIVOT_TOLERANCE!r} * scale:", f"        return {SINGULAR_CONSTRAINTS}",
              f"    {result} = {result} / a_0_0"]  # fmt: skip
    return lines
