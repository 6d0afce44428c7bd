"""Kernels of the Hamiltonian structure, for the structure-preserving integrators.

Every generated module defines all of them, so that every pasted integrator loop
resolves its globals; numba compiles a kernel only when a loop that calls it runs.

* ``hamiltonian_gradient(t, x, p, out)``: ∂H/∂x (eq. 4.172), jitted;
* ``structure(t, x, p, S, f)``: S = J − R and f = g u + (0, Q), jitted;
* ``initial_momenta(t, x, p, out)``: p = ∂L/∂q̇ at x = (q, q̇) for a Legendre transform
  (eq. 4.142), plain numpy, called once for the initial state.

Models without the structure get stubs that return ``NO_STRUCTURE``; Python refuses
those integrators for them before a loop is called.
"""

from __future__ import annotations

from ..derive import EquationsOfMotion
from .kernels import KERNEL_DECORATOR, _KernelWriter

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
    return "\n\n\n".join([_gradient(eom), _structure(eom), _initial_momenta(eom)]) + "\n"


def _gradient(eom: EquationsOfMotion) -> str:
    header = [KERNEL_DECORATOR, "def hamiltonian_gradient(t, x, p, out):"]
    if eom.structure is None:
        return "\n".join(header + [f"    return {NO_STRUCTURE}"])
    lines, results = _KernelWriter(eom).body(list(eom.structure.gradient))
    body = lines + [f"    out[{i}] = {value}" for i, value in enumerate(results)]
    return "\n".join(header + body + ["    return 0"])


def _structure(eom: EquationsOfMotion) -> str:
    header = [KERNEL_DECORATOR, "def structure(t, x, p, S, f):"]
    if eom.structure is None:
        return "\n".join(header + [f"    return {NO_STRUCTURE}"])
    s = eom.structure
    N = len(eom.state)
    entries = [s.structure[i][j] for i in range(N) for j in range(N)] + list(s.forcing)
    lines, results = _KernelWriter(eom).body(entries)
    body = list(lines)
    body += [f"    S[{i}, {j}] = {results[i * N + j]}" for i in range(N) for j in range(N)]
    body += [f"    f[{i}] = {value}" for i, value in enumerate(results[N * N :])]
    return "\n".join(header + body + ["    return 0"])


def _initial_momenta(eom: EquationsOfMotion) -> str:
    """p(q, q̇) with x = (q, q̇): the Lagrangian state's symbols are the solve's unknowns here."""
    header = ["def initial_momenta(t, x, p, out):", '    """p = ∂L/∂q̇ at x = (q, q̇) (Legendre transform, eq. 4.142)."""']
    if not eom.initial_momenta:
        return "\n".join(header + ["    return None"])
    n = len(eom.coordinate_names)
    writer = _KernelWriter(eom)
    # The momenta expressions use the rate symbols q_dot; load them from x[n + i].
    import symengine as se

    for i, name in enumerate(eom.coordinate_names):
        writer._declare(se.Symbol(f"{name}_dot"), f"_qd{i}", f"x[{n + i}]")
    lines, results = writer.body(list(eom.initial_momenta))
    body = lines + [f"    out[{i}] = {value}" for i, value in enumerate(results)]
    return "\n".join(header + body + ["    return None"])
