"""Generate the source of the kernels of one model (the module ABI in docs/architecture.md).

Every kernel reads the state ``x`` and parameters ``p`` into locals, evaluates its
expressions after common-subexpression elimination, and writes its outputs
(``kernel_writer``). The right-hand side is ``rhs_kernel``'s (its unrolled solves
``unrolled_solves``), ``observe`` is ``observe_kernel``'s; ``events`` and ``mass_matrix``
are written here.

The kernels the integrator drivers call (``rhs``, ``events``, ``observe``, and the
structure and constraint kernels) are plain functions of scalars and pointers in the
calling convention of :mod:`mechc.codegen.kernel_abi`; :mod:`mechc.codegen.native`
compiles each with ``numba.cfunc`` when a run first needs it. ``mass_matrix`` and
``body_poses`` (checks at the initial state, the 3D view) stay plain numpy: they cost no
JIT time.
"""
from __future__ import annotations

from ..derive import EquationsOfMotion
from .kernel_writer import KernelWriter, quietly
from .observe_kernel import observe_source
from .pose_kernel import body_poses_source
from .rhs_kernel import rhs_source
from .solve_helpers import HELPERS


def kernel_sources(eom: EquationsOfMotion) -> str:
    """Source of ``rhs``, ``events``, ``observe``, ``mass_matrix`` and ``body_poses`` for ``eom``."""
    writer = KernelWriter(eom)
    numpy_writer = KernelWriter(eom, arrays=True)
    from .table_helpers import table_helper_sources

    helpers = "\n\n\n".join(filter(None, [HELPERS.strip("\n"), table_helper_sources(getattr(eom, "tables", ()))]))
    parts = [helpers, rhs_source(eom, writer), _events(eom, writer), _mass_matrix(eom, numpy_writer)]
    parts.append(observe_source(eom, KernelWriter(eom)))
    parts.append(body_poses_source(eom, KernelWriter(eom, arrays=True, rows=True)))
    return "\n\n\n".join(parts) + "\n"


def _mass_matrix(eom: EquationsOfMotion, writer: KernelWriter) -> str:
    """``mass_matrix(t, x, p, out)``: M = ∂²T/∂q̇² (symmetric; not the KKT matrix of a constrained solve)."""
    n = eom.mass_size
    pairs = [(i, j) for i in range(n) for j in range(i + 1)]
    recursive = eom.recursive_solve
    if recursive is not None and recursive.mass_entries:  # M by the composite-rigid-body recursion
        lines, results = writer.sequence(recursive.mass_steps, recursive.mass_entries, prefix="_m", loaded=set())
    else:
        lines, results = writer.body([eom.mass_matrix[i][j] for i, j in pairs])
    # Plain numpy, not jitted: it is called once per run, for the checks at the initial state.
    body = list(lines)
    for (i, j), value in zip(pairs, results):
        body.append(f"    out[{i}, {j}] = {value}")
        if i != j:
            body.append(f"    out[{j}, {i}] = out[{i}, {j}]")
    return "\n".join(["def mass_matrix(t, x, p, out):", *quietly(body), "    return None"])


def _events(eom: EquationsOfMotion, writer: KernelWriter) -> str:
    """``events(t, x, p, out)``: the stop-condition values (a crossing of zero ends the run)."""
    lines, results = writer.body([stop.expression for stop in eom.stop_conditions])
    out = ["def events(t, x, p, out):", *lines]
    out += [f"    out[{k}] = {value}" for k, value in enumerate(results)]
    out.append("    return 0")
    return "\n".join(out)
