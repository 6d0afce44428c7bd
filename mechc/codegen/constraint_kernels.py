"""Kernels of the invariants of the state layout: residuals, Jacobians, and the projection onto them.

They are generated from ``eom.layout`` (``mechc.derive.state_layout``), x = (q, v, z) with
nq positions and nv velocities, so that q̇ = N(q) v with nq ≠ nv (unit quaternions) needs
nothing special. A model whose layout has invariants defines the kernel
``project(t, x, p, out) -> int`` (:mod:`mechc.codegen.kernel_abi`; ``out`` is unused) that

1. moves q onto the position rows φ(t, q) = 0 (holonomic constraints f, unit norms) by
   Gauss–Newton with the minimum-norm step Δq = −Jᵀ (J Jᵀ)⁻¹ φ, J = ∂φ/∂q, up to
   ``PROJECTION_ITERATIONS`` times (quadratic convergence: two or three iterations reach
   round-off from the drift of one step);
2. moves v onto the velocity rows g = G v + G_t = 0 (every constraint, eq. 4.4) with the
   minimum-norm step Δv = −Gᵀ (G Gᵀ)⁻¹ g, one linear solve.

With at most three rows of each kind (unit quaternions, a few constraints) the same computation is
written out without loops (``unrolled_projection.py``): a straight-line kernel, compiled through LLVM
in milliseconds instead of by numba in about a second, bit for bit the same.

It returns 6 (singular constraints) when J Jᵀ or G Gᵀ is singular. Its scratch arrays (φ, g, J, G,
J Jᵀ, G Gᵀ and the solves' right-hand sides) are on the stack (``stack_array.py``, sizes from the
layout): it allocates nothing, so mechc keeps its object code (``kept_cfunc.py``). ``constraint_residuals`` and
``constraint_jacobian`` are also emitted as plain numpy (no JIT) for the checks at the
initial state (``mechc.check.constraints``).
"""

from __future__ import annotations

from ..derive import EquationsOfMotion
from .kernel_writer import KernelWriter, quietly
from .solve_helpers import KERNEL_DECORATOR
from .unrolled_projection import fits, unrolled_project

PROJECTION_ITERATIONS = 6
# Stop Gauss–Newton when every holonomic residual is below this (relative to 1 + |q|).
PROJECTION_TOLERANCE = 1e-15

PROJECT = '''
def project(t, x, p, out):
    """Project q onto the position rows φ(t, q) = 0 and then v onto the velocity rows g = 0; 0, or 6 if singular."""
    nq = N_POSITION
    nv = N_VELOCITY
    h = N_POSITION_ROW
    m = N_VELOCITY_ROW
    position = stack_vector({H1})
    velocity = stack_vector({M1})
    if h > 0:
        J = stack_matrix({H1}, {NQ})
        A = stack_matrix({H1}, {H1})
        mu = stack_vector({H1})
        for _ in range({ITERATIONS}):
            constraint_residuals_jit(t, x, p, position, velocity)
            size = 0.0
            worst = 0.0
            for i in range(nq):
                size = max(size, abs(x[i]))
            for a in range(h):
                worst = max(worst, abs(position[a]))
            if worst <= {TOLERANCE} * (1.0 + size):
                break
            position_jacobian_jit(t, x, p, J)
            for a in range(h):
                for b in range(h):
                    s = 0.0
                    for i in range(nq):
                        s += J[a, i] * J[b, i]
                    A[a, b] = s
            for a in range(h):
                mu[a] = position[a]
            status = _solve_general(A, mu)
            if status != 0:
                return status
            for i in range(nq):
                for a in range(h):
                    x[i] -= J[a, i] * mu[a]
    if m > 0:
        G = stack_matrix({M1}, {NV})
        A = stack_matrix({M1}, {M1})
        rows = stack_vector({M1})
        constraint_residuals_jit(t, x, p, position, velocity)
        constraint_jacobian_jit(t, x, p, G)
        for a in range(m):
            for b in range(m):
                s = 0.0
                for i in range(nv):
                    s += G[a, i] * G[b, i]
                A[a, b] = s
        for a in range(m):
            rows[a] = velocity[a]
        status = _solve_general(A, rows)
        if status != 0:
            return status
        for i in range(nv):
            for a in range(m):
                x[nq + i] -= G[a, i] * rows[a]
    return 0
'''


def constraint_sources(eom: EquationsOfMotion) -> str:
    """Constants and kernels of the invariants of ``eom``\'s layout (only the constants when there are none)."""
    layout = eom.layout
    rows = eom.constraints
    constants = [
        f"N_CONSTRAINT = {len(rows.names) if rows is not None else 0}",
        f"N_POSITION = {layout.nq}",
        f"N_VELOCITY = {layout.nv}",
    ]
    if not layout.invariants:
        return "\n".join(constants) + "\n"
    constants += [
        f"N_POSITION_ROW = {len(layout.position_rows)}",
        f"N_VELOCITY_ROW = {len(layout.velocity_rows)}",
        f"POSITION_ROW_NAMES = {tuple(r.name for r in layout.position_rows)!r}",
        f"VELOCITY_ROW_NAMES = {tuple(r.name for r in layout.velocity_rows)!r}",
        f"CONSTRAINT_NAMES = {rows.names if rows is not None else ()!r}",
        f"CONSTRAINT_KINDS = {rows.kinds if rows is not None else ()!r}",
        f"HOLONOMIC_ROWS = np.array({list(rows.holonomic_rows) if rows is not None else []!r}, dtype=np.int64)",
    ]
    parts = ["\n".join(constants)]
    h, m = len(layout.position_rows), len(layout.velocity_rows)
    jitted = {}  # kernel -> (lines, results) of its _jit helper
    for name, arrays, decorator in (("", True, None), ("_jit", False, KERNEL_DECORATOR)):
        for kernel, kernel_rows, width in (("constraint_residuals", None, 0),
                                           ("constraint_jacobian", layout.velocity_rows, layout.nv),
                                           ("position_jacobian", layout.position_rows, layout.nq)):  # fmt: skip
            if kernel_rows is None:
                body = _residuals_body(eom, arrays)
                parts.append(_residuals(name, body, h, arrays, decorator))
            else:
                body = _jacobian_body(eom, kernel_rows, width, arrays)
                parts.append(_jacobian(kernel, width, name, body, arrays, decorator))
            if not arrays:
                jitted[kernel] = body
    if fits(h, m):  # the bodies of the _jit helpers, written where the loops would call them
        parts.append(unrolled_project(h=h, nq=layout.nq, m=m, nv=layout.nv, residuals=jitted["constraint_residuals"],
                                      position_jacobian=jitted["position_jacobian"],
                                      velocity_jacobian=jitted["constraint_jacobian"],
                                      iterations=PROJECTION_ITERATIONS, tolerance=PROJECTION_TOLERANCE))  # fmt: skip
    else:
        parts.append(project_source(h, layout.nq, m, layout.nv))
    return "\n\n\n".join(parts) + "\n"


def project_source(h: int, nq: int, m: int, nv: int) -> str:
    """The ``project`` kernel of h position rows on nq positions and m velocity rows on nv velocities.

    Its scratch arrays are on the stack (``stack_array.py``, sizes as literals, at least 1):
    the kernel allocates nothing, so its object code loads without numba."""
    sizes = {"H1": max(h, 1), "M1": max(m, 1), "NQ": max(nq, 1), "NV": max(nv, 1)}
    text = PROJECT.strip("\n").format(ITERATIONS=PROJECTION_ITERATIONS, TOLERANCE=repr(PROJECTION_TOLERANCE), **sizes)
    return "from mechc.codegen.lazy_jit import stack_matrix, stack_vector\n\n\n" + text


def _residuals_body(eom: EquationsOfMotion, arrays: bool) -> tuple[list[str], list[str]]:
    """(lines, results) of φ of the position rows, then g of the velocity rows."""
    layout = eom.layout
    return KernelWriter(eom, arrays=arrays).body([r.residual for r in layout.position_rows + layout.velocity_rows])


def _jacobian_body(eom: EquationsOfMotion, rows, width: int, arrays: bool) -> tuple[list[str], list[str]]:
    """(lines, results) of the rows' Jacobian, row by row (G = ∂g/∂v, m × nv; ∂φ/∂q, h × nq)."""
    return KernelWriter(eom, arrays=arrays).body([row.jacobian[i] for row in rows for i in range(width)])


def _residuals(suffix: str, body, h: int, arrays: bool, decorator: str | None) -> str:
    """``constraint_residuals(t, x, p, position, velocity)``: φ of the h position rows, g of the velocity rows."""
    lines, results = body
    lines = list(lines) + [f"    position[{a}] = {value}" for a, value in enumerate(results[:h])]
    lines += [f"    velocity[{k}] = {value}" for k, value in enumerate(results[h:])]
    return _function(f"constraint_residuals{suffix}(t, x, p, position, velocity)", lines, arrays, decorator)


def _jacobian(kernel: str, width: int, suffix: str, body, arrays: bool, decorator: str | None) -> str:
    """``constraint_jacobian(t, x, p, out)``: G = ∂g/∂v of the velocity rows (eqs. 4.4, 4.88), m × nv;
    ``position_jacobian(t, x, p, out)``: ∂φ/∂q of the position rows, h × nq."""
    lines, results = body
    body = list(lines) + [f"    out[{e // width}, {e % width}] = {value}" for e, value in enumerate(results)]
    return _function(f"{kernel}{suffix}(t, x, p, out)", body, arrays, decorator)


def _function(signature: str, body: list[str], arrays: bool, decorator: str | None) -> str:
    if arrays:  # plain numpy, for the checks at the initial state: inf and NaN are reported there
        body = quietly(body)
    head = [decorator] if decorator else []
    return "\n".join(head + [f"def {signature}:", *body, "    return None"])
