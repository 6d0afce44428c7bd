"""``model.sweep(...)``: a sweep from Python, its rows as one pyarrow table."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..errors import ModelError, SimulationError
from .plan import SweepPlan, from_columns, plan_sweep
from .runner import SweepRunner
from .summaries import summary_function


def sweep(compiled: Any, *, parameters: Mapping[str, Any] | None = None, initial_state: Mapping[str, Any] | None = None,
          description: Mapping[str, Any] | None = None, summaries: Mapping[str, Any] | None = None,
          threads: int | None = None, **options: Any):  # fmt: skip
    """Run ``compiled`` once per row of the sweep and return the rows as a pyarrow table.

    The runs are given either as explicit values, ``parameters={"l": [0.5, 1.0, 2.0]}`` and
    ``initial_state={"theta": [...]}`` (zipped: one value of each per run), or as a sweep
    ``description`` (the ``sweep:`` section's grammar, ``mechc.sweep.description``; the
    model's own ``sweep:`` section when neither is given). ``summaries``: a list of
    ``{name, quantity, reduction}`` (``mechc.summaries``, e.g. ``{"name": "E_drift",
    "quantity": "E", "reduction": "drift"}``), or a mapping of names to callables
    ``trajectory -> float``; by default the description's own ``summaries``.
    ``options`` are those of ``simulate`` (duration, dt, integrator, ...).
    """
    plan = build_plan(compiled, parameters=parameters, initial_state=initial_state, description=description)
    if summaries is None and description is None and parameters is None and initial_state is None:
        summaries = _model_summaries(compiled)
    elif summaries is None and description is not None:
        summaries = description.get("summaries")
    names, summarize, observed = summary_function(compiled, summaries)
    options.setdefault("observe", observed)
    runner = SweepRunner(compiled, plan, summaries=summarize, summary_names=names, threads=threads, **options)
    return runner.run().table()


def build_plan(compiled: Any, *, parameters=None, initial_state=None, description=None) -> SweepPlan:
    """The plan of the API's arguments (see :func:`sweep`), its names checked against the model."""
    from .description import check_sweep, sweepable_names

    if description is None and parameters is None and initial_state is None:
        description = _model_sweep(compiled)
    if description is not None:
        if parameters is not None or initial_state is not None:
            raise SimulationError("give either a sweep description or parameters/initial_state values, not both")
        source = getattr(getattr(compiled, "model", None), "source", None)
        names = sweepable_names(source.data) if source is not None else tuple(compiled.parameter_names) + tuple(
            compiled.state_names)
        problems = check_sweep(description, names, lambda loc, key: None)
        if problems:
            raise ModelError(problems)
        return plan_sweep(description)
    values = {**(parameters or {}), **(initial_state or {})}
    plan = from_columns(values)
    from .runner import split_names

    split_names(compiled, plan.names)  # unknown names, with did-you-mean
    return plan


def _model_summaries(compiled: Any):
    from .summaries import SummarySource

    source = compiled.model.source
    if (source.data.get("sweep") or {}).get("summaries") is None:
        return None
    return SummarySource(source.text, source.file, ("sweep", "summaries"))


def _model_sweep(compiled: Any) -> Mapping[str, Any]:
    model = getattr(compiled, "model", None)
    data = getattr(getattr(model, "source", None), "data", None) or {}
    if data.get("sweep") is None:
        raise SimulationError("nothing to sweep: pass parameters={name: [values]} or a description, "
                              "or give the model a `sweep:` section")  # fmt: skip
    return data["sweep"]
