"""How the integrator loops become source text for the generated module.

numba caches a jitted loop on disk only when the loop calls the model's
right-hand side as a module-level global (a kernel passed as an argument makes
numba recompile in every process, about 2 s each time). So each loop is written
here as real, importable Python that calls the globals of the generated module
by name, and :func:`njit_source` turns it into text that the code generator
pastes beside the model's kernels (docs/architecture.md, stage ``mechc.codegen``).

Why ``inspect.getsource`` of real functions rather than a string literal: the
loops are then ordinary Python that linters, editors and coverage see, and a
typo is an import-time error here instead of a numba error in a generated file.

The names below are stand-ins for the generated module's ABI so that the loop
modules import cleanly; they are never called (the generated module defines
the real ones, and the pasted loop text resolves its globals there).
"""

from __future__ import annotations

import inspect
import re
import textwrap
from collections.abc import Callable, Mapping

N_STATE = 0  # generated: number of state variables, x = [q, q_dot]
N_EVENT = 0  # generated: number of stop conditions
N_OBSERVED = 0  # generated: number of observed quantities


def rhs(t, x, p, dx):  # pragma: no cover - stand-in, see module docstring
    """Generated: writes dx/dt into ``dx``; returns 0, or 5 for a singular mass matrix."""
    raise NotImplementedError("rhs is defined by the generated module")


def events(t, x, p, out):  # pragma: no cover - stand-in
    """Generated: writes the N_EVENT stop-condition values into ``out``."""
    raise NotImplementedError("events is defined by the generated module")


def project(t, x, p):  # pragma: no cover - stand-in
    """Generated: moves x onto the constraints in place; returns 0, or 6 when they are singular."""
    raise NotImplementedError("project is defined by the generated module")


def observe(t, x, p, out):  # pragma: no cover - stand-in
    """Generated: writes the N_OBSERVED observed quantities into ``out``; returns 0 when fine."""
    raise NotImplementedError("observe is defined by the generated module")


N_COORDINATE = 0  # generated: n of a canonical state x = (q, p)


def _solve_general(A, b):  # pragma: no cover - stand-in
    """Generated: solves A v = b in place by LU; returns 0, or 6 when A is singular."""
    raise NotImplementedError("_solve_general is defined by the generated module")


def hamiltonian_gradient(t, x, p, out):  # pragma: no cover - stand-in
    """Generated: writes ∂H/∂x into ``out``; returns 0, or 7 when the model has no Hamiltonian structure."""
    raise NotImplementedError("hamiltonian_gradient is defined by the generated module")


def structure(t, x, p, S, f):  # pragma: no cover - stand-in
    """Generated: writes S = J − R and f = g u + (0, Q) at (t, x); returns 0, or 7 without structure."""
    raise NotImplementedError("structure is defined by the generated module")


# nogil: the loops run in a worker thread so that Ctrl-C reaches the main thread (integrators/_interruptible.py);
# error_model="numpy": a float division by zero gives inf or nan (then an outcome), never a ZeroDivisionError.
LOOP_DECORATOR = '@njit(cache=True, nogil=True, error_model="numpy")'


def njit_source(*functions: Callable, rename: Mapping[str, str] | None = None) -> str:
    """The source of ``functions``, each preceded by ``LOOP_DECORATOR``, ready to paste.

    ``rename`` maps a function's name to the name it gets in the pasted text; shared
    helpers get an integrator prefix there so that pasting several integrators'
    sources into one module defines every helper once.
    """
    rename = dict(rename or {})
    pieces = []
    for function in functions:
        text = textwrap.dedent(inspect.getsource(function))
        if text.lstrip().startswith("@"):
            raise ValueError(f"{function.__name__} must be a plain function; njit_source adds the decorator")
        new_name = rename.get(function.__name__, function.__name__)
        text = re.sub(rf"^def {function.__name__}\(", f"def {new_name}(", text, count=1)
        pieces.append(LOOP_DECORATOR + "\n" + text)
    return "\n\n".join(pieces) + "\n"
