"""LLVM IR of a kernel to machine code, kept on disk as object code and loaded by later processes.

:func:`native_kernel` hands the IR of :mod:`mechc.codegen.llvm_kernel` to numba's own code
generator (the JIT codegen numba compiles every cfunc with: same target machine, host CPU
and features, optimisation passes and level), and returns a ``native_loader.MachineCode``
(later processes link the kept object code with llvmlite alone; :func:`first_class` wraps one
for numba code that calls it). The object code and the bitcode numba keeps for linking are written
beside the generated module as ``<module>.<kernel>.native``:

    MECHC-NATIVE 2 <key> <sha256 of the payload> <object bytes> <bitcode bytes> <symbol>\\n<payload>

written to a private temporary file and renamed into place (atomic: processes writing the
same entry at once leave one whole file). ``key`` covers the module's text (its SHA-256,
which covers the whole model), the kernel's name, mechc's own source (``generator_digest``:
every file of the package, the translator among them), and the toolchain
(``native_loader.toolchain``: the versions of numba and llvmlite, the host triple, CPU and
features, the ``NUMBA_*`` settings). A file is loaded only if ``trust.file_problem`` accepts
it and its key and checksum match; otherwise it is removed (with a warning) and the kernel
compiled again. A cached kernel is loaded with llvmlite alone (``native_loader.py``): a warm
run imports no numba. The integrator drivers' entry points are kept in the same format
(``mechc.simulate.native_driver``).
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import stat
import sys
import threading
from pathlib import Path

from .cache_dir import CacheError
from .private_file import discard, write_private
from .trust import file_problem

MAGIC = b"MECHC-NATIVE 2 "
MAX_OBJECT_BYTES = 512 * 1024 * 1024
_LOCK = threading.RLock()
_LOADED: dict[str, object] = {}  # symbol -> MachineCode: each kernel linked once per process


@functools.lru_cache(maxsize=1)
def _toolchain() -> str:
    from .generator_digest import generator_digest
    from .native_loader import toolchain

    return json.dumps([generator_digest(), list(toolchain())])


def machine_code_key(*parts: str) -> str:
    """The key of kept machine code: ``parts`` (what it is compiled from: a module's SHA-256 and a kernel's
    name, a driver entry and its signature ...), mechc's own source and the toolchain. Every kind of
    machine code mechc keeps (kernels, kept cfuncs, drivers, the Jacobian) is keyed here."""
    return hashlib.sha256(json.dumps([*parts, _toolchain()]).encode()).hexdigest()


def entry_key(module_sha256: str, kernel: str) -> str:
    """The key of a kernel's object code (see the module docstring)."""
    return machine_code_key(module_sha256, kernel)


def entry_path(module_file: Path, kernel: str) -> Path:
    module_file = Path(module_file)
    return module_file.parent / f"{module_file.stem}.{kernel}.native"


def native_kernel(path: Path, key: str, pointers: int, build_ir):
    """The kernel cached at ``path`` under ``key`` (loaded without numba), or compiled from
    ``build_ir(symbol)`` by numba's code generator and cached there; a ``native_loader.MachineCode``."""
    from .native_loader import MachineCode, c_function

    symbol = _symbol(key)
    with _LOCK:
        kernel = kept_kernel(path, key, pointers)
        if kernel is not None:
            return kernel
        library = _compile(symbol, build_ir)  # not cached, or its object code cannot be linked here
        address = library.get_pointer_to_function(symbol)
        if not address:
            raise CacheError(f"the compiled kernel {path.name} defines no function {symbol}")
        _name, _kind, (object_code, bitcode) = library.serialize_using_object_code()
        write_entry(path, key, object_code, bitcode, symbol, "the compiled kernel")
        kernel = _LOADED[symbol] = MachineCode(address, c_function(address, pointers), 0, keep=library)
        return kernel


def kept_kernel(path: Path, key: str, pointers: int):
    """The kernel kept at ``path`` under ``key``, linked without numba (a ``MachineCode``), or None when
    there is none usable here (an untrusted, damaged or foreign file is removed with a warning)."""
    from .native_loader import MachineCode, c_function, load

    symbol = _symbol(key)
    with _LOCK:
        kernel = _LOADED.get(symbol)
        if kernel is None:
            entry = read_entry(path, key, "the kernel")
            address = load(entry[0], symbol) if entry is not None and entry[2] == symbol else 0
            if address:
                kernel = _LOADED[symbol] = MachineCode(address, c_function(address, pointers), 1)
        return kernel


def stored_key(path: Path) -> str | None:
    """The key in the header of the entry at ``path`` (None: no entry, or not one of ours); nothing checked
    or removed (``read_entry`` does that): it tells which kind of kernel is kept there."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError:
        return None
    with os.fdopen(fd, "rb") as handle:
        if not stat.S_ISREG(os.fstat(fd).st_mode):  # a pipe or device is never read from
            return None
        header = handle.readline(400)
    parts = header[len(MAGIC):].split() if header.startswith(MAGIC) else []
    return parts[0].decode("ascii", "replace") if parts else None


def _symbol(key: str) -> str:
    return f"mechc_native_{key[:32]}"


def _compile(symbol: str, build_ir):
    """numba's JIT code library of the IR ``build_ir(symbol)``, finalised, object code kept."""
    import llvmlite.binding as ll
    from numba.core.compiler_lock import global_compiler_lock
    from numba.core.registry import cpu_target

    codegen = cpu_target.target_context.codegen()
    with global_compiler_lock:
        library = codegen.create_library(symbol)
        library.enable_object_caching()
        module = ll.parse_assembly(build_ir(symbol))
        module.verify()
        library.add_llvm_module(module)
        library.finalize()
    return library


def first_class(kernel, signature):
    """``kernel`` (a ``MachineCode``) as a numba first-class function of ``signature`` (imports numba)."""
    return _kernel_class()(kernel, signature)


@functools.lru_cache(maxsize=1)
def _kernel_class():
    from numba.core.types import WrapperAddressProtocol

    class NativeKernel(WrapperAddressProtocol):
        """A kernel in machine code: a numba first-class function (Wrapper Address Protocol) and a ctypes function.

        ``cache_hits`` is 1 when the machine code came from the disk cache, as numba's CFunc counts it.
        """

        def __init__(self, machine, signature):
            self._machine = machine  # keeps the machine code alive
            self.address = machine.address
            self._signature = signature
            self.cache_hits = machine.cache_hits
            self.ctypes = machine.ctypes

        def __wrapper_address__(self) -> int:
            return self.address

        def signature(self):
            return self._signature

        def __call__(self, *arguments):
            return self.ctypes(*arguments)

    return NativeKernel


def read_entry(path: Path, key: str, what: str):
    """(object code, bitcode, symbol) of the entry at ``path`` if it is trusted and whole under ``key``, else
    None (an unusable file is removed with a warning naming ``what``, "the kernel")."""
    _discard = functools.partial(_discard_entry, what=what)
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
        if len(parts) != 5 or not all(p.isdigit() for p in parts[2:4]):
            return _discard(path, "it is not mechc machine code (no header)")
        stored_key, digest, object_size, bitcode_size = parts[0].decode(), parts[1].decode(), int(parts[2]), int(parts[3])
        symbol = parts[4].decode("ascii", "replace")
        if stored_key != key:
            return _discard(path, f"it was compiled from another {what.removeprefix('the ')}, mechc, numba or machine")
        if object_size + bitcode_size > MAX_OBJECT_BYTES:
            return _discard(path, "it is larger than any compiled kernel")
        data = handle.read(object_size + bitcode_size + 1)
    if len(data) != object_size + bitcode_size or hashlib.sha256(data).hexdigest() != digest:
        return _discard(path, "its content does not match its checksum (truncated or edited)")
    return data[:object_size], data[object_size:], symbol


def write_entry(path: Path, key: str, object_code: bytes, bitcode: bytes, symbol: str, what: str) -> None:
    """Write an entry (see the module docstring) atomically and privately; ``what`` names it in errors."""
    payload = object_code + bitcode
    header = MAGIC + f"{key} {hashlib.sha256(payload).hexdigest()} {len(object_code)} {len(bitcode)} {symbol}\n".encode()
    write_private(path, header + payload, what)


def _discard_entry(path: Path, problem: str, *, what: str) -> None:
    """Remove an unusable entry (``what``, "the kernel", is compiled again), saying why; None."""
    warning = f"compiling {what} again: its cached machine code {path} cannot be used: {problem}"
    if os.path.isdir(path) and not os.path.islink(path):
        print(f"warning: {warning}", file=sys.stderr)
        raise CacheError(f"the cached {what.removeprefix('the ')} {path} is a directory; remove it by hand")
    discard(path, problem, warning=warning, what=f"the cached {what.removeprefix('the ')}")
    return None
