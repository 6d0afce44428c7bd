"""Read a model's ``checks:`` section against its compiled columns, with located errors.

Runs after compilation (the columns — coordinates, rates or momenta, energies, power
balance, λ, inputs, outputs, points, body poses — are the compiled model's), so a wrong
name is refused by ``mechc check`` (exit 2) with ``file:line:col`` and a hint, before
anything is simulated.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..errors import Diagnostic, ModelError
from ..schema.checks_spec import DEFAULT_POWER_RESIDUAL
from ..schema.expressions import ExpressionReader
from ..summaries import SummaryContext, read_summary
from ..summaries.columns import columns_hint
from ..summaries.columns import run_columns as run_columns
from .bounds import BOUND_KEYS, EQUALS_ATOL, EQUALS_RTOL, Above, Below, Between, Equals
from .check import Check
from .defaults import FINITE_CHECK, POWER_CHECK
from .outcome import OUTCOME_CHECK, ExpectedOutcome

RESERVED_NAMES = (OUTCOME_CHECK, FINITE_CHECK, POWER_CHECK, "golden")


@dataclass(frozen=True)
class GoldenSettings:
    signals: tuple[str, ...]
    dt: float
    rtol: float
    atol: float
    time_tolerance: float
    line: int


@dataclass(frozen=True)
class ModelChecks:
    checks: tuple[Check, ...]
    outcome: ExpectedOutcome
    golden: GoldenSettings | None
    power_bound: float
    line: int  # where the defaults are reported: the `checks:` key, else the model's `name`


def read_checks(compiled: Any) -> ModelChecks:
    """The model's checks; ``ModelError`` with every problem of the section otherwise."""
    model = compiled.model
    source, data = model.source, model.source.data.get("checks")
    diagnostics: list[Diagnostic] = []
    reader = ExpressionReader(source, diagnostics)
    parameters = tuple(compiled.parameter_names)
    context = SummaryContext(run_columns(compiled), parameters, tuple(compiled.event_names))
    data = data if isinstance(data, dict) else {}
    line = source.key_span(("checks",)).line if "checks" in source.data else source.span(("name",)).line
    checks = []
    seen: dict[str, int] = {}
    for index, item in enumerate(data.get("expect") or []):
        loc = ("checks", "expect", index)
        check = _check(reader, loc, item, context, parameters)
        if check is None:
            continue
        name_span = source.span(loc + ("name",))
        if check.name in RESERVED_NAMES:
            diagnostics.append(Diagnostic(f"`{check.name}` is the name of a check mechc makes itself", name_span,
                                          f"call it e.g. `{check.name}_check`"))  # fmt: skip
        elif check.name in seen:
            diagnostics.append(Diagnostic(f"two checks are named `{check.name}` (the first on line {seen[check.name]})",
                                          name_span, "give each check its own `name`"))  # fmt: skip
        else:
            seen[check.name] = name_span.line
            checks.append(check)
    outcome = _outcome(reader, data.get("outcome", "finished"), context, line)
    golden = _golden(reader, data, context, compiled) if "golden" in data else None
    if diagnostics:
        raise ModelError(sorted(dict.fromkeys(diagnostics), key=lambda d: (d.span.line, d.span.column)))
    bound = data.get("power_residual_below", DEFAULT_POWER_RESIDUAL)
    return ModelChecks(tuple(checks), outcome, golden, float(bound), line)


def _check(reader: ExpressionReader, loc: tuple, item: Any, context: SummaryContext, parameters) -> Check | None:
    summary = read_summary(reader, loc, item, context, what="check")
    if not isinstance(item, dict):
        return None
    source, diagnostics = reader.source, reader.diagnostics
    given = [key for key in BOUND_KEYS if key in item]
    if len(given) != 1:
        what = "no bound" if not given else f"{len(given)} bounds ({', '.join(f'`{k}`' for k in given)})"
        diagnostics.append(Diagnostic(f"check `{item.get('name')}` has {what}; it needs exactly one",
                                      source.span(loc), "add one of `below: <number>`, `above: <number>`, "
                                      "`between: [lo, hi]`, `equals: <expression>` (with `rtol`, `atol`)"))  # fmt: skip
        return None
    key = given[0]
    value, vloc = item[key], loc + (key,)
    for tolerance in ("rtol", "atol"):
        if tolerance in item and key != "equals":
            diagnostics.append(Diagnostic(f"`{tolerance}` is a tolerance of `equals`, not of `{key}`",
                                          source.key_span(loc + (tolerance,)),
                                          f"widen the bound itself, or remove `{tolerance}`"))  # fmt: skip
    if key == "equals":
        every_row = summary is not None and summary.every_row
        names = set(parameters) | ({"t"} if every_row else set())
        expression = reader.read(vloc, value, names)
        if expression is None:
            return None
        if summary is not None and not every_row and "t" in expression.names:
            reader.refuse_names(vloc, expression, ["t"],
                                "`equals` after a reduction is a number: an expression of the parameters, not of `{name}`",
                                "drop the reduction to compare the closed form at every row")  # fmt: skip
            return None
        bound = Equals(expression, float(item.get("rtol", EQUALS_RTOL)), float(item.get("atol", EQUALS_ATOL)))
    elif key == "between":
        if not (isinstance(value, list) and len(value) == 2 and all(_is_number(v) for v in value)):
            diagnostics.append(Diagnostic("`between` is a list of two numbers [lo, hi]", source.span(vloc),
                                          "write e.g. `between: [0.9, 1.1]`"))  # fmt: skip
            return None
        if value[0] > value[1]:
            diagnostics.append(Diagnostic(f"`between: [{value[0]}, {value[1]}]` is empty: lo > hi",
                                          source.span(vloc), f"write `between: [{value[1]}, {value[0]}]`"))  # fmt: skip
            return None
        bound = Between(float(value[0]), float(value[1]))
    else:
        if not _is_number(value):
            diagnostics.append(Diagnostic(f"the bound `{key}` is not a number: `{value}`", source.span(vloc),
                                          f"write a number, e.g. `{key}: 1.0e-6`; a closed form goes under `equals`"))  # fmt: skip
            return None
        bound = Below(float(value)) if key == "below" else Above(float(value))
    if summary is None:
        return None
    return Check(summary, bound, source.span(loc + ("name",)).line, str(item.get("description") or ""))


def _outcome(reader: ExpressionReader, value: Any, context: SummaryContext, line: int) -> ExpectedOutcome:
    source, loc = reader.source, ("checks", "outcome")
    line = source.key_span(loc).line if source.has(loc) else line
    if not isinstance(value, dict):
        return ExpectedOutcome(line=line)
    stop, window = value.get("stop"), value.get("between")
    if stop not in context.stop_names:
        from ..expr.refusals import did_you_mean

        known = ", ".join(f"`{s}`" for s in context.stop_names) or "none (add one under `simulate.stop_when`)"
        hint = " ".join(filter(None, [did_you_mean(str(stop), context.stop_names), f"the stop conditions are: {known}"]))
        reader.diagnostics.append(Diagnostic(f"unknown stop condition `{stop}`", source.span(loc + ("stop",)), hint))
    if window is not None and isinstance(window, list) and len(window) == 2 and window[0] > window[1]:
        reader.diagnostics.append(Diagnostic(f"the time window [{window[0]}, {window[1]}] is empty: t0 > t1",
                                             source.span(loc + ("between",)), "write [t0, t1] with t0 <= t1"))  # fmt: skip
    return ExpectedOutcome(str(stop), tuple(float(v) for v in window) if window else None, line)


def _golden(reader: ExpressionReader, data: dict, context: SummaryContext, compiled: Any) -> GoldenSettings:
    from ..expr.refusals import did_you_mean

    from ..schema.checks_spec import GoldenSpec

    spec = compiled.model.spec.checks.golden or GoldenSpec()  # `golden:` with nothing under it: the defaults
    loc = ("checks", "golden")
    signals = tuple(spec.signals) if spec.signals is not None else tuple(compiled.state_names)
    for index, signal in enumerate(signals if spec.signals is not None else ()):
        if signal not in context.columns or signal == "t":
            hint = did_you_mean(signal, context.columns) or columns_hint(context.columns)
            reader.diagnostics.append(Diagnostic(f"unknown column `{signal}` in the golden signals",
                                                 reader.source.span(loc + ("signals", index)), hint))  # fmt: skip
    dt = float(spec.dt) if spec.dt is not None else float(compiled.settings.dt)
    return GoldenSettings(signals, dt, float(spec.rtol), float(spec.atol), float(spec.time_tolerance),
                          reader.source.key_span(loc).line)  # fmt: skip


def _is_number(value: Any) -> bool:
    import math

    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)

