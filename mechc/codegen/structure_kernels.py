"""Kernels of the Hamiltonian structure, for the structure-preserving integrators.

Kernels in the calling convention of :mod:`mechc.codegen.kernel_abi`, compiled when an
integrator that needs them first runs:

* ``hamiltonian_gradient(t, x, p, out)``: ∂H/∂x (eq. 4.172);
* ``structure(t, x, p, out)``: S = J − R row by row into out[:N²], then f = g u + (0, Q);
* ``initial_momenta(t, x, p, out)``: p = ∂L/∂q̇ at x = (q, q̇) for a Legendre transform
  (eq. 4.142), plain numpy, called once for the initial state.

A model without the structure has neither kernel (``HAS_STRUCTURE = False``); Python
refuses the integrators that need them before a driver is called, and the drivers get
a stand-in that returns ``NO_STRUCTURE``.
"""

from __future__ import annotations

from ..derive import EquationsOfMotion
from .kernel_writer import KernelWriter

NO_STRUCTURE = 7


def structure_constants(eom: EquationsOfMotion) -> list[str]:
    s = eom.structure
    return [
        f"HAS_STRUCTURE = {s is not None!r}",
        f"SEPARABLE = {bool(s is not None and s.separable)!r}",
        f"N_COORDINATE = {s.n_coordinates if s is not None else len(eom.coordinate_names)}",
        f"HAS_INITIAL_MOMENTA = {bool(eom.initial_momenta)!r}",
    ]


def structure_kernel_sources(eom: EquationsOfMotion) -> str:
    parts = [_initial_momenta(eom)]
    if eom.structure is not None:
        parts = [_gradient(eom), _structure(eom), *parts]
    return "\n\n\n".join(parts) + "\n"


def structure_kernel_names(eom: EquationsOfMotion) -> tuple[str, ...]:
    """The structure kernels the module of ``eom`` defines."""
    return ("hamiltonian_gradient", "structure") if eom.structure is not None else ()


def _gradient(eom: EquationsOfMotion) -> str:
    lines, results = KernelWriter(eom).body(list(eom.structure.gradient))
    body = lines + [f"    out[{i}] = {value}" for i, value in enumerate(results)]
    return "\n".join(["def hamiltonian_gradient(t, x, p, out):", *body, "    return 0"])


def _structure(eom: EquationsOfMotion) -> str:
    s = eom.structure
    N = len(eom.state)
    entries = [s.structure[i][j] for i in range(N) for j in range(N)] + list(s.forcing)
    lines, results = KernelWriter(eom).body(entries)
    body = list(lines)
    body += [f"    out[{i * N + j}] = {results[i * N + j]}" for i in range(N) for j in range(N)]
    body += [f"    out[{N * N + i}] = {value}" for i, value in enumerate(results[N * N :])]
    return "\n".join(["def structure(t, x, p, out):", '    """S = J − R row by row, then f = g u + (0, Q)."""', *body,
                      "    return 0"])  # fmt: skip


def _initial_momenta(eom: EquationsOfMotion) -> str:
    """p(q, q̇) with x = (q, q̇): the Lagrangian state's symbols are the solve's unknowns here."""
    header = ["def initial_momenta(t, x, p, out):", '    """p = ∂L/∂q̇ at x = (q, q̇) (Legendre transform, eq. 4.142)."""']
    if not eom.initial_momenta:
        return "\n".join(header + ["    return None"])
    n = len(eom.coordinate_names)
    writer = KernelWriter(eom)
    # The momenta expressions use the rate symbols q_dot; load them from x[n + i].
    import symengine as se

    for i, name in enumerate(eom.coordinate_names):
        writer._declare(se.Symbol(f"{name}_dot"), f"_qd{i}", f"x[{n + i}]")
    lines, results = writer.body(list(eom.initial_momenta))
    body = lines + [f"    out[{i}] = {value}" for i, value in enumerate(results)]
    return "\n".join(header + body + ["    return None"])
