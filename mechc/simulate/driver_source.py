"""How the integrator drivers become the source text of one module, compiled once for every model.

Each driver and step is written as real, importable Python in
``mechc/simulate/integrators/_*.py`` (linters, editors and coverage see it; a typo is an
import-time error there, not a numba error in a generated file), and :func:`njit_source`
turns it into text that :mod:`mechc.simulate.driver_module` assembles into the driver
module. The drivers take the model's kernels as numba first-class function arguments
(:mod:`mechc.codegen.kernel_abi`) and every size from their array arguments, so their
machine code is the same for every model: numba compiles each once and caches it.

Why a written module rather than a package module with ``cache=True``: numba's cache
entry of a function is keyed by the text of the file that defines it, not by the files
of the functions it calls. One file holding every function the drivers call, named after
mechc's own digest (which covers every file its text is assembled from), can never serve
machine code of an older step or helper.

``address`` below is a stand-in so that the driver pieces import cleanly; the driver
module defines the real one (a numba intrinsic).
"""

from __future__ import annotations

import inspect
import re
import textwrap
from collections.abc import Callable, Collection, Mapping

DRIVER_DECORATOR = '@njit(cache=True, nogil=True, error_model="numpy", no_cpython_wrapper=True, no_cfunc_wrapper=True, _nrt=False)'


def address(array):  # pragma: no cover - stand-in, see module docstring
    """Driver module: the data pointer (float64*) of a C-contiguous float64 array, for a kernel call."""
    raise NotImplementedError("address is defined by the driver module")


class DriverText:
    """An integrator's ``DRIVER_SOURCE``, assembled on first read (assign it unannotated: a dataclass reads
    each annotated class attribute while it builds the class): reading the pieces' source
    (``inspect.getsource``) costs milliseconds an integrator, which a warm run, loading the kept
    entries by a key that needs no text (``native_driver``), never pays."""

    def __init__(self, build: Callable[[], str]):
        self._build, self._text = build, None

    def __get__(self, instance, owner=None) -> str:
        if self._text is None:
            self._text = self._build()
        return self._text


def njit_source(*functions: Callable, rename: Mapping[str, str] | None = None, inline: Collection[str] = ()) -> str:
    """The source of ``functions``, each preceded by :data:`DRIVER_DECORATOR`, ready to paste.

    ``rename`` maps a function's name to the name it gets in the pasted text; the functions
    named in ``inline`` get ``forceinline=True`` (LLVM inlines them into their callers).
    :data:`DRIVER_DECORATOR` leaves out the wrappers for calls from Python (and through a C
    pointer): these functions are called only from the drivers' entries, so numba would
    build, optimise and emit that code for nothing (``driver_module`` docstring).
    """
    rename = dict(rename or {})
    pieces = []
    for function in functions:
        text = textwrap.dedent(inspect.getsource(function))
        if text.lstrip().startswith("@"):
            raise ValueError(f"{function.__name__} must be a plain function; njit_source adds the decorator")
        new_name = rename.get(function.__name__, function.__name__)
        text = re.sub(rf"^def {function.__name__}\(", f"def {new_name}(", text, count=1)
        decorator = DRIVER_DECORATOR.replace(")", ", forceinline=True)") if function.__name__ in inline else DRIVER_DECORATOR
        pieces.append(decorator + "\n" + text)
    return "\n\n".join(pieces) + "\n"
