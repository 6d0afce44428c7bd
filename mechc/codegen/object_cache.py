"""LLVM IR of a kernel to machine code, kept on disk as object code and loaded by later processes.

:func:`native_kernel` hands the IR of :mod:`mechc.codegen.llvm_kernel` to numba's own code
generator (the JIT codegen numba compiles every cfunc with: same target machine, host CPU
and features, optimisation passes and level, linked into the same engine), and returns a
:class:`NativeKernel`. The object code and the bitcode numba keeps for linking are written
beside the generated module as ``<module>.<kernel>.native``:

    MECHC-NATIVE 1 <key> <sha256 of the payload> <object bytes> <bitcode bytes>\\n<payload>

written to a private temporary file and renamed into place (atomic: processes writing the
same entry at once leave one whole file). ``key`` covers the module's text (its SHA-256,
which covers the whole model), the kernel's name, the source of this module and of the
translator, the versions of numba and llvmlite and numba's description of the machine
(``magic_tuple``: triple, CPU, features). A file is loaded only if ``trust.file_problem``
accepts it and its key and checksum match; otherwise it is removed (with a warning) and
the kernel compiled again.
"""

from __future__ import annotations

import ctypes
import functools
import hashlib
import json
import os
import sys
import threading
from pathlib import Path

from .cache_dir import CacheError
from .private_file import discard, write_private
from .trust import file_problem

MAGIC = b"MECHC-NATIVE 1 "
MAX_OBJECT_BYTES = 512 * 1024 * 1024
_LOCK = threading.Lock()
_LOADED: dict[str, object] = {}  # symbol -> NativeKernel: one definition per symbol in numba's engine
_HERE = Path(__file__).resolve().parent


@functools.lru_cache(maxsize=1)
def _toolchain() -> str:
    import llvmlite
    import numba
    from numba.core.registry import cpu_target

    translator = hashlib.sha256()
    for name in ("llvm_kernel.py", "object_cache.py", "kernel_abi.py"):
        translator.update((_HERE / name).read_bytes())
    magic = cpu_target.target_context.codegen().magic_tuple()
    return json.dumps([translator.hexdigest(), numba.__version__, llvmlite.__version__, list(magic)])


def entry_key(module_sha256: str, kernel: str) -> str:
    """The key of a kernel's object code (see the module docstring)."""
    return hashlib.sha256(json.dumps([module_sha256, kernel, _toolchain()]).encode()).hexdigest()


def entry_path(module_file: Path, kernel: str) -> Path:
    module_file = Path(module_file)
    return module_file.parent / f"{module_file.stem}.{kernel}.native"


def native_kernel(path: Path, key: str, signature, pointers: int, build_ir) -> object:
    """The kernel cached at ``path`` under ``key``, or compiled from ``build_ir(symbol)`` and cached there."""
    symbol = f"mechc_native_{key[:32]}"
    with _LOCK:
        kernel = _LOADED.get(symbol)
        if kernel is not None:
            return kernel
        payload = _read(path, key)
        from numba.core.compiler_lock import global_compiler_lock
        from numba.core.registry import cpu_target

        codegen = cpu_target.target_context.codegen()
        with global_compiler_lock:
            if payload is not None:
                object_code, bitcode = payload
                library = codegen.unserialize_library((symbol, "object", (object_code, bitcode)))
                hits = 1
            else:
                import llvmlite.binding as ll

                library = codegen.create_library(symbol)
                library.enable_object_caching()
                module = ll.parse_assembly(build_ir(symbol))
                module.verify()
                library.add_llvm_module(module)
                library.finalize()
                hits = 0
            address = library.get_pointer_to_function(symbol)
        if not address:
            raise CacheError(f"the compiled kernel {path.name} defines no function {symbol}")
        if hits == 0:
            _name, _kind, (object_code, bitcode) = library.serialize_using_object_code()
            _write(path, key, object_code, bitcode)
        kernel = _kernel_class()(library, address, signature, pointers, hits)
        _LOADED[symbol] = kernel
        return kernel


@functools.lru_cache(maxsize=1)
def _kernel_class():
    from numba.core.types import WrapperAddressProtocol

    class NativeKernel(WrapperAddressProtocol):
        """A kernel in machine code: a numba first-class function (Wrapper Address Protocol) and a ctypes function.

        ``cache_hits`` is 1 when the machine code came from the disk cache, as numba's CFunc counts it.
        """

        def __init__(self, library, address: int, signature, pointers: int, hits: int):
            self._library = library  # keeps the machine code alive
            self.address = address
            self._signature = signature
            self.cache_hits = hits
            prototype = ctypes.CFUNCTYPE(ctypes.c_int64, ctypes.c_double, *[ctypes.POINTER(ctypes.c_double)] * pointers)
            self.ctypes = prototype(address)

        def __wrapper_address__(self) -> int:
            return self.address

        def signature(self):
            return self._signature

        def __call__(self, *arguments):
            return self.ctypes(*arguments)

    return NativeKernel


def _read(path: Path, key: str):
    """(object code, bitcode) of the entry at ``path`` if it is trusted and whole under ``key``, else None."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except FileNotFoundError:
        return None
    except OSError as error:
        return _discard(path, f"it cannot be opened ({error.strerror})")
    with os.fdopen(fd, "rb") as handle:
        problem = file_problem(os.fstat(handle.fileno()), os.stat(path.parent))
        if problem is not None:
            return _discard(path, problem)
        header = handle.readline(400)
        parts = header[len(MAGIC):].split() if header.startswith(MAGIC) and header.endswith(b"\n") else []
        if len(parts) != 4 or not all(p.isdigit() for p in parts[2:]):
            return _discard(path, "it is not a mechc native kernel (no header)")
        stored_key, digest, object_size, bitcode_size = parts[0].decode(), parts[1].decode(), int(parts[2]), int(parts[3])
        if stored_key != key:
            return _discard(path, "it was compiled from another kernel, mechc, numba or machine")
        if object_size + bitcode_size > MAX_OBJECT_BYTES:
            return _discard(path, "it is larger than any compiled kernel")
        data = handle.read(object_size + bitcode_size + 1)
    if len(data) != object_size + bitcode_size or hashlib.sha256(data).hexdigest() != digest:
        return _discard(path, "its content does not match its checksum (truncated or edited)")
    return data[:object_size], data[object_size:]


def _write(path: Path, key: str, object_code: bytes, bitcode: bytes) -> None:
    payload = object_code + bitcode
    header = MAGIC + f"{key} {hashlib.sha256(payload).hexdigest()} {len(object_code)} {len(bitcode)}\n".encode()
    write_private(path, header + payload, "the compiled kernel")


def _discard(path: Path, problem: str) -> None:
    """Remove an unusable entry (the kernel is compiled again), saying why; None."""
    warning = f"compiling the kernel again: its cached machine code {path} cannot be used: {problem}"
    if os.path.isdir(path) and not os.path.islink(path):
        print(f"warning: {warning}", file=sys.stderr)
        raise CacheError(f"the cached kernel {path} is a directory; remove it by hand")
    discard(path, problem, warning=warning, what="the cached kernel")
    return None
