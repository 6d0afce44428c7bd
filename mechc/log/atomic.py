"""Atomic file output: write beside the target, then rename onto it.

An interrupted or failed write never leaves a half-written target behind, and an
existing target stays intact until the new file is complete: the data goes to a
temporary file in the target's directory (so the final ``os.replace`` stays on one
file system and is atomic), is fsynced, and only then replaces the target.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

from ..errors import OutputError


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike[str], mode: str = "wb", **open_options: Any) -> Iterator[IO[Any]]:
    """Open a temporary file beside ``path``; on success it replaces ``path`` atomically.

    ``mode`` is ``"wb"`` or ``"w"`` (text; ``open_options`` such as ``encoding`` and
    ``newline`` are passed to :func:`open`). On any exception inside the block the
    temporary file is removed and the target is left as it was. Operating-system
    errors (missing directory, permission, disk full) are raised as
    :class:`~mechc.errors.OutputError` naming ``path``.
    """
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_output writes whole files: mode must be 'w' or 'wb', got {mode!r}")
    target = Path(path)
    with atomic_path(target) as temporary:
        try:
            with open(temporary, mode, **open_options) as file:
                yield file
        except OSError as error:
            raise _output_error(target, error) from error


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """A temporary path beside ``path`` for libraries that write a path themselves.

    The caller writes (and closes) the file at the yielded path; on success it is
    fsynced and renamed onto ``path``. On any exception it is removed.
    """
    target = Path(path)
    directory = target.parent
    if not directory.is_dir():
        raise OutputError(
            f"cannot write `{target}`: `{directory}` is not an existing directory; create it first"
        )
    try:
        descriptor, name = tempfile.mkstemp(dir=directory, prefix=f".{target.name}.", suffix=".tmp")
    except OSError as error:
        raise _output_error(target, error) from error
    os.close(descriptor)
    temporary = Path(name)
    try:
        yield temporary
        _fsync(temporary)
        _preserve_mode(temporary, target)
        os.replace(temporary, target)
    except BaseException as error:
        with contextlib.suppress(FileNotFoundError):
            temporary.unlink()
        if isinstance(error, OSError) and not isinstance(error, OutputError):
            raise _output_error(target, error) from error
        raise
    _fsync_directory(directory)


def _output_error(target: Path, error: OSError) -> OutputError:
    if isinstance(error, OutputError):
        return error
    reason = error.strerror or str(error)
    return OutputError(f"cannot write `{target}`: {reason}")


def _fsync(path: Path) -> None:
    descriptor = os.open(path, os.O_RDONLY)
    try:
        os.fsync(descriptor)
    finally:
        os.close(descriptor)


def _preserve_mode(temporary: Path, target: Path) -> None:
    """mkstemp creates the file 0600; give it the target's mode, or the umask default."""
    try:
        mode = target.stat().st_mode & 0o777
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    os.chmod(temporary, mode)


def _fsync_directory(directory: Path) -> None:
    """Make the rename itself durable; not every platform can open a directory."""
    try:
        descriptor = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(descriptor)
    except OSError:
        pass
    finally:
        os.close(descriptor)
