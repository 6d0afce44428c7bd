"""Parameter sweeps and Monte Carlo: many runs of one compiled model, one table of rows.

description (``sweep:`` grammar, located checks, pure Python) -> plan (the runs' values)
-> runner (nogil drivers on threads) -> table (pyarrow, Parquet). See docs/architecture.md.
"""

from __future__ import annotations

__all__ = ["sweep"]


def sweep(compiled, **arguments):
    """Run a sweep of ``compiled``; see :func:`mechc.sweep.api.sweep`."""
    from .api import sweep as _sweep

    return _sweep(compiled, **arguments)
