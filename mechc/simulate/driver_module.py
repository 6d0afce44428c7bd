"""The integrator drivers of every model: one generated module, compiled once per installation.

The module's text is assembled from the real Python of ``mechc/simulate/integrators``
(each integrator's ``DRIVER_SOURCE``, the shared pieces, the Newton helpers and the LU
solve of the code generator), written into mechc's cache directory under mechc's own digest
(``mechc_drivers_<digest>.py``, ``native_driver.module_name``: every file of the package, which
the text is assembled from; through the cache's own ``write_module`` and ``import_module_file``)
and imported when something is to be compiled. Its drivers take the
model's kernels as numba first-class functions (:mod:`mechc.codegen.kernel_abi`); each is
compiled as its C entry point (:mod:`.driver_entry`), once, on the first run of the
installation, and mechc keeps its object code (:mod:`.native_driver`): every later model
and process loads it without numba and calls it through ctypes, so the first run of a new
model compiles only that model's kernels. Any change to a driver, step or helper (to any file
of mechc) changes the digest, hence the module, hence the cache entries.

What that first compile costs is numba's per-function work (typing, lowering, LLVM
optimisation and machine code for every function it compiles, then the optimisation and
machine code of all of them again, linked, in the entry), so the module keeps it to one pass
per function: the driver is its entry (no numba function of its own); the steps and helpers
are numba functions (``cache=True``: a helper another driver compiled is loaded from numba's
cache) without the CPython and C wrappers numba would add for calls from Python
(``no_cpython_wrapper``, ``no_cfunc_wrapper``: only the entries call them) and without numba's
runtime (``_nrt=False``: nothing allocates, so no reference counts are generated); the short
ones the loop calls every step are inlined by LLVM (``forceinline``: numba's IR inlining
re-types the callee at every call site, which costs more than a separate compile); and no
helper is called with a literal argument (``int(0)``, not ``0``), which numba would compile a
second version of it for. CPU s per driver on empty caches, each alone in a new process
(``benchmarks/driver_compile.py``), before -> after: rk4 3.0 -> 1.4, stormer_verlet 3.0 -> 1.5,
implicit_midpoint 4.1 -> 2.2, discrete_gradient 4.7 -> 2.5, dopri5 4.8 -> 2.8 (the five:
19.6 -> 10.4; in turn on one installation, helpers shared: 16.9 -> 8.4), no step slower.

LLVM's loop vectorizer is switched off while a driver compiles: on the short loops over
a state of a few entries its run-time checks cost more than they save (measured, RK4 on
a 4-state model: 0.26 -> 0.21 µs per step; no difference at 100 states, where the model's
kernels dominate).
"""

from __future__ import annotations

import functools
import threading
import warnings
from types import ModuleType

from ..codegen.kernel_abi import signature_source
from ..codegen.module_loader import GENERATED_HEADER
from ..codegen.solve_helpers import SOLVE_GENERAL
from .driver_entry import ENTRY_HELPERS, ENTRY_SUFFIX, driver_parameters, entry_source
from .driver_source import njit_source
from .integrators._events import INLINED, SHARED_HELPERS
from .integrators._fixed_step_driver import NEWTON_HELPERS

NO_STRUCTURE = 7
ENTRY_SIGNATURE = "types.int64(types.CPointer(types.int64), types.CPointer(types.float64))"
_LOCK = threading.Lock()

HEADER = GENERATED_HEADER + f'''from numba import types
from numba.core import cgutils
from numba.extending import intrinsic
from numba.np.arrayobj import populate_array

# The integrator drivers of every model (mechc/simulate/driver_module.py).

KERNEL = {signature_source("KERNEL")}
OBSERVE = {signature_source("OBSERVE")}
ENTRY = {ENTRY_SIGNATURE}


@intrinsic
def address(typingctx, array):
    """The data pointer of a C-contiguous float64 array, as the float64* of a kernel argument."""
    if not isinstance(array, types.Array) or array.dtype != types.float64 or array.layout != "C":
        return None

    def codegen(context, builder, signature, arguments):
        return context.make_array(signature.args[0])(context, builder, value=arguments[0]).data

    return types.CPointer(types.float64)(array), codegen
'''


@functools.lru_cache(maxsize=1)
def driver_module_source() -> str:
    """The whole text of the driver module."""
    from .integrators.names import registered_integrators  # the registry imports the integrators

    parts = [HEADER, SOLVE_GENERAL.strip("\n"), njit_source(*SHARED_HELPERS, inline=INLINED), njit_source(*NEWTON_HELPERS)]
    parts.append(ENTRY_HELPERS)
    for cls in registered_integrators():
        parts.append(entry_source(cls.DRIVER_SOURCE, cls.DRIVER))
    return "\n\n".join(part.strip("\n") for part in parts) + "\n"


@functools.lru_cache(maxsize=1)
def driver_module() -> ModuleType:
    """The imported driver module (written into the cache directory first if it is not there)."""
    from ..codegen.module_loader import load_generated_module

    from .native_driver import module_name

    return load_generated_module(driver_module_source(), module_name=module_name())


def run_driver(name: str, *arguments) -> None:
    """Call driver ``name`` of the driver module through its C entry point (``driver_entry.py``).

    The entry's machine code comes from mechc's object cache when another run compiled it
    (``native_driver.py``: no numba in this process), else numba compiles it now, once per
    installation (or loads it from numba's cache), and mechc keeps its object code. The
    driver runs interruptibly (``integrators/_interruptible.py``): it takes the interrupt
    flag as its last argument, and Ctrl-C ends it with code 9 and the rows computed so far.
    Kernels are given by address, arrays in the dtypes of ``loop_arguments``.
    """
    from .driver_entry import pack
    from .integrators._interruptible import run_interruptibly

    entry = entry_point(name + ENTRY_SUFFIX)
    parameters = driver_parameters_of(name)

    def loop(*values) -> None:
        words, numbers = pack(parameters, values)
        entry.function(words.ctypes.data, numbers.ctypes.data)

    run_interruptibly(loop, *arguments)


@functools.lru_cache(maxsize=None)
def driver_parameters_of(name: str) -> tuple[str, ...]:
    """The parameter names of driver ``name`` (``rk4_driver``), from its source."""
    from .integrators.names import registered_integrators

    for cls in registered_integrators():
        if cls.DRIVER == name:
            return driver_parameters(cls.DRIVER_SOURCE, name)
    raise KeyError(f"no integrator has the driver `{name}`")


_ENTRIES: dict[str, object] = {}


def entry_point(name: str):
    """The machine code of entry ``name`` of the driver module (``rk4_driver_c``):
    a :class:`~mechc.simulate.native_driver.EntryPoint`, loaded or compiled once per process."""
    entry = _ENTRIES.get(name)
    if entry is None:
        from . import native_driver

        with _LOCK:
            entry = _ENTRIES.get(name)
            if entry is None:
                entry = native_driver.load(name)
                if entry is None:
                    with _compile_lock(name):  # one process compiles; the others wait, then load what it wrote
                        entry = native_driver.load(name)
                        if entry is None:
                            entry = native_driver.keep(name, _compiled_cfunc(name))
                _ENTRIES[name] = entry
    return entry


def _compiled_cfunc(name: str):
    """Compile (or load from numba's cache) ``name`` of the driver module as a cfunc, loop vectorizer off."""
    import numba

    from ..codegen.lazy_jit import materialize
    from ..codegen.scalar_typing import install

    module = materialize(driver_module())
    signature = module.ENTRY
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", numba.NumbaExperimentalFeatureWarning)  # first-class function types
        install()
        saved = numba.config.LOOP_VECTORIZE
        numba.config.LOOP_VECTORIZE = 0
        try:
            # Not cached by numba (mechc keeps its object code; a cfunc numba loads from its own cache
            # has none left to keep); the steps and helpers it calls are, so a rebuilt entry reuses them.
            return numba.cfunc(signature, error_model="numpy", _nrt=False)(getattr(module, name))
        finally:
            numba.config.LOOP_VECTORIZE = saved


def _compile_lock(name: str):
    """The lock of entry ``name`` (``codegen/file_lock.py``) while it compiles.

    A process that needs a driver another one is compiling waits, and then loads the object
    code that one wrote (written whole, by rename, before the lock is released).
    """
    from ..codegen.cache_dir import cache_directory
    from ..codegen.file_lock import exclusive
    from .native_driver import module_name

    return exclusive(cache_directory(), f"{module_name()}.{name}")


def is_driver_cached(name: str) -> bool:
    """Whether driver ``name`` is in this process or in mechc's object cache (its first run then compiles nothing)."""
    from . import native_driver

    entry = name + ENTRY_SUFFIX
    return entry in _ENTRIES or native_driver.is_cached(entry)


def compiled_versions() -> int:
    """How many machine-code versions the driver module has in this process: its entry points and every
    signature of its numba functions. Model-independent: once a driver ran, no other model adds one."""
    from numba.core.registry import CPUDispatcher

    from ..codegen.lazy_jit import materialize

    module = materialize(driver_module())
    functions = [v for v in vars(module).values() if isinstance(v, CPUDispatcher) and v.py_func.__module__ == module.__name__]
    return len(_ENTRIES) + sum(len(function.signatures) for function in functions)


# The drivers' stand-ins for kernels a run does not have: int64 (float64, float64* × 3 or 4) returning
# a constant. Two instructions of LLVM IR, compiled in each process (a millisecond: nothing cached, no
# numba, no lock); they were numba cfuncs, whose compile lock the first model of every worker of a cold
# ``mechc check -j N`` waited on while one of them imported numba (0.3-0.5 s, measured).
_STAND_INS = {
    "absent_kernel": (3, NO_STRUCTURE),  # a kernel the model does not define (never called by a driver)
    "absent_observe": (4, 0),  # ``observe`` in a run that stores no observed quantities
}


_STAND_IN_ADDRESSES: dict[str, int] = {}


def _stand_in(name: str) -> int:
    """The address of stand-in ``name``, compiled once per process (under the lock: threads of a sweep
    ask at once, and one engine cannot define a symbol twice)."""
    with _LOCK:
        address = _STAND_IN_ADDRESSES.get(name)
        if address is None:
            from ..codegen.native_loader import compile_ir

            pointers, value = _STAND_INS[name]
            symbol = f"mechc_{name}"
            arguments = ", ".join(["double %t", *(f"double* %a{k}" for k in range(pointers))])
            ir = f'define i64 @"{symbol}"({arguments}) {{\nentry:\n  ret i64 {value}\n}}\n'
            address = _STAND_IN_ADDRESSES[name] = compile_ir(ir, symbol)
        return address


def absent_kernel() -> int:
    """The address of the stand-in for a kernel a model does not define (returns NO_STRUCTURE, never called by a driver)."""
    return _stand_in("absent_kernel")


def absent_observe() -> int:
    """The address of the stand-in for ``observe`` in a run without observed quantities (returns 0)."""
    return _stand_in("absent_observe")
