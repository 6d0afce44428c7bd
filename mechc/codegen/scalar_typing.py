"""Type scalar arithmetic without numpy's ufunc tables: a quarter of the compile time of a kernel.

numba types ``a * b`` by trying each template of ``operator.mul`` in turn. Its numpy
template (``NumpyRulesArrayOperator``) first finds the ufunc loop of ``np.multiply`` for
the operand types and only then refuses operands that are not arrays. A generated kernel
is thousands of float operations, so that search is ~22 % of its compile time (measured:
the n = 10 chain's ``rhs`` and ``observe``, 2.7 -> 2.1 s of CPU). :func:`install` makes the
template refuse scalar operands before the search, which is the answer it gives after it
anyway (same types, same machine code); numba versions without that template are left
alone.
"""

from __future__ import annotations

import threading

_INSTALLED = False
_LOCK = threading.Lock()


def install() -> None:
    """Short-circuit numba's numpy operator template for operands that are not arrays (idempotent)."""
    global _INSTALLED
    if _INSTALLED:
        return
    with _LOCK:
        if _INSTALLED:
            return
        try:
            from numba.core import types
            from numba.core.typing.npydecl import NumpyRulesArrayOperator
        except ImportError:  # pragma: no cover - a numba without the template
            _INSTALLED = True
            return
        original = NumpyRulesArrayOperator.generic

        def generic(self, args, kws):
            if not kws and not any(
                isinstance(a.type if isinstance(a, types.Optional) else a, types.ArrayCompatible) for a in args
            ):
                return None  # what the template returns for operands without an array, after the ufunc search
            return original(self, args, kws)

        NumpyRulesArrayOperator.generic = generic
        _INSTALLED = True
