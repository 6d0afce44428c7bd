"""How big a run is before it runs: its output rows and memory, refused beyond a budget.

A run keeps one row per output time (``duration / dt + 1`` of them, plus the row where
it ends): the output times, the row times, the states and the observed quantities, all
float64, and writing it needs at most one more copy of the table (Parquet, rerun). So

    memory ≈ rows × (2 × columns + 1) × 8 bytes,   columns = 1 + states + observed

(a ``(t, states, observed)`` table held twice, plus the output times). A run whose
estimate exceeds ``max_memory`` (default :data:`DEFAULT_MAX_MEMORY`) is refused before
anything is allocated, with the ways to make it smaller.
"""

from __future__ import annotations

import math

from ..errors import SimulationError

DEFAULT_MAX_MEMORY = 2 * 1024**3  # bytes: fits the runners CI offers; raise with --max-memory / max_memory=
_FLOAT_BYTES = 8


def output_rows(duration: float, dt: float) -> int:
    """Rows of a run from 0 to ``duration`` every ``dt``: the output times plus the row where it ends."""
    intervals = duration / dt
    if not math.isfinite(intervals) or intervals >= 2.0**62:
        raise SimulationError(
            f"duration/dt = {duration:g}/{dt:g} = {intervals:.3g} output intervals: too many to store or even count. "
            "`dt` is the interval between logged rows: use a larger dt or a shorter duration."
        )
    return math.ceil(intervals) + 2


def run_memory(rows: int, n_state: int, n_observed: int) -> int:
    """Estimated bytes of a run with ``rows`` rows and its output (see the module docstring)."""
    columns = 1 + n_state + n_observed
    return rows * (2 * columns + 1) * _FLOAT_BYTES


def check_run_size(duration: float, dt: float, n_state: int, n_observed: int, max_memory: int | float | None) -> int:
    """The rows of the run; raises :class:`SimulationError` when its memory would exceed ``max_memory``."""
    budget = DEFAULT_MAX_MEMORY if max_memory is None else max_memory
    if isinstance(budget, bool) or not isinstance(budget, (int, float)) or not budget > 0:
        raise SimulationError(f"max_memory must be a positive number of bytes; got {max_memory!r}. Use e.g. 4e9.")
    rows = output_rows(duration, dt)
    needed = run_memory(rows, n_state, n_observed)
    if needed > budget:
        per_row = run_memory(1, n_state, n_observed)
        fitting = max(int(budget // per_row) - 2, 1)
        raise SimulationError(
            f"this run would store {rows:,} rows (duration {duration:g} s every dt = {dt:g} s) of "
            f"{1 + n_state + n_observed} columns: about {format_bytes(needed)} with its output, more than the memory "
            f"budget of {format_bytes(budget)}. Log fewer rows: a larger dt (the output interval; the integrator's "
            f"step stays as fine as it is, e.g. --dt {duration / fitting:.3g} --step {dt:g} logs every "
            f"{max(math.ceil(duration / fitting / dt), 2)}th step), a shorter duration, or raise the budget with "
            f"--max-memory (max_memory= in Python) if the machine has the memory."
        )
    return rows


def format_bytes(count: float) -> str:
    """``7.1 PiB``, ``512 MiB``: a byte count for people."""
    for unit in ("bytes", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if count < 1024 or unit == "PiB":
            return f"{count:.3g} {unit}" if unit != "bytes" else f"{int(count)} bytes"
        count /= 1024
    raise AssertionError("unreachable")
