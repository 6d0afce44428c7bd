"""The integrator drivers' entry points as object code kept by mechc, loaded by later processes without numba.

After numba compiles a driver's C entry point (``driver_entry.py``; once per installation),
its object code is written beside the driver module in mechc's cache directory as
``<driver module>.<entry>.native``, in the format and with the trust checks of the kernels'
object code (``codegen/object_cache.py``: private atomic write, SHA-256 of the payload, a
truncated, edited or foreign file removed with a warning and compiled again), read and written
by the same functions as the kept cfunc kernels' (``codegen/kept_cfunc.py``). Its key
covers mechc's own source (``generator_digest``: every file of the package, hence the whole
text of the driver module, which is assembled from them, and the typing extensions and flags
numba compiles the drivers with), the entry's name and C signature, and the toolchain
(``native_loader.toolchain``: Python, numba and llvmlite versions, host triple, CPU name and
features, ``NUMBA_*`` settings). Every later process loads it with llvmlite alone
(``codegen/native_loader.py``), without assembling the driver module's text.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path


@dataclass(frozen=True)
class EntryPoint:
    """A compiled function of the driver module: its address, a ctypes function, where it came from."""

    name: str
    address: int
    function: object  # ctypes: int64 (void *words, void *numbers) for a driver entry
    from_cache: bool
    keep: object = field(default=None, repr=False)  # the numba CFunc that owns the machine code, if compiled here


def module_name() -> str:
    """The driver module's name: ``mechc_drivers_<first 20 hex digits of mechc's own digest>``. Its text is
    assembled from mechc's files alone, so the digest of every file (``generator_digest``) names it; another
    mechc (an upgrade, an edit) names its drivers and their entries' files differently, never meets this
    one's as foreign files (a warning each), and both stay usable. A warm run need not assemble the text."""
    from ..codegen.generator_digest import generator_digest

    return f"mechc_drivers_{generator_digest()[:20]}"


# The C signature of every entry (``driver_entry.py``): int64 (int64 *words, float64 *numbers).
ENTRY_C_SIGNATURE = "int64(int64*, float64*)"


def entry_key(name: str) -> str:
    from ..codegen.object_cache import machine_code_key

    return machine_code_key("driver entry", name, ENTRY_C_SIGNATURE)


def entry_path(name: str) -> Path:
    from ..codegen.cache_dir import cache_directory

    return cache_directory() / f"{module_name()}.{name}.native"


def is_cached(name: str) -> bool:
    """Whether the object code of ``name`` is in the cache (a hint for messages: it is checked when loaded)."""
    return entry_path(name).is_file()


def load(name: str) -> EntryPoint | None:
    """Entry point ``name`` from its cached object code (no numba), or None when there is none usable."""
    from ..codegen.kept_cfunc import loaded_address

    address = loaded_address(entry_path(name), entry_key(name), "the driver")
    return EntryPoint(name, address, _function(address), True) if address else None


def keep(name: str, compiled) -> EntryPoint:
    """Entry point ``name`` from ``compiled`` (the numba CFunc just compiled or loaded by numba), its object
    code written to the cache for the next processes (``kept_cfunc.write_object_code``: unless it allocates)."""
    from ..codegen.kept_cfunc import write_object_code

    write_object_code(entry_path(name), entry_key(name), compiled, "the compiled driver")
    return EntryPoint(name, compiled.address, _function(compiled.address), False, keep=compiled)


def _function(address: int):
    from ..codegen.native_loader import c_function

    return c_function(address, 2, scalar=False)
