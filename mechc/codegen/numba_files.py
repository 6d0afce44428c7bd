"""numba's cache files of a generated module: found where numba looks, and removed unless trusted.

``@njit(cache=True)`` keeps, per function, an index ``<module>.<function>-<line>.pyXY.nbi``
and data files ``....<n>.nbc`` in the directory its cache locator picks for the module
file: ``<module dir>/__pycache__``, ``$NUMBA_CACHE_DIR/<dir name>_<hash>`` when that is
set, or numba's user-wide cache when ``__pycache__`` is not writable. Both kinds are
pickles, and loading one runs code, so before a module is imported every file of it
there that ``trust.file_problem`` rejects is removed (numba then recompiles), and a
directory that cannot be trusted is refused.
"""

from __future__ import annotations

import os
import shutil
import stat
import types
from pathlib import Path

from .cache_dir import CacheError
from .trust import directory_problem, file_problem, make_private


def _probe():  # pragma: no cover - never called, only its code object is used
    return None


def numba_cache_directory(module_file: Path) -> Path:
    """The directory numba caches the functions of ``module_file`` in (asked of numba's own locators)."""
    from numba.core.caching import FunctionCache

    code = _probe.__code__.replace(co_filename=str(module_file))
    try:
        return Path(FunctionCache(types.FunctionType(code, {})).cache_path)
    except RuntimeError as error:  # no locator can cache this file
        raise CacheError(f"numba cannot cache the generated module {module_file}: {error}") from None


def remove_untrusted_numba_files(module_file: Path, module_name: str) -> list[str]:
    """Make numba's cache of ``module_name`` safe to load; what was removed, and why.

    The in-tree ``__pycache__`` (inside the trusted cache directory) is replaced when it
    is not a directory of the current user that only they can write to, and made private
    (0700) once its files are checked (all of them, when it was not private yet). Another directory (``$NUMBA_CACHE_DIR``, numba's
    user-wide cache) must be trusted, or ``CacheError``.
    """
    removed = _prepare_in_tree_directory(module_file.parent / "__pycache__")
    directory = numba_cache_directory(module_file)
    in_tree = os.path.realpath(directory) == os.path.realpath(module_file.parent / "__pycache__")
    problem = directory_problem(Path(os.path.realpath(directory)))
    if problem is not None:
        raise CacheError(
            f"numba's cache directory {directory} for the generated module {module_file.name} cannot be trusted: "
            f"{problem}; mechc does not let numba load machine code (pickles) from it"
            + ("" if in_tree else ". Hint: unset NUMBA_CACHE_DIR or point it to a directory of your own that only "
                                  "you can write to")  # fmt: skip
        )
    folder = os.lstat(directory)  # as it was: a group that could enter could write its group-writable files
    # The in-tree directory is made private below: every file in it is judged now, by the mode it had,
    # not only this module's (another module's file, checked later, would pass in a private directory).
    every_file = in_tree and bool(folder.st_mode & 0o077)
    with os.scandir(directory) as entries:
        for entry in entries:
            if not every_file and not entry.name.startswith(module_name + "."):
                continue
            reason = file_problem(entry.stat(follow_symlinks=False), folder)
            if reason is not None:
                _remove(Path(entry.path), reason)
                removed.append(f"numba's cached file {entry.path}: {reason}")
    if in_tree:
        problem = make_private(Path(directory))
        if problem is not None:
            raise CacheError(f"numba's cache directory {directory}: {problem}")
    return removed


def _prepare_in_tree_directory(path: Path) -> list[str]:
    """``path`` (``<cache>/__pycache__``) as a directory of the current user's, before numba creates it."""
    removed = []
    try:
        info = os.lstat(path)
    except FileNotFoundError:
        info = None
    if info is not None:
        problem = "it is not a directory" if not stat.S_ISDIR(info.st_mode) else directory_problem(path)
        if problem is not None:
            _remove(path, problem)
            removed.append(f"numba's cache directory {path}: {problem}")
    try:
        os.mkdir(path, 0o700)
    except FileExistsError:
        pass
    except OSError as error:
        raise CacheError(f"cannot create numba's cache directory {path}: {error.strerror}") from None
    return removed


def _remove(path: Path, reason: str) -> None:
    try:
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path)
        else:
            os.unlink(path)
    except OSError as error:
        raise CacheError(
            f"the cached file {path} cannot be trusted ({reason}) and cannot be removed ({error.strerror}); "
            "remove it, or set MECHC_CACHE_DIR to a directory of your own"
        ) from None
