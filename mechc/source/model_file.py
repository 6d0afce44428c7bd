"""Read the bytes of a model file without following it anywhere unsafe.

A model file comes from a repository, and a pull request can commit anything there,
including symbolic links. The rules, each checked before a byte is read:

* **Links stay inside the model root.** The root is the current directory when the
  path given lies under it (in CI, the checkout), else the directory that holds the
  file. A link (of the file or of a directory on the way) whose real target leaves the
  root is refused, so a committed link to ``/proc/self/environ`` or ``~/.ssh/id_rsa``
  is never read (nor quoted in an error message).
* **Only regular files.** FIFOs, devices, sockets and directories are refused from
  ``os.stat`` before ``open``, so nothing blocks (a FIFO would wait for a writer) and
  no device is opened; the file is opened with ``O_NONBLOCK | O_NOFOLLOW`` and its
  ``fstat`` must be the same regular file, which closes the race with a swap.
* **Bounded size.** ``st_size`` is checked against :data:`MAX_BYTES` before reading,
  at most ``MAX_BYTES + 1`` bytes are read, and a file whose content is not the size
  its ``stat`` reports (``/proc`` and ``/sys`` pseudo-files, a file being written) is
  refused.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from ..errors import Diagnostic, ModelError

MAX_BYTES = 2_000_000
"""Size of a model file in bytes: bounds memory and parse time (a large model is tens of kilobytes)."""
_OPEN_FLAGS = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0)
_REGULAR_HINT = "a model file must be a regular file of YAML text"
_KINDS = (
    (stat.S_ISDIR, "a directory"),
    (stat.S_ISFIFO, "a named pipe (FIFO)"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)


def read_model_file(path: str | Path) -> bytes:
    """The bytes of the model file at ``path``; ``ModelError`` for anything the rules above refuse."""
    file = str(path)
    try:
        real, root = _real_path_in_root(path)
    except (OSError, ValueError) as error:  # the current directory is gone; a NUL in the path
        raise ModelError(f"cannot read {file}: {getattr(error, 'strerror', None) or error}") from None
    if not _inside(real, root):
        raise _refused(
            file,
            f"it resolves through a symbolic link to `{real}`, outside `{root}`",
            "mechc follows symbolic links only inside the current directory (or the file's own directory); "
            "copy the model into the repository instead of linking to it",
        )
    try:
        before = os.stat(real)
        if not stat.S_ISREG(before.st_mode):
            raise _refused(file, f"it is {_kind(before.st_mode)}, not a regular file", _REGULAR_HINT)
        _check_size(file, before.st_size)
        descriptor = os.open(real, _OPEN_FLAGS)
    except OSError as error:
        raise ModelError(f"cannot read {file}: {error.strerror or error}") from None
    try:
        opened = os.fstat(descriptor)
        if not stat.S_ISREG(opened.st_mode) or (opened.st_dev, opened.st_ino) != (before.st_dev, before.st_ino):
            raise _refused(file, "it was replaced while it was opened", "run mechc again on a file nobody is changing")
        _check_size(file, opened.st_size)
        data = _read_at_most(descriptor, MAX_BYTES + 1)
    except OSError as error:
        raise ModelError(f"cannot read {file}: {error.strerror or error}") from None
    finally:
        os.close(descriptor)
    _check_size(file, len(data))
    if len(data) != opened.st_size:
        raise _refused(
            file,
            f"its size is {opened.st_size} bytes but {len(data)} bytes were read: it is not an ordinary file "
            "(a /proc or /sys file) or it is being written",
            _REGULAR_HINT,
        )
    return data


def _real_path_in_root(path: str | Path) -> tuple[str, str]:
    """(the real path of ``path``, the root it must stay in), both without symbolic links."""
    here = os.getcwd()
    named = os.path.normpath(os.path.join(here, os.fspath(path)))
    root = here if _inside(named, here) else os.path.realpath(os.path.dirname(named))
    return os.path.realpath(os.path.join(here, os.fspath(path))), root


def _inside(path: str, root: str) -> bool:
    return path == root or path.startswith(root.rstrip(os.sep) + os.sep)


def _kind(mode: int) -> str:
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


def _check_size(file: str, size: int) -> None:
    if size > MAX_BYTES:
        measured = f" ({size} bytes)" if size != MAX_BYTES + 1 else ""
        raise _refused(file, f"it is larger than the limit of {MAX_BYTES} bytes{measured}",
                       "a model is a few kilobytes: split repeated structure into definitions")  # fmt: skip


def _read_at_most(descriptor: int, limit: int) -> bytes:
    chunks: list[bytes] = []
    left = limit
    while left > 0:
        chunk = os.read(descriptor, min(left, 1 << 16))
        if not chunk:
            break
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


def _refused(file: str, reason: str, hint: str) -> ModelError:
    return ModelError(Diagnostic(f"cannot read {file}: {reason}", None, hint))
