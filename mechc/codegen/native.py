"""A generated module's kernels as machine code, compiled on first use, cached on disk.

``ModelKernels(module).native("rhs")`` compiles the module's plain function ``rhs`` in the
calling convention of :mod:`mechc.codegen.kernel_abi`, in one of two ways, chosen from the
kernel's source alone:

* a straight-line kernel (the subset of :mod:`mechc.codegen.llvm_kernel`: float arithmetic,
  ``math`` calls, loads and stores, early returns; every shipped model's ``rhs`` and
  ``observe``) is translated to LLVM IR and compiled by numba's code generator without
  numba's type inference (:mod:`mechc.codegen.object_cache`; its object code is kept
  beside the module): about 30x less compile time, the same machine code semantics;
* any other kernel (loops, array helpers, tables: ``project``) is a ``numba.cfunc``; when it
  allocates nothing (``project`` takes its scratch from the stack) mechc keeps its object code
  beside the module (:mod:`mechc.codegen.kept_cfunc`) and a warm run loads it without numba,
  else numba keeps its machine code (its own cache).

Both are numba first-class functions the integrator drivers take, with ``.ctypes`` and
``cache_hits`` (1 when loaded from the disk cache). Only the kernels a run needs are
compiled: a model's ``structure`` costs nothing until an integrator asks for it.

For Python (checks at the initial state, tests) the kernels are also callable with numpy
arrays, e.g. ``kernels.rhs(t, x, p, dx)`` (:mod:`mechc.codegen.kernel_calls`); every array
is checked against the model's sizes first, since the machine code trusts the buffers it is given.
"""

from __future__ import annotations

import ast
import threading
import time
from pathlib import Path
from types import ModuleType

from .kernel_abi import KERNEL_NAMES, OBSERVE_KERNEL, signature_of
from .kernel_calls import KernelCalls
from .llvm_kernel import Unsupported, check, translate

_COMPILE_LOCK = threading.Lock()


class ModelKernels(KernelCalls):
    """The kernels of one generated module; see the module docstring."""

    def __init__(self, module: ModuleType):
        self.module = module
        self.names = tuple(getattr(module, "KERNELS", ()))
        self.n_state = int(module.N_STATE)
        self.n_param = int(module.N_PARAM)
        self.n_rates = int(getattr(module, "N_RATES", module.N_STATE))
        self.n_event = int(module.N_EVENT)
        self.n_observed = int(module.N_OBSERVED)
        self._native: dict[str, object] = {}
        self.compile_seconds: dict[str, float] = {}
        self.numba_reasons: dict[str, str] = {}  # kernel -> why it is a numba cfunc (outside the subset)
        self._decided: dict[str, object] = {}

    def has(self, name: str) -> bool:
        """Whether the model defines kernel ``name`` (a model without constraints has no ``project``)."""
        return name in self.names

    def is_cached(self, name: str) -> bool:
        """Whether ``native(name)`` is already in this process (then it costs nothing)."""
        return name in self._native

    def machine(self, name: str):
        """Kernel ``name`` in machine code (``.address``, ``.ctypes``, ``.cache_hits``), compiled or loaded on
        first use: a straight-line kernel cached on disk loads without numba (``object_cache.py``), as does
        a cfunc kernel whose object code mechc keeps (``kept_cfunc.py``); any other is a ``numba`` CFunc."""
        if name not in KERNEL_NAMES:
            raise KeyError(f"unknown kernel `{name}`; the kernels are {', '.join(KERNEL_NAMES)}")
        if not self.has(name):
            raise KeyError(f"the model `{getattr(self.module, '__name__', '?')}` has no kernel `{name}`")
        compiled = self._native.get(name)
        if compiled is None:
            with _COMPILE_LOCK:
                compiled = self._native.get(name)
                if compiled is None:
                    started = time.perf_counter()
                    compiled = self._kept(name)
                    if compiled is None:
                        compiled = self._straight_line(name)
                    if compiled is None:
                        compiled = self._kept_cfunc(name)
                    if compiled is None:
                        compiled = self._cfunc(name, cache=True)
                    self.compile_seconds[name] = time.perf_counter() - started
                    self._native[name] = compiled
        return compiled

    def _cfunc(self, name: str, *, cache: bool):
        """Kernel ``name`` compiled by ``numba.cfunc`` (from numba's cache when ``cache``)."""
        from numba import cfunc

        from .lazy_jit import materialize
        from .scalar_typing import install

        materialize(self.module)
        install()
        return cfunc(signature_of(name), cache=cache, error_model="numpy")(getattr(self.module, name))

    def _kept_cfunc(self, name: str):
        """Kernel ``name`` as a numba cfunc whose object code mechc keeps (``kept_cfunc.py``): loaded without
        numba when kept, else compiled under the kernel's file lock and kept; None for a kernel whose source
        allocates (``np.`` calls) or a module of unknown origin (numba's own cache keeps those)."""
        digest = getattr(self.module, "__mechc_sha256__", None)
        module_file = getattr(self.module, "__file__", None)
        source = _module_text(self.module)
        function = _function(source, name) if source is not None else None
        if digest is None or module_file is None or function is None or "np." in ast.unparse(function):
            return None
        from . import kept_cfunc
        from .file_lock import exclusive
        from .object_cache import entry_path

        path, key = entry_path(Path(module_file), name), kept_cfunc.entry_key(digest, name)
        pointers = 4 if name == OBSERVE_KERNEL else 3
        kernel = kept_cfunc.load(path, key, pointers)
        if kernel is None:
            with exclusive(path.parent, path.stem):  # one process compiles; the others load it
                kernel = kept_cfunc.load(path, key, pointers)
                if kernel is None:
                    kernel = kept_cfunc.keep(path, key, pointers, self._cfunc(name, cache=False))
        return kernel

    def address(self, name: str) -> int:
        """The machine-code address of kernel ``name`` (what the integrator drivers' entry points take)."""
        return int(self.machine(name).address)

    def native(self, name: str):
        """Kernel ``name`` as a numba first-class function (a CFunc, or the straight-line kernel wrapped), for
        numba code that calls it; imports numba."""
        compiled = self.machine(name)
        from .native_loader import MachineCode

        if isinstance(compiled, MachineCode):
            from .object_cache import first_class

            return first_class(compiled, signature_of(name))
        return compiled

    def is_straight_line(self, name: str) -> bool:
        """Whether kernel ``name`` is compiled through LLVM IR (in the subset of ``llvm_kernel``), not by numba."""
        return self._straight_line_source(name) is not None

    def _straight_line_source(self, name: str):
        """(the kernel's syntax tree, helpers) when it is in the subset; None (reason kept) otherwise."""
        if name not in self._decided:
            self._decided[name] = self._decide(name)
        return self._decided[name]

    def _decide(self, name: str):
        source = _module_text(self.module)
        if source is None:
            self.numba_reasons[name] = "the module's source is not known"
            return None
        function = _function(source, name)
        if function is None:
            self.numba_reasons[name] = f"no top-level plain `def {name}` in the module"
            return None
        helpers = {}
        sign = _function(source, "_sign", decorated=True)
        if sign is not None:
            helpers["_sign"] = sign
        try:
            check(function, helpers=helpers)
        except Unsupported as reason:
            self.numba_reasons[name] = str(reason)
            return None
        return function, helpers

    def _kept(self, name: str):
        """Kernel ``name`` from the machine code kept beside the module, of either kind, found by the key in
        the file's header, without reading the kernel's source: a kernel kept under the straight-line key
        was in the subset when it was written, one under the cfunc key allocated nothing (both keys cover
        the module's text and mechc's own source). None when nothing usable is kept."""
        digest = getattr(self.module, "__mechc_sha256__", None)
        module_file = getattr(self.module, "__file__", None)
        if digest is None or module_file is None:
            return None
        from . import kept_cfunc
        from .object_cache import entry_key, entry_path, kept_kernel, stored_key

        path, pointers = entry_path(Path(module_file), name), 4 if name == OBSERVE_KERNEL else 3
        stored = stored_key(path)
        if stored is not None and stored == entry_key(digest, name):
            return kept_kernel(path, stored, pointers)
        if stored is not None and stored == kept_cfunc.entry_key(digest, name):
            return kept_cfunc.load(path, stored, pointers)
        return None

    def _straight_line(self, name: str):
        """The kernel compiled from LLVM IR (or loaded from its cached object code), or None outside the subset."""
        digest = getattr(self.module, "__mechc_sha256__", None)
        module_file = getattr(self.module, "__file__", None)
        if digest is None or module_file is None:
            return None
        from .object_cache import entry_key, entry_path, native_kernel

        path, key = entry_path(Path(module_file), name), entry_key(digest, name)
        pointers = 4 if name == OBSERVE_KERNEL else 3
        found = self._straight_line_source(name)
        if found is None:
            return None
        function, helpers = found
        return native_kernel(path, key, pointers, lambda symbol: translate(function, symbol, helpers=helpers))


def _module_text(module: ModuleType) -> str | None:
    """The verified text the module was imported from (``module_loader``), or None."""
    loader, path = getattr(module, "__loader__", None), getattr(module, "__file__", None)
    if loader is None or path is None or getattr(module, "__mechc_sha256__", None) is None:
        return None
    try:
        return loader.get_data(path).decode("utf-8")
    except (OSError, AttributeError, UnicodeDecodeError):
        return None


def _function(source: str, name: str, *, decorated: bool = False) -> ast.FunctionDef | None:
    """The top-level ``def name`` of a generated module, parsed alone (a module is megabytes, a kernel less).

    A generated module's top-level definitions start in column 0 and end before the next line
    that does; ``decorated`` allows the ``@njit(...)`` line above it.
    """
    start = source.find(f"\ndef {name}(")
    if start < 0:
        return None
    end = start + 1
    while True:
        end = source.find("\n", end)
        if end < 0 or (end + 1 < len(source) and source[end + 1] not in " \t\n#"):
            break
        end += 1
    text = source[start + 1 : end if end >= 0 else len(source)]
    try:
        tree = ast.parse(text)
    except SyntaxError:
        return None
    if len(tree.body) != 1 or not isinstance(tree.body[0], ast.FunctionDef) or tree.body[0].name != name:
        return None
    function = tree.body[0]
    if not decorated:
        preceding = source[: start].rstrip("\n").rsplit("\n", 1)[-1]
        if preceding.startswith("@"):
            return None
    return function
