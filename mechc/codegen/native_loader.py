"""Object code numba compiled, loaded into one MCJIT engine with llvmlite alone (no numba import).

A warm run needs only machine code it ran before: the model's straight-line kernels
(``object_cache.py``) and the integrator drivers' C entry points
(``mechc.simulate.native_driver``), both kept by mechc as object code. This module links
such object code into one llvmlite MCJIT engine per process and gives the addresses of
its functions; the caller calls them through ctypes. Importing numba (0.3 s), its
lowering registries and target set-up (0.3 s of CPU when its first cached function
loads) is then never paid.

The object code may refer to numba's C helpers (``numba_gil_ensure``, only on the entry
points' exception path, which the drivers never take) and to its runtime's
``NRT_MemInfo_call_dtor`` (never reached: the entries' arrays have no meminfo). Those are
not exported symbols of numba's extension modules, so they are resolved the way numba
does it: the extensions ``numba/_helperlib`` and ``numba/core/runtime/_nrt_python`` are
loaded from numba's directory on their own (not as numba's submodules, so the numba
package is not imported) and the addresses of their ``c_helpers`` registered with LLVM
under numba's names. C library and CPython symbols resolve from the process.

:func:`toolchain` describes what the machine code depends on, without numba: the
Python implementation and version (``sys.implementation.cache_tag``; the exception objects
and helpers linked in are that interpreter's), the versions of numba and llvmlite, the host triple, CPU name and features as numba's
code generator chooses them (``NUMBA_CPU_NAME``/``NUMBA_CPU_FEATURES`` override them there)
and every ``NUMBA_*`` setting of the environment.
"""

from __future__ import annotations

import ctypes
import functools
import importlib.machinery
import importlib.metadata
import importlib.util
import json
import os
import sys
import threading
from dataclasses import dataclass, field
from pathlib import Path

_LOCK = threading.Lock()


@dataclass(frozen=True)
class MachineCode:
    """A function in machine code: its address, a ctypes function of its C signature, and whether it
    came from the disk cache (``cache_hits`` 1, as numba's CFunc counts it)."""

    address: int
    ctypes: object
    cache_hits: int
    keep: object = field(default=None, repr=False, compare=False)  # what keeps the machine code alive


def c_function(address: int, pointers: int, *, scalar: bool = True):
    """The ctypes function at ``address``: int64 (float64, float64* × pointers), or int64 (void* × pointers)
    when not ``scalar``."""
    arguments = [ctypes.c_double, *[ctypes.POINTER(ctypes.c_double)] * pointers] if scalar else [ctypes.c_void_p] * pointers
    return ctypes.CFUNCTYPE(ctypes.c_int64, *arguments)(address)


@functools.lru_cache(maxsize=1)
def toolchain() -> tuple:
    """What compiled machine code depends on, computed without importing numba (see the module docstring)."""
    import llvmlite
    import llvmlite.binding as ll

    _initialise(ll)
    cpu = os.environ.get("NUMBA_CPU_NAME") or ll.get_host_cpu_name()
    try:
        features = os.environ.get("NUMBA_CPU_FEATURES") or ll.get_host_cpu_features().flatten()
    except RuntimeError:  # pragma: no cover - a host LLVM cannot describe
        features = ""
    settings = sorted((k, v) for k, v in os.environ.items() if k.startswith("NUMBA_"))
    return (sys.implementation.cache_tag, importlib.metadata.version("numba"), llvmlite.__version__,
            ll.get_process_triple(), cpu, features, settings)  # fmt: skip


def toolchain_text() -> str:
    return json.dumps(toolchain())


def load(object_code: bytes, symbol: str) -> int:
    """Link ``object_code`` into the engine and return the address of its function ``symbol``; 0 when it
    lacks that function or needs a symbol nothing here defines (LLVM would abort the process on it),
    so that the caller compiles it again."""
    with _LOCK:
        engine = _engine()
        import llvmlite.binding as ll

        if any(not ll.address_of_symbol(name) for name in undefined_symbols(object_code)):
            return 0
        engine.add_object_file(ll.ObjectFileRef.from_data(object_code))
        engine.finalize_object()
        return int(engine.get_function_address(symbol))


def compile_ir(ir: str, symbol: str) -> int:
    """Compile the LLVM IR module ``ir`` into the engine and return the address of its function ``symbol``:
    for functions of a few instructions (the drivers' stand-ins for absent kernels), which LLVM compiles in
    a millisecond, so nothing is cached and no numba is imported."""
    with _LOCK:
        engine = _engine()
        import llvmlite.binding as ll

        module = ll.parse_assembly(ir)
        module.triple = ll.get_process_triple()
        module.data_layout = str(engine.target_data)
        module.verify()
        engine.add_module(module)
        engine.finalize_object()
        return int(engine.get_function_address(symbol))


def undefined_symbols(object_code: bytes) -> list[str]:
    """The symbols an ELF64 (little-endian) object file uses but does not define; [] for another format.

    Read from its symbol table (``SHT_SYMTAB``): entries with section index 0 (undefined) and a name.
    """
    import struct

    if object_code[:4] != b"\x7fELF" or object_code[4] != 2 or object_code[5] != 1:
        return []
    shoff, = struct.unpack_from("<Q", object_code, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", object_code, 0x3A)
    sections = [struct.unpack_from("<IIQQQQIIQQ", object_code, shoff + i * shentsize) for i in range(shnum)]
    names = []
    for _name, kind, _flags, _addr, offset, size, link, _info, _align, entsize in sections:
        if kind != 2 or not entsize:  # SHT_SYMTAB
            continue
        strings_offset = sections[link][4]
        for at in range(offset + entsize, offset + size, entsize):  # entry 0 is the null symbol
            name_offset, _st_info, _other, section = struct.unpack_from("<IBBH", object_code, at)
            if section == 0 and name_offset:
                end = object_code.index(b"\0", strings_offset + name_offset)
                names.append(object_code[strings_offset + name_offset : end].decode("ascii", "replace"))
    return names


@functools.lru_cache(maxsize=1)
def _engine():
    import llvmlite.binding as ll

    _initialise(ll)
    _register_numba_helpers(ll)
    machine = ll.Target.from_default_triple().create_target_machine(codemodel="jitdefault")
    return ll.create_mcjit_compiler(ll.parse_assembly(""), machine)


@functools.lru_cache(maxsize=1)
def _initialise(ll) -> None:
    ll.initialize_native_target()
    ll.initialize_native_asmprinter()


def _register_numba_helpers(ll) -> None:
    """numba's C helpers under numba's symbol names (``numba/core/base.py``, ``core/runtime/nrt.py``)."""
    spec = importlib.util.find_spec("numba")  # finds the package; does not import it
    if spec is None or not spec.submodule_search_locations:
        raise ImportError("numba is not installed")
    root = Path(list(spec.submodule_search_locations)[0])
    for relative, name, prefix in (("", "_helperlib", "numba_"), ("", "_dynfunc", "numba_"),
                                   ("core/runtime", "_nrt_python", "NRT_")):  # fmt: skip
        helpers = _extension(root / relative, name).c_helpers
        for py_name, address in helpers.items():
            ll.add_symbol(py_name if prefix == "NRT_" and py_name.startswith("_") else prefix + py_name, address)
    ll.add_symbol("_Py_NoneStruct", id(None))
    import builtins

    for value in vars(builtins).values():  # numba's exception objects are their classes' addresses, not libpython's
        if isinstance(value, type) and issubclass(value, BaseException):
            ll.add_symbol(f"PyExc_{value.__name__}", id(value))


def _extension(directory: Path, name: str):
    """The extension module ``name`` in ``directory``, loaded on its own (not entered in ``sys.modules``)."""
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        path = directory / f"{name}{suffix}"
        if path.is_file():
            loader = importlib.machinery.ExtensionFileLoader(name, str(path))
            spec = importlib.util.spec_from_file_location(name, path, loader=loader)
            module = importlib.util.module_from_spec(spec)
            loader.exec_module(module)
            return module
    raise ImportError(f"numba's extension module {name} is not in {directory}")
