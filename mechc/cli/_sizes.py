"""``--max-memory 4GB``: a byte count with an optional unit (kB, MB, GB, TB; KiB, MiB, GiB, TiB)."""

from __future__ import annotations

import math
import re

from ..errors import SimulationError

_UNITS = {"": 1, "b": 1, "kb": 10**3, "mb": 10**6, "gb": 10**9, "tb": 10**12,
          "kib": 2**10, "mib": 2**20, "gib": 2**30, "tib": 2**40}  # fmt: skip
_SIZE = re.compile(r"\s*([0-9.]+(?:e[+-]?[0-9]+)?)\s*([a-z]*)\s*", re.IGNORECASE)


def parse_size(text: str) -> int:
    """``"4GB"`` -> 4000000000, ``"512MiB"`` -> 536870912, ``"1e9"`` -> 1000000000."""
    match = _SIZE.fullmatch(text)
    unit = match.group(2).lower() if match else ""
    number = float(match.group(1)) if match and match.group(1).count(".") <= 1 else math.nan
    if not match or unit not in _UNITS or not math.isfinite(number) or number <= 0:
        raise SimulationError(f"--max-memory expects a size such as 4GB, 512MiB or 1e9 (bytes); got `{text}`.")
    return int(number * _UNITS[unit])
