"""Summaries of a finished run: a quantity (a column or an expression of columns, ``t`` and
parameters) reduced to a number (``final``, ``max``, ``drift``, ...), or taken at every row.

Shared by ``checks:`` (a bound on each summary) and ``sweep.summaries`` (a number per run).
Evaluated with numpy on a :class:`RunData`, built from a trajectory or from a run's arrays.
"""

from __future__ import annotations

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
