"""The calling convention between a model's kernels and the integrator drivers.

A generated module defines each kernel as a plain function of scalars and pointers;
mechc compiles it per model with ``numba.cfunc`` (:mod:`mechc.codegen.native`), and the
integrator drivers, compiled once for every model (:mod:`mechc.simulate.drivers`), call
it through a numba first-class function of one of two signatures:

* ``KERNEL``  ``int64 (t: float64, x: float64*, p: float64*, out: float64*)``
* ``OBSERVE`` ``int64 (t: float64, x: float64*, p: float64*, rates: float64*, out: float64*)``

Every kernel returns 0, or an outcome code (5 singular mass matrix, 6 singular
constraints, 7 no Hamiltonian structure). What ``out`` holds:

| kernel | signature | out |
|---|---|---|
| ``rhs`` | KERNEL | the rates: ẋ (N_STATE values), then the logged unknowns v (N_RATES − N_STATE) |
| ``events`` | KERNEL | the N_EVENT stop-condition values |
| ``project`` | KERNEL | unused; moves x onto the constraints in place |
| ``hamiltonian_gradient`` | KERNEL | ∂H/∂x (N_STATE values) |
| ``structure`` | KERNEL | S = J − R row by row (N_STATE² values), then f = g u + (0, Q) (N_STATE) |
| ``observe`` | OBSERVE | the N_OBSERVED observed quantities at (t, x), given the rates there |

The pointers address C-contiguous float64 buffers that the caller owns. This module
imports no numba: :func:`signatures` builds the numba types when asked.
"""

from __future__ import annotations

import functools

KERNEL_NAMES = ("rhs", "events", "project", "hamiltonian_gradient", "structure", "observe")
OBSERVE_KERNEL = "observe"
# Pointer arguments after t of each kind of kernel.
_POINTERS = {"KERNEL": 3, "OBSERVE": 4}


@functools.lru_cache(maxsize=1)
def signatures() -> dict[str, object]:
    """``{"KERNEL": ..., "OBSERVE": ...}``: the numba signatures of the two kinds of kernel."""
    from numba import types

    pointer = types.CPointer(types.float64)
    return {kind: types.int64(types.float64, *[pointer] * count) for kind, count in _POINTERS.items()}


def signature_source(kind: str) -> str:
    """The signature of ``kind`` as numba source text (``from numba import types``), for generated modules."""
    pointers = ", ".join(["types.CPointer(types.float64)"] * _POINTERS[kind])
    return f"types.int64(types.float64, {pointers})"


def signature_of(name: str):
    """The numba signature of kernel ``name``."""
    return signatures()["OBSERVE" if name == OBSERVE_KERNEL else "KERNEL"]
