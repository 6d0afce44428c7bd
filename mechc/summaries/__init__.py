"""Summaries of a finished run: a quantity (a column or an expression of columns, ``t`` and
parameters) reduced to a number (``final``, ``max``, ``drift``, ...), or taken at every row.

Shared by ``checks:`` (a bound on each summary) and ``sweep.summaries`` (a number per run).
Evaluated with numpy on a :class:`RunData`, built from a trajectory or from a run's arrays.
The names are loaded on first use, so that the model schema can read the registry of
reductions without importing numpy (``mechc validate`` stays fast).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

_EXPORTS = {
    "evaluate_array": "array_evaluate",
    "SUMMARY_KEYS": "read",
    "SummaryContext": "read",
    "read_quantity": "read",
    "read_summary": "read",
    "REDUCTIONS": "reductions",
    "Reduction": "reductions",
    "reduction_forms": "reductions",
    "reduction_schema": "reductions",
    "RunData": "run_data",
    "stop_of": "run_data",
    "Quantity": "summary",
    "Summary": "summary",
}
__all__ = sorted(_EXPORTS)

if TYPE_CHECKING:
    from .array_evaluate import evaluate_array as evaluate_array
    from .read import SUMMARY_KEYS as SUMMARY_KEYS
    from .read import SummaryContext as SummaryContext
    from .read import read_quantity as read_quantity
    from .read import read_summary as read_summary
    from .reductions import REDUCTIONS as REDUCTIONS
    from .reductions import Reduction as Reduction
    from .reductions import reduction_forms as reduction_forms
    from .reductions import reduction_schema as reduction_schema
    from .run_data import RunData as RunData
    from .run_data import stop_of as stop_of
    from .summary import Quantity as Quantity
    from .summary import Summary as Summary


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
