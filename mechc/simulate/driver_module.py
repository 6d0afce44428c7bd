"""The integrator drivers of every model: one generated module, compiled once per installation.

The module's text is assembled from the real Python of ``mechc/simulate/integrators``
(each integrator's ``DRIVER_SOURCE``, the shared pieces, the Newton helpers and the LU
solve of the code generator), written into mechc's cache directory under the SHA-256 of
that text (``mechc_drivers_<digest>.py``, through the cache's own ``write_module`` and
``import_module_file``) and imported. Its drivers take the model's kernels as numba
first-class functions (:mod:`mechc.codegen.kernel_abi`), so numba compiles each driver
once, on its first run, caches it beside the module, and every later model and process
loads it: the first run of a new model compiles only that model's kernels. Any change to
a driver, step or helper changes the text, hence the module, hence the cache entry.

LLVM's loop vectorizer is switched off while a driver compiles: on the short loops over
a state of a few entries its run-time checks cost more than they save (measured, RK4 on
a 4-state model: 0.26 -> 0.21 µs per step; no difference at 100 states, where the model's
kernels dominate).
"""

from __future__ import annotations

import functools
import hashlib
import os
import threading
import warnings
from types import ModuleType

import numpy as np

from ..codegen.kernel_abi import signature_source
from ..codegen.module_loader import GENERATED_HEADER
from ..codegen.solve_helpers import SOLVE_GENERAL
from .driver_source import njit_source
from .integrators._events import INLINED, SHARED_HELPERS
from .integrators._fixed_step_driver import NEWTON_HELPERS

NO_STRUCTURE = 7
_LOCK = threading.Lock()

HEADER = GENERATED_HEADER + f'''from numba import cfunc, types
from numba.extending import intrinsic

# The integrator drivers of every model (mechc/simulate/driver_module.py).

KERNEL = {signature_source("KERNEL")}
OBSERVE = {signature_source("OBSERVE")}


@intrinsic
def address(typingctx, array):
    """The data pointer of a C-contiguous float64 array, as the float64* of a kernel argument."""
    if not isinstance(array, types.Array) or array.dtype != types.float64 or array.layout != "C":
        return None

    def codegen(context, builder, signature, arguments):
        return context.make_array(signature.args[0])(context, builder, value=arguments[0]).data

    return types.CPointer(types.float64)(array), codegen


@cfunc(KERNEL, cache=True)
def absent_kernel(t, x, p, out):
    """Stands for a kernel the model does not define (Python never lets a driver call it)."""
    return {NO_STRUCTURE}


@cfunc(OBSERVE, cache=True)
def absent_observe(t, x, p, rates, out):
    """Stands for ``observe`` in a run that stores no observed quantities."""
    return 0
'''


def driver_module_source() -> str:
    """The whole text of the driver module."""
    from .integrators.names import registered_integrators  # the registry imports the integrators

    parts = [HEADER, SOLVE_GENERAL.strip("\n"), njit_source(*SHARED_HELPERS, inline=INLINED), njit_source(*NEWTON_HELPERS)]
    parts += [cls.DRIVER_SOURCE for cls in registered_integrators()]
    return "\n\n".join(part.strip("\n") for part in parts) + "\n"


@functools.lru_cache(maxsize=1)
def driver_module() -> ModuleType:
    """The imported driver module (written into the cache directory first if it is not there)."""
    from ..codegen.module_loader import load_generated_module

    source = driver_module_source()
    name = f"mechc_drivers_{hashlib.sha256(source.encode()).hexdigest()[:20]}"
    return load_generated_module(source, module_name=name)


def run_driver(name: str, *arguments) -> None:
    """Call driver ``name`` of the driver module; its first call compiles it (or loads it from numba's cache).

    The driver runs interruptibly (``integrators/_interruptible.py``): it takes the interrupt
    flag as its last argument, and Ctrl-C ends it with code 9 and the rows computed so far.

    Later calls go straight to the compiled entry point: numba's own dispatch would type
    the six first-class function arguments on every call (about 0.1 ms, 0.01 µs per step
    of a 10 000-step run). The arrays always come in the dtypes of ``loop_arguments``.
    """
    from .integrators._interruptible import run_interruptibly

    entry = _ENTRIES.get(name)
    if entry is None:
        entry = _compiled_entry(name, (*arguments, np.zeros(1, dtype=np.int64)))
    run_interruptibly(entry, *arguments)


_ENTRIES: dict[str, object] = {}


def _compiled_entry(name: str, arguments: tuple):
    """Compile (or load) driver ``name`` for the types of ``arguments``, loop vectorizer off; its entry point."""
    import numba

    driver = getattr(driver_module(), name)
    types = tuple(numba.typeof(a) for a in arguments)
    with _LOCK, warnings.catch_warnings():
        warnings.simplefilter("ignore", numba.NumbaExperimentalFeatureWarning)  # first-class function types
        if types not in driver.overloads:
            from ..codegen.scalar_typing import install

            install()
            saved = numba.config.LOOP_VECTORIZE
            numba.config.LOOP_VECTORIZE = 0
            try:
                with _compile_lock(name):  # numba's compile loads from its cache first: what another process wrote
                    driver.compile(types)
            finally:
                numba.config.LOOP_VECTORIZE = saved
        _ENTRIES[name] = driver.overloads[types].entry_point
    return _ENTRIES[name]


def _compile_lock(name: str):
    """The lock of driver ``name`` (``codegen/file_lock.py``) while it compiles or loads.

    A process that needs a driver another one is compiling waits, and its ``compile`` then
    finds the machine code in numba's cache (numba writes an entry whole, by rename).
    """
    from ..codegen.cache_dir import cache_directory
    from ..codegen.file_lock import exclusive

    return exclusive(cache_directory(), f"{driver_module().__name__}.{name}")


def is_driver_cached(name: str) -> bool:
    """Whether driver ``name`` is compiled in this process or in numba's cache (its first run then compiles nothing)."""
    driver = getattr(driver_module(), name)
    if driver.overloads:
        return True
    try:  # numba's cache index beside the module: an internal detail, so only a hint for messages
        return os.path.exists(driver._cache._cache_file._index_path)
    except AttributeError:  # pragma: no cover - another numba version
        return False


def absent_kernel():
    """The stand-in for a kernel a model does not define (returns NO_STRUCTURE, never called by a driver)."""
    return driver_module().absent_kernel


def absent_observe():
    """The stand-in for ``observe`` in a run without observed quantities."""
    return driver_module().absent_observe
