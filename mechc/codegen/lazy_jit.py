"""``njit`` for generated modules, applied when numba is first needed: importing a module imports no numba.

A generated module (a model's, the integrator drivers') is imported on every run, but a
warm run calls none of its numba functions: it runs the kernels' and drivers' machine
code from mechc's object cache (``object_cache.py``, ``mechc.simulate.native_driver``).
So the modules' header imports this ``njit``, which only records the function and its
options. The first time numba is needed for a module, :func:`materialize` checks numba's
cache files of that module (``numba_files.remove_untrusted_numba_files``: numba's index
files are pickles, so an untrusted one is removed before numba can load it) and replaces
every recorded function in the module by ``numba.njit(**options)(function)``, so numba's
compiler sees real dispatchers in the module's globals. That happens when Python calls one
of the functions (``module.mass_matrix(...)``) or reads an attribute of one, and before
mechc hands a function of the module to ``numba.cfunc`` (``ModelKernels``, the drivers).
The stack scratch arrays a kernel uses (``stack_vector``, ``stack_matrix``: ``stack_array.py``)
are named the same way, by placeholders replaced there by the numba intrinsics.
"""

from __future__ import annotations

import sys
import threading
from pathlib import Path
from types import ModuleType

_LOCK = threading.RLock()
_READY = "__mechc_numba_ready__"


class LazyJit:
    """A function of a generated module that becomes ``numba.njit(**options)(function)`` on first use."""

    def __init__(self, function, options: dict):
        self.py_func = function
        self.options = options
        self.__name__ = function.__name__
        self.__qualname__ = function.__qualname__
        self.__doc__ = function.__doc__
        self.__module__ = function.__module__
        self.__wrapped__ = function

    def dispatcher(self):
        """The numba dispatcher now in the module in this function's place (materialising the module)."""
        module = sys.modules.get(self.__module__)
        if module is None:  # pragma: no cover - a module always imports through module_loader
            raise RuntimeError(f"the generated module {self.__module__} is not imported")
        materialize(module)
        return getattr(module, self.__name__)

    def __call__(self, *arguments, **keywords):
        return self.dispatcher()(*arguments, **keywords)

    def __getattr__(self, name: str):
        return getattr(self.dispatcher(), name)


class LazyIntrinsic:
    """A numba intrinsic of :mod:`mechc.codegen.stack_array` named by a generated module; ``materialize``
    puts the intrinsic itself in its place (importing numba only then)."""

    def __init__(self, name: str):
        self.name = name

    def resolve(self):
        from . import stack_array

        return getattr(stack_array, self.name)


stack_vector = LazyIntrinsic("stack_vector")
stack_matrix = LazyIntrinsic("stack_matrix")


def njit(*arguments, **options):
    """``@njit`` / ``@njit(**options)``: recorded, compiled by numba only when needed (module docstring)."""
    if arguments and callable(arguments[0]) and not options:
        return LazyJit(arguments[0], {})
    return lambda function: LazyJit(function, options)


def materialize(module: ModuleType) -> ModuleType:
    """Make ``module`` ready for numba: its numba cache files trust-checked, its functions jitted."""
    name = module.__name__
    if getattr(module, _READY, False):
        return module
    with _LOCK:
        if getattr(module, _READY, False):
            return module
        import numba

        from .numba_files import remove_untrusted_numba_files

        path = getattr(module, "__file__", None)
        if path is not None:
            for removed in remove_untrusted_numba_files(Path(path), name):
                print(f"warning: removed {removed} (numba compiles again)", file=sys.stderr)
        for attribute, value in list(vars(module).items()):
            if isinstance(value, LazyJit) and value.__module__ == name:
                setattr(module, attribute, numba.njit(**value.options)(value.py_func))
            elif isinstance(value, LazyIntrinsic):
                setattr(module, attribute, value.resolve())
        setattr(module, _READY, True)
    return module
