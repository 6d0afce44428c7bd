"""The kernels of a generated module called from Python, with numpy arrays checked first.

For the checks at the initial state, ``mechc trim``, the tests and any Python user:
``kernels.rhs(t, x, p, dx)`` and the like call the machine code through ctypes with
pointers to the arrays' data. Machine code trusts the buffers it is given, so every array
is checked against the model's sizes (and dtype, contiguity, writability) before the call;
a wrong one is a ``TypeError`` or ``ValueError`` naming it, never a write past its end.
"""

from __future__ import annotations

import ctypes

import numpy as np

_POINTER = ctypes.POINTER(ctypes.c_double)


class KernelCalls:
    """The Python-facing calls of :class:`~mechc.codegen.native.ModelKernels` (which gives ``machine``,
    ``has`` and the sizes ``n_state``, ``n_param``, ``n_rates``, ``n_event``, ``n_observed``)."""

    def call(self, name: str, t: float, x: np.ndarray, p: np.ndarray, *outputs: np.ndarray) -> int:
        """Call kernel ``name`` from Python: ``x`` may be updated in place (``project``), ``outputs`` are written.

        ``outputs``: (out,) for the KERNEL signature, (rates, out) for ``observe``, () for ``project``.
        """
        n = self.n_state
        sizes = {"rhs": (self.n_rates,), "events": (self.n_event,), "project": (), "observe": (self.n_rates, self.n_observed),
                 "hamiltonian_gradient": (n,), "structure": (n * n + n,)}[name]  # fmt: skip
        if len(outputs) != len(sizes):
            raise TypeError(f"kernel `{name}` takes {len(sizes)} output arrays; got {len(outputs)}")
        _check(x, n, "x", writable=name == "project")
        _check(p, self.n_param, "p")
        for array, size in zip(outputs, sizes):
            _check(array, size, "out", writable=True)
        pointers = [_pointer(a) for a in (x, p, *outputs)] + ([_pointer(x)] if not outputs else [])
        return int(self.machine(name).ctypes(float(t), *pointers))

    # The kernels by name, for Python callers, with the arrays they had before the ABI of pointers.

    def rhs(self, t: float, x: np.ndarray, p: np.ndarray, dx: np.ndarray) -> int:
        """ẋ at (t, x) into ``dx`` (N_STATE values); 0, or 5/6 when the solve is singular."""
        rates = np.empty(self.n_rates)
        code = self.call("rhs", t, _input(x), _input(p), rates)
        dx[: self.n_state] = rates[: self.n_state]
        return code

    def rates(self, t: float, x: np.ndarray, p: np.ndarray) -> tuple[int, np.ndarray]:
        """(code, rates): ẋ and then the logged unknowns v, as the drivers see them."""
        rates = np.empty(self.n_rates)
        return self.call("rhs", t, _input(x), _input(p), rates), rates

    def events(self, t: float, x: np.ndarray, p: np.ndarray, out: np.ndarray) -> int:
        return self.call("events", t, _input(x), _input(p), out) if self.has("events") else 0

    def project(self, t: float, x: np.ndarray, p: np.ndarray) -> int:
        """Move ``x`` (writable, C-contiguous float64) onto the constraints in place; 0, or 6 when singular."""
        return self.call("project", t, x, _input(p)) if self.has("project") else 0

    def observe(self, t: float, x: np.ndarray, p: np.ndarray, out: np.ndarray) -> int:
        """The observed quantities at (t, x), as a run stores them (NaN where they need rates that fail)."""
        x, p = _input(x), _input(p)
        code, rates = self.rates(t, x, p)
        if code != 0:
            rates[:] = np.nan
        self.call("observe", t, x, p, rates, out)
        return code

    def hamiltonian_gradient(self, t: float, x: np.ndarray, p: np.ndarray, out: np.ndarray) -> int:
        return self.call("hamiltonian_gradient", t, _input(x), _input(p), out)

    def structure(self, t: float, x: np.ndarray, p: np.ndarray, S: np.ndarray, f: np.ndarray) -> int:
        """S = J − R and f = g u + (0, Q) at (t, x)."""
        n = self.n_state
        out = np.empty(n * n + n)
        code = self.call("structure", t, _input(x), _input(p), out)
        S[:, :] = out[: n * n].reshape(n, n)
        f[:] = out[n * n :]
        return code


def _input(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64)


def _check(a, size: int, name: str, *, writable: bool = False) -> None:
    if not isinstance(a, np.ndarray) or a.dtype != np.float64 or not a.flags.c_contiguous:
        raise TypeError(f"`{name}` must be a C-contiguous float64 numpy array; got {type(a).__name__}")
    if a.size < size:
        raise ValueError(f"`{name}` needs at least {size} values; got {a.size}")
    if writable and not a.flags.writeable:
        raise ValueError(f"`{name}` is written by the kernel and must be writable")


def _pointer(a: np.ndarray):
    return a.ctypes.data_as(_POINTER)
