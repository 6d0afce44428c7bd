"""Which files ``mechc check PATH...`` checks: the files given, and under each directory
(recursively, in sorted order, not following links to directories) every ``.yaml``/``.yml``
file whose first line that is not blank or a comment starts with ``mechc:``.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

_HEAD_BYTES = 4096


def discover(paths: list[Path]) -> list[Path]:
    found: list[Path] = []
    for path in paths:
        if path.is_dir():
            for root, dirs, files in os.walk(path):
                dirs.sort()
                for name in sorted(files):
                    candidate = Path(root) / name
                    if candidate.suffix in (".yaml", ".yml") and is_model_file(candidate):
                        found.append(candidate)
        else:
            found.append(path)  # a missing or odd file is reported by the model reader
    return list(dict.fromkeys(found))


def is_model_file(path: Path) -> bool:
    """Whether ``path`` is a regular file whose first meaningful line starts with ``mechc:``."""
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            return False
        with open(path, "rb") as file:
            head = file.read(_HEAD_BYTES).decode("utf-8", errors="replace")
    except OSError:
        return False
    for line in head.splitlines():
        text = line.strip()
        if text and not text.startswith("#"):
            return text.startswith("mechc:")
    return False
