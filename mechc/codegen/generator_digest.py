"""The digest of mechc's own source: every file of the package, so no hand-kept list can miss one.

Every key of something mechc compiles and keeps (the generated modules, ``codegen/cache.py``;
the kernels' and drivers' object code, ``object_cache``, ``kept_cfunc``, ``native_driver``;
the Jacobian kernel) covers it: the code that shapes machine code is spread over the printer,
the IR translator, the typing extensions numba compiles with, the loops pasted from
``simulate`` and the flags they are compiled with, and a list of "the files that matter" kept
by hand would forget one (the lesson of the cache key that missed ``bodies``). The price, a
recompile after editing e.g. the command line, is paid by mechc developers only; an upgrade
changes the digest anyway.
"""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent.parent


def generator_files() -> list[Path]:
    """Every source file of the mechc package, in a fixed order."""
    return sorted(p for p in _PACKAGE.rglob("*.py") if "__pycache__" not in p.parts)


@functools.lru_cache(maxsize=1)
def generator_digest() -> str:
    """SHA-256 over the relative path and the bytes of every file of ``generator_files``."""
    digest = hashlib.sha256()
    for path in generator_files():
        name = path.relative_to(_PACKAGE).as_posix().encode()
        data = path.read_bytes()
        digest.update(b"%d:%s%d:" % (len(name), name, len(data)))
        digest.update(data)
    return digest.hexdigest()
