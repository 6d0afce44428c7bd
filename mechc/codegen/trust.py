"""Whether a file or directory of the cache may be trusted: only the current user can have written it.

Importing a generated module runs it, and numba's index and data files are pickles
(loading one runs code), so a cached file is used only if no other user could have
put it there or changed it:

* a directory is trusted if it is a real directory owned by the current user that
  neither its group nor others can write, and every directory above it is owned by
  the current user or root and is not writable by group or others unless it is
  sticky (``/tmp``): otherwise another user could rename it away and put their own
  in its place;
* a file is trusted if it is a regular file (not a link), with one name, owned by the
  current user, not writable by others, and not writable by its group unless its
  directory lets no group member in.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path


def _user() -> int:
    return os.geteuid()


def directory_problem(path: Path) -> str | None:
    """Why the directory ``path`` (absolute, resolved) is not trusted, or None."""
    try:
        info = os.lstat(path)
    except OSError as error:
        return f"it cannot be inspected ({error.strerror})"
    if stat.S_ISLNK(info.st_mode) or not stat.S_ISDIR(info.st_mode):
        return "it is not a directory"
    if info.st_uid != _user():
        return f"it is owned by another user (uid {info.st_uid}), not by the current user (uid {_user()})"
    if info.st_mode & stat.S_IWOTH:
        return "it is writable by other users"
    if info.st_mode & stat.S_IWGRP:
        return "it is writable by its group"
    return ancestors_problem(path)


def ancestors_problem(path: Path) -> str | None:
    """Why a directory above ``path`` would let another user replace ``path``, or None."""
    for parent in Path(path).parents:
        try:
            info = os.stat(parent)
        except OSError as error:
            return f"its parent directory {parent} cannot be inspected ({error.strerror})"
        if info.st_uid not in (_user(), 0):
            return f"its parent directory {parent} is owned by another user (uid {info.st_uid})"
        if info.st_mode & 0o022 and not info.st_mode & stat.S_ISVTX:
            return f"its parent directory {parent} is writable by other users"
    return None


def file_problem(info: os.stat_result, directory: os.stat_result) -> str | None:
    """Why the file with status ``info`` in a directory with status ``directory`` is not trusted, or None."""
    if not stat.S_ISREG(info.st_mode):
        return "it is not a regular file"
    if info.st_uid != _user():
        return f"it is owned by another user (uid {info.st_uid}), not by the current user (uid {_user()})"
    if info.st_mode & stat.S_IWOTH:
        return "it is writable by other users"
    if info.st_mode & stat.S_IWGRP and directory.st_mode & stat.S_IRWXG:
        return "it is writable by its group"
    if info.st_nlink != 1:
        return f"it has {info.st_nlink} names (hard links)"
    return None


def make_private(path: Path) -> str | None:
    """Remove group and other permissions from the trusted directory ``path``; why that failed, or None."""
    try:
        mode = stat.S_IMODE(os.lstat(path).st_mode)
        if mode & 0o077:
            os.chmod(path, 0o700)
    except OSError as error:
        return f"its permissions cannot be made private ({error.strerror})"
    return None
