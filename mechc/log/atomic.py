"""File output: a regular file is replaced atomically; anything else is written through or refused.

An interrupted or failed write never leaves a half-written target behind, and an
existing target stays intact until the new file is complete: the data goes to a
temporary file in the target's directory (so the final ``os.replace`` stays on one
file system and is atomic), is fsynced, and only then replaces the target.

An existing target that is not a regular file is never replaced by one:

- a character device (``/dev/null``, a terminal) or a FIFO is **written through**:
  opened and written in place, no temporary file, no rename (a FIFO with no reader is
  refused rather than waited on);
- a symbolic link is **refused**: writing through it would let a link committed to a
  repository (``out.csv -> ~/.bashrc``) overwrite any file the user can write, and
  replacing it would destroy the link; pass the link's target itself;
- a directory, a block device or a socket is refused.

The temporary file's name is short (at most 32 characters of the target's name), so a
target name of up to the file system's limit (255 bytes) can be written.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

from ..errors import OutputError

STANDARD_OUTPUT = "-"
_TEMPORARY_NAME_PART = 32  # characters of the target's name kept in the temporary file's name


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike[str], mode: str = "wb", **open_options: Any) -> Iterator[IO[Any]]:
    """Open a temporary file beside ``path``; on success it replaces ``path`` atomically.

    ``mode`` is ``"wb"`` or ``"w"`` (text; ``open_options`` such as ``encoding`` and
    ``newline`` are passed to :func:`open`). On any exception inside the block the
    temporary file is removed and the target is left as it was. A device or FIFO is
    written through (see the module docstring). Operating-system errors (missing
    directory, permission, disk full) are raised as :class:`~mechc.errors.OutputError`
    naming ``path``.
    """
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_output writes whole files: mode must be 'w' or 'wb', got {mode!r}")
    target = Path(path)
    if check_output_target(target) == "write-through":
        with _written_through(target) as descriptor:
            try:
                with os.fdopen(os.dup(descriptor), mode, **open_options) as file:
                    yield file
            except OSError as error:
                raise _output_error(target, error) from error
        return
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
    fsynced and renamed onto ``path``. On any exception it is removed. For a device or
    FIFO the yielded path is ``path`` itself, written through.
    """
    target = Path(path)
    if check_output_target(target) == "write-through":
        with _written_through(target):
            yield target
        return
    directory = target.parent
    try:
        prefix = f".{target.name[:_TEMPORARY_NAME_PART]}."
        descriptor, name = tempfile.mkstemp(dir=directory, prefix=prefix, suffix=".tmp")
    except OSError as error:
        raise _output_error(target, error) from error
    os.close(descriptor)
    temporary = Path(name)
    try:
        yield temporary
        _fsync(temporary)
        _preserve_mode(temporary, target)
        if check_output_target(target) != "replace":  # became a link or a device meanwhile
            raise OutputError(f"cannot write `{target}`: it stopped being a regular file while it was written")
        os.replace(temporary, target)
    except BaseException as error:
        with contextlib.suppress(FileNotFoundError):
            temporary.unlink()
        if isinstance(error, OSError) and not isinstance(error, OutputError):
            raise _output_error(target, error) from error
        raise
    _fsync_directory(directory)


def check_output_target(path: str | os.PathLike[str]) -> str:
    """How ``path`` will be written: ``"replace"`` (a new or regular file) or ``"write-through"``.

    Raises :class:`OutputError`, with the fix, for a target mechc does not write: a
    symbolic link, a directory, a block device, a socket, or a path whose folder does
    not exist.
    """
    target = Path(path)
    if str(path) == STANDARD_OUTPUT:
        raise OutputError("cannot write this output to standard output (`-`): only CSV goes there (--csv -); give a file name")
    try:
        info = os.lstat(target)
    except FileNotFoundError:
        info = None
    except OSError as error:
        raise _output_error(target, error) from error
    if info is None:
        if not target.parent.is_dir():
            raise OutputError(
                f"cannot write `{target}`: `{target.parent}` is not an existing directory; create it first"
            )
        return "replace"
    kind = info.st_mode
    if stat.S_ISREG(kind):
        return "replace"
    if stat.S_ISCHR(kind) or stat.S_ISFIFO(kind):
        return "write-through"
    if stat.S_ISLNK(kind):
        raise OutputError(
            f"cannot write `{target}`: it is a symbolic link (to `{os.readlink(target)}`); mechc neither writes "
            "through links nor replaces them. Give the link's target as the path, or remove the link"
        )
    if stat.S_ISDIR(kind):
        raise OutputError(f"cannot write `{target}`: it is a directory; give a file name inside it, e.g. `{target / 'run.csv'}`")
    what = "a block device" if stat.S_ISBLK(kind) else "a socket" if stat.S_ISSOCK(kind) else "not a regular file"
    raise OutputError(f"cannot write `{target}`: it is {what}; give the path of a regular file")


def same_output_files(paths: list[str | os.PathLike[str]]) -> tuple[str, str] | None:
    """The first two of ``paths`` that name one file (after resolving ``..`` and links), or None."""
    seen: dict[str, str] = {}
    for path in paths:
        if str(path) == STANDARD_OUTPUT:
            continue
        key = os.path.realpath(path)
        with contextlib.suppress(OSError):
            info = os.stat(path)  # an existing file: its identity, which also catches hard links
            key = f"{info.st_dev}:{info.st_ino}"
        if key in seen:
            return seen[key], str(path)
        seen[key] = str(path)
    return None


@contextlib.contextmanager
def _written_through(target: Path) -> Iterator[int]:
    """An open write descriptor on a device or FIFO, held for the whole write.

    Opened non-blocking first, so that a FIFO nobody reads is refused (ENXIO) instead of
    hanging; then made blocking for the writes. Holding it open while a library writes
    the path keeps a FIFO's reader from seeing end-of-file in between.
    """
    try:
        descriptor = os.open(target, os.O_WRONLY | os.O_NONBLOCK | os.O_NOCTTY)
    except OSError as error:
        if error.errno == errno.ENXIO:
            raise OutputError(f"cannot write `{target}`: it is a FIFO that no process reads; start the reader first") from None
        raise _output_error(target, error) from error
    try:
        flags = fcntl.fcntl(descriptor, fcntl.F_GETFL)
        fcntl.fcntl(descriptor, fcntl.F_SETFL, flags & ~os.O_NONBLOCK)
        yield descriptor
    finally:
        os.close(descriptor)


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
