"""The model's ``sweep:`` section, checked at validation (the grammar is ``mechc.sweep.description``).

Checked here, with every other section, so that ``mechc validate`` reports a bad sweep and
``mechc sweep`` refuses it before anything is compiled or run. The kept trajectories' size
is bounded from below at validation, from the model's rows (``duration/dt + 1``) and its
least number of columns (t, q, q̇ and the outputs); ``mechc sweep`` checks it again with
the compiled model's exact columns.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from ..errors import Diagnostic
from ..source import SourceDocument


def check_sweep_section(source: SourceDocument, diagnostics: list[Diagnostic]) -> None:
    """Append the problems of ``source``'s ``sweep:`` section (if it has one) to ``diagnostics``."""
    data = source.data.get("sweep")
    if data is None:
        return
    from ..sweep.description import check_sweep, sweepable_names

    def locate(loc: tuple, key: bool):
        return source.key_span(loc) if key else source.span(loc)

    diagnostics.extend(check_sweep(data, sweepable_names(source.data), locate, ("sweep",),
                                   row_bytes=least_row_bytes(source.data)))  # fmt: skip


def least_row_bytes(data: Mapping) -> int | None:
    """At least the bytes of one run's stored rows: rows × (1 + 2 coordinates + outputs) × 8, or None if unknown."""
    simulate = data.get("simulate")
    if not isinstance(simulate, Mapping):
        return None
    duration, dt = simulate.get("duration"), simulate.get("dt")
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v > 0
               for v in (duration, dt)):  # fmt: skip
        return None
    coordinates = data.get("coordinates") if isinstance(data.get("coordinates"), Mapping) else {}
    outputs = data.get("outputs") if isinstance(data.get("outputs"), Mapping) else {}
    rows = math.floor(duration / dt) + 1
    return rows * (1 + 2 * len(coordinates) + len(outputs)) * 8
