"""The cache directory: private to the current user, or not used at all.

``$MECHC_CACHE_DIR``, else ``$XDG_CACHE_HOME/mechc``, else ``~/.cache/mechc``. It is
created with mode 0700 and used only if ``trust.directory_problem`` finds nothing
wrong with it. A directory that cannot be used (a file, not creatable, not writable,
owned by another user, writable by its group or others, below a directory that
others can write to) is not used: mechc says why, once, on stderr and keeps its
modules in a private temporary directory for the process, removed at exit. (mechc
does not chmod a directory it did not create: what others may have put in it while
it was open cannot be told from what they did not.)
"""

from __future__ import annotations

import atexit
import os
import shutil
import sys
import tempfile
from pathlib import Path

from ..errors import MechcError
from .trust import directory_problem


class CacheError(MechcError, OSError):
    """No usable cache directory, or a cached file that cannot be trusted and cannot be removed."""


_chosen: dict[str, Path] = {}


def default_cache_dir() -> Path:
    """``$MECHC_CACHE_DIR``, else ``~/.cache/mechc`` (``$XDG_CACHE_HOME/mechc``)."""
    explicit = os.environ.get("MECHC_CACHE_DIR")
    if explicit:
        return Path(explicit).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "mechc"


def cache_directory(requested: Path | str | None = None) -> Path:
    """The directory to keep generated modules in: ``requested`` (default: ``default_cache_dir()``) if usable.

    The answer is remembered for the process, so a fallback is announced once and reused.
    """
    wanted = str(requested) if requested is not None else str(default_cache_dir())
    if wanted not in _chosen:
        problem, directory = prepare_directory(Path(wanted))
        if problem is not None:
            directory = _private_temporary()
            print(
                f"warning: mechc does not use the cache directory {wanted}: {problem}; generated modules go to "
                f"the private temporary directory {directory} for this run (nothing is kept for the next one)\n"
                "  hint: `chmod 700` it if it is yours, or set MECHC_CACHE_DIR to a directory of your own that only "
                "you can write to",
                file=sys.stderr,
            )
        _chosen[wanted] = directory
    return _chosen[wanted]


def prepare_directory(path: Path) -> tuple[str | None, Path]:
    """Create ``path`` (mode 0700) and check it: (why it cannot be used or None, its resolved path)."""
    path = Path(os.path.abspath(path))
    try:
        path.mkdir(mode=0o700, parents=True, exist_ok=True)
    except FileExistsError:
        return "it exists and is not a directory", path
    except NotADirectoryError:
        return "a part of its path is not a directory", path
    except OSError as error:
        return f"it cannot be created ({error.strerror})", path
    real = Path(os.path.realpath(path))
    return directory_problem(real) or _writable_problem(real), real


def _writable_problem(directory: Path) -> str | None:
    try:
        fd, probe = tempfile.mkstemp(dir=directory, prefix=".mechc-probe-")
        os.close(fd)
        os.unlink(probe)
    except OSError as error:
        return f"files cannot be created in it ({error.strerror})"
    return None


def _private_temporary() -> Path:
    try:
        directory = Path(os.path.realpath(tempfile.mkdtemp(prefix="mechc-cache-")))
    except OSError as error:
        raise CacheError(
            f"no usable cache directory: a private temporary directory cannot be created either ({error.strerror}); "
            "set MECHC_CACHE_DIR to a directory of your own that only you can write to"
        ) from None
    atexit.register(shutil.rmtree, directory, ignore_errors=True)
    problem = directory_problem(directory)
    if problem is not None:
        raise CacheError(
            f"no usable cache directory: the temporary directory {directory} cannot be trusted either: {problem}; "
            "set MECHC_CACHE_DIR (or TMPDIR) to a directory of your own that only you can write to"
        )
    return directory
