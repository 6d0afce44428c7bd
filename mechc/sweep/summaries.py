"""What each row of a sweep reports: the summaries of ``mechc.summaries``, read against the compiled columns.

In a sweep (its ``summaries:`` list, or ``model.sweep(summaries=[...])``), each item is
``{name, quantity, reduction}`` as in ``checks:``; a sweep's summary needs a reduction
(one number per run). They are read after compilation, when the run's columns are
known (every column of a run: ``t``, the state, the observed quantities, the ``lambda_``
aliases and the body columns, ``mechc.summaries.columns``), with located errors in the
file they stand in, before anything runs.

A :class:`SummarySource` keeps the text the summaries stand in and their place in it, so
that a Dask worker reads exactly the same summaries from it (the reductions are
functions, which do not pickle; the text does).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from ..errors import Diagnostic, ModelError, SimulationError


@dataclass(frozen=True)
class SummarySource:
    """The summaries list at ``loc`` of the YAML ``text`` (a model, a sweep file, or the API's list dumped)."""

    text: str
    file: str
    loc: tuple

    def read(self, compiled: Any) -> tuple:
        """The summaries (``mechc.summaries.Summary``), or ``ModelError`` with every located problem."""
        from ..source import load_source_text

        return read_sweep_summaries(compiled, load_source_text(self.text, file=self.file), self.loc)


def from_items(items: list) -> SummarySource:
    """The API's summaries, ``[{"name": ..., "quantity": ..., "reduction": ...}, ...]``, as a source of their own."""
    import yaml

    return SummarySource(yaml.safe_dump({"summaries": items}, sort_keys=False), "<summaries>", ("summaries",))


def read_sweep_summaries(compiled: Any, source: Any, loc: tuple) -> tuple:
    from ..schema.expressions import ExpressionReader
    from ..summaries import SummaryContext, read_summary
    from ..summaries.columns import run_columns

    items = _at(source.data, loc)
    diagnostics: list[Diagnostic] = []
    if not isinstance(items, list):
        raise ModelError(Diagnostic("`summaries` is a list of {name, quantity, reduction}", source.span(loc),
                                    "write e.g. `summaries: [{name: E_drift, quantity: E, reduction: drift}]`"))  # fmt: skip
    reader = ExpressionReader(source, diagnostics)
    columns = run_columns(compiled)
    context = SummaryContext(columns, tuple(compiled.parameter_names), tuple(compiled.event_names))
    summaries, seen = [], set()
    for index, item in enumerate(items):
        summary = read_summary(reader, (*loc, index), item, context)
        if summary is None:
            continue
        if summary.reduction is None:
            diagnostics.append(Diagnostic(f"summary `{summary.name}` has no reduction; a sweep's row holds one number "
                                          "per summary", source.span((*loc, index)),
                                          "add e.g. `reduction: final` (or max, drift, mean, ...)"))  # fmt: skip
        elif summary.name in seen or summary.name in _reserved(compiled):
            diagnostics.append(Diagnostic(f"the column `{summary.name}` exists already in the sweep's table",
                                          source.span((*loc, index, "name")), "give the summary another name"))  # fmt: skip
        else:
            seen.add(summary.name)
            summaries.append(summary)
    if diagnostics:
        raise ModelError(sorted(dict.fromkeys(diagnostics), key=lambda d: (d.span.line, d.span.column) if d.span else (0, 0)))
    return tuple(summaries)


def summary_function(compiled: Any, summaries: Any) -> tuple[tuple[str, ...], Callable | None, bool]:
    """The summary names, one function trajectory -> {name: value}, and whether it reads observed quantities.

    ``summaries``: None, a :class:`SummarySource`, a list of summary items, or a mapping of
    column names to callables ``trajectory -> float`` (which may read anything: observed).
    Summaries that read only ``t`` and the state let the runs skip the observed quantities
    (``simulate(observe=False)``: the same states, a third of the cost at every-step rows).
    """
    if not summaries:
        return (), None, False
    if isinstance(summaries, Mapping):
        for name, function in summaries.items():
            if not callable(function):
                raise SimulationError(f"summary `{name}` must be a callable trajectory -> float; got {function!r}. "
                                      "Pass a list of {name, quantity, reduction} for mechc's summaries")  # fmt: skip
        functions = dict(summaries)
        return tuple(functions), lambda run: {name: float(f(run)) for name, f in functions.items()}, True
    source = summaries if isinstance(summaries, SummarySource) else from_items(list(summaries))
    from ..summaries.columns import columns_read, extra_columns, lambda_aliases

    read = source.read(compiled)
    stop_names = tuple(compiled.event_names)
    reads = columns_read(summary.quantity for summary in read)

    def summarize(run) -> dict[str, float]:
        from ..summaries import RunData

        data = RunData.from_trajectory(run, stop_names, extra=extra_columns(compiled, run, reads))
        values = {}
        for summary in read:
            value = summary.evaluate(data)
            values[summary.name] = float(value) if value is not None else math.nan
        return values

    aliases = lambda_aliases(compiled)  # lambda_<c> reads the observed force of constraint c
    observed = set(compiled.observed_names)
    return tuple(summary.name for summary in read), summarize, bool({aliases.get(n, n) for n in reads} & observed)


def _reserved(compiled: Any) -> set[str]:
    from .table import RESERVED

    return set(RESERVED)


def _at(data: Any, loc: tuple) -> Any:
    for key in loc:
        data = data.get(key) if isinstance(data, Mapping) else None
    return data
