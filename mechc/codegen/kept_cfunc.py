"""A kernel numba compiles as a ``cfunc`` (outside the straight-line subset: loops, array helpers), its
object code kept by mechc and loaded by later processes without numba.

Kept exactly as the integrator drivers' entry points are (``mechc.simulate.native_driver``):
after numba compiles the cfunc (not from numba's own cache: a library numba loads from there
has no object code left to keep), its object code is written beside the generated module as
``<module>.<kernel>.native`` by ``object_cache.write_entry`` (private atomic write, SHA-256
of the payload) and read back by ``object_cache.read_entry`` (trust checks; a truncated,
edited or foreign file is removed with a warning and the kernel compiled again). Its key
covers the module's SHA-256 (the whole model), the kernel's name, mechc's own source
(``generator_digest``: every file of the package, what numba compiles the kernel with among
them: ``stack_array.py``, ``scalar_typing.py``, ``lazy_jit.py``) and the toolchain
(``native_loader.toolchain``). One process compiles while others wait on the kernel's file
lock (``file_lock.py``) and then load what it wrote.

Only machine code that allocates nothing is kept: it must call none of numba's runtime
allocators (``NRT_Allocate``, ``NRT_MemInfo_alloc*``: they need numba's memory system, which
only numba initialises; the drivers' entries, compiled without numba's runtime, refer to none
of it). The generated ``project`` takes its scratch arrays from the stack (``stack_array.py``)
for that. A kernel whose source allocates (``np.`` calls, e.g. the
``rhs`` of a model whose mass matrix is too large to unroll) stays a numba CFunc cached by
numba, and a warm run of it imports numba.
"""

from __future__ import annotations

import threading
from pathlib import Path

_LOCK = threading.Lock()
_LOADED: dict[str, object] = {}  # key -> MachineCode: each kept kernel linked once per process
# numba's runtime functions that allocate (they need its memory system, which only numba initialises).
_ALLOCATORS = ("NRT_Allocate", "NRT_MemInfo_alloc", "NRT_MemInfo_new", "NRT_MemInfo_varsize", "NRT_Reallocate",
               "NRT_adapt_ndarray_from_python", "NRT_meminfo_new_from_pyobject")  # fmt: skip


def entry_key(module_sha256: str, kernel: str) -> str:
    """The key of a kept cfunc kernel's object code (see the module docstring)."""
    from .object_cache import machine_code_key

    return machine_code_key(module_sha256, kernel, "numba cfunc")


def allocates(object_code: bytes) -> bool:
    """Whether the object code calls one of numba's runtime allocators (``NRT_Allocate``, ``NRT_MemInfo_alloc*``
    ...: they need numba's memory system initialised, which only numba does)."""
    from .native_loader import undefined_symbols

    return any(s.startswith(_ALLOCATORS) for s in undefined_symbols(object_code))


def loaded_address(path: Path, key: str, what: str) -> int:
    """The address of the function in the object code kept at ``path`` under ``key``, linked without numba;
    0 when there is none usable (absent, untrusted, allocating, or not linkable here). ``what`` names it in
    warnings ("the kernel", "the driver")."""
    from .native_loader import load as load_object
    from .object_cache import read_entry

    found = read_entry(path, key, what)
    if found is None:
        return 0
    object_code, _bitcode, symbol = found
    return 0 if allocates(object_code) else load_object(object_code, symbol)


def write_object_code(path: Path, key: str, compiled, what: str) -> bool:
    """Keep the object code of ``compiled`` (a numba CFunc just compiled) at ``path`` under ``key`` unless it
    allocates; whether it was kept."""
    from .object_cache import write_entry

    _name, _kind, (object_code, _bitcode) = compiled._library.serialize_using_object_code()
    if allocates(object_code):
        return False
    write_entry(path, key, object_code, b"", compiled.native_name, what)
    return True


def load(path: Path, key: str, pointers: int):
    """The kernel from its kept object code (no numba) as a ``native_loader.MachineCode``, or None; linked
    once per process (a second model object of the same module gets the same machine code)."""
    from .native_loader import MachineCode, c_function

    with _LOCK:
        kernel = _LOADED.get(key)
        if kernel is not None:
            return kernel
        address = loaded_address(path, key, "the kernel")
        if not address:
            return None
        kernel = _LOADED[key] = MachineCode(address, c_function(address, pointers), 1)
        return kernel


def keep(path: Path, key: str, pointers: int, compiled):
    """``compiled`` (a numba CFunc just compiled) as a ``MachineCode``, its object code written to ``path``
    for the next processes unless it allocates (then nothing is written)."""
    from .native_loader import MachineCode, c_function

    kernel = MachineCode(compiled.address, c_function(compiled.address, pointers), 0, keep=compiled)
    if write_object_code(path, key, compiled, "the compiled kernel"):
        with _LOCK:
            _LOADED.setdefault(key, kernel)
    return kernel
