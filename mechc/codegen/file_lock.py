"""An exclusive lock between the processes that share a cache directory: ``flock`` on a lock file.

``<cache>/locks/<name>.lock`` is held while one process writes a generated module or
compiles an integrator driver, so that two processes starting together (the workers of
``mechc check -j N``) neither replace each other's module file (numba stamps its cache
entries with the file's mtime: a replaced file makes them stale) nor compile a driver
twice. The lock files hold nothing and are left in place. Where ``fcntl`` is missing
(Windows) or the lock file cannot be made, nothing is locked: at worst both do the work.
"""

from __future__ import annotations

import contextlib
from pathlib import Path


@contextlib.contextmanager
def exclusive(cache_dir: Path, name: str):
    """Hold the lock ``name`` of ``cache_dir`` for the ``with`` block (waiting for another process's)."""
    try:
        import fcntl

        directory = Path(cache_dir) / "locks"
        directory.mkdir(mode=0o700, exist_ok=True)
        handle = open(directory / f"{name}.lock", "a")
    except (ImportError, OSError):
        yield
        return
    try:
        fcntl.flock(handle, fcntl.LOCK_EX)
        yield
    finally:
        handle.close()  # releases the lock
