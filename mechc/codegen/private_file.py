"""A cache file written whole or not at all, readable by its owner only.

The file is written to a private temporary file (``mkstemp`` makes it 0600) in the same
directory, flushed to disk and renamed into place: processes writing the same entry at once
leave one whole file, and a crash leaves at most a ``.<name>.*.tmp`` beside it, never a
truncated entry. Cache files stay private (the trust rules of :mod:`.trust` accept them).
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

from .cache_dir import CacheError


def write_private(path: Path, data: bytes, what: str) -> None:
    """Write ``data`` to ``path`` atomically; ``CacheError`` naming ``what`` ("the generated module") when it cannot."""
    path = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as error:
        raise CacheError(f"cannot write {what} {path}: {error.strerror}") from None
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException as error:
        if os.path.exists(tmp):
            os.unlink(tmp)
        if isinstance(error, OSError):
            raise CacheError(f"cannot write {what} {path}: {error.strerror}") from None
        raise


def discard(path: Path, problem: str, *, warning: str, what: str) -> None:
    """Remove the unusable cache file ``path`` (it is rebuilt) after printing ``warning``; ``CacheError``
    naming ``what`` ("the cached module") when it cannot be removed."""
    print(f"warning: {warning}", file=sys.stderr)
    try:
        os.unlink(path)
    except FileNotFoundError:
        pass
    except OSError as error:
        raise CacheError(f"{what} {path} cannot be used ({problem}) and cannot be removed "
                         f"({error.strerror}); remove it by hand") from None  # fmt: skip
