"""The reductions of a quantity over a run's rows: one registry, from which the model
format's schema, the documentation and the error messages are all derived.

With ``x_k = x(t_k)`` at the output rows ``t_0 < ... < t_N`` (the last row is where the
run ended, also when it ended early):

    final           x_N
    initial         x_0
    at: τ           x(τ), linear between the two rows around τ (NaN outside [t_0, t_N])
    max / min       max_k x_k / min_k x_k
    max_abs         max_k |x_k|
    mean            (1 / (t_N − t_0)) ∫ x dt, trapezoidal rule over the rows
    rms             sqrt((1 / (t_N − t_0)) ∫ x² dt), trapezoidal rule over the rows
    drift           max_k |x_k − x_0|
    time_of: name   the time at which stop condition `name` ended the run (NaN if it did not)
    (none)          every row: the check or summary holds for each x_k

A single row has mean x_0 and rms |x_0|. A row that is not finite makes every reduction
over the rows NaN (never silently skipped), so a bound on it fails.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable, Literal

if TYPE_CHECKING:  # numpy is imported by the functions only: the model schema reads this table
    import numpy as np

    from .run_data import RunData

Argument = Literal["none", "time", "stop"]


@dataclass(frozen=True)
class Reduction:
    """One way to reduce the values of a quantity at the rows of a run to a number.

    ``argument`` is what the reduction takes in the model file: ``none`` (``reduction: max``),
    ``time`` (``reduction: {at: 2.5}``, an expression of the parameters) or ``stop``
    (``reduction: {time_of: swung_up}``, the name of a stop condition; it reads no quantity).
    """

    name: str
    description: str
    argument: Argument
    apply: Callable[["np.ndarray", "RunData", object], float]


def _finite_or_nan(function):
    def apply(values: np.ndarray, run: RunData, argument: object) -> float:
        import numpy as np

        if len(values) == 0 or not np.all(np.isfinite(values)):
            return float("nan")
        return float(function(values, run, argument))

    return apply


def _time_average(values: np.ndarray, times: np.ndarray) -> float:
    import numpy as np

    span = times[-1] - times[0]
    if len(values) < 2 or span <= 0:
        return float(values[0])
    return float(np.trapezoid(values, times) / span)


def _at(values: np.ndarray, run: RunData, time: object) -> float:
    import numpy as np

    tau = float(time)  # type: ignore[arg-type]
    times = run.times
    if not (times[0] <= tau <= times[-1]):
        return float("nan")
    return float(np.interp(tau, times, values))


def _max(x, run, argument):
    import numpy as np

    return np.max(x)


def _min(x, run, argument):
    import numpy as np

    return np.min(x)


def _max_abs(x, run, argument):
    import numpy as np

    return np.max(np.abs(x))


def _drift(x, run, argument):
    import numpy as np

    return np.max(np.abs(x - x[0]))


def _rms(x, run, argument):
    import numpy as np

    return np.sqrt(_time_average(x * x, run.times))


def _time_of(values: np.ndarray, run: RunData, stop: object) -> float:
    return float(run.end_time) if run.stop == stop else float("nan")


REDUCTIONS: dict[str, Reduction] = {
    r.name: r
    for r in (
        Reduction("final", "the value at the last row (where the run ended)", "none",
                  _finite_or_nan(lambda x, run, a: x[-1])),
        Reduction("initial", "the value at the first row", "none", _finite_or_nan(lambda x, run, a: x[0])),
        Reduction("at", "the value at a time (linear between rows; an expression of the parameters)", "time",
                  _finite_or_nan(_at)),
        Reduction("max", "the largest value over the rows", "none", _finite_or_nan(_max)),
        Reduction("min", "the smallest value over the rows", "none", _finite_or_nan(_min)),
        Reduction("max_abs", "the largest |value| over the rows", "none",
                  _finite_or_nan(_max_abs)),
        Reduction("mean", "the time average over the rows (trapezoidal rule)", "none",
                  _finite_or_nan(lambda x, run, a: _time_average(x, run.times))),
        Reduction("rms", "the root mean square over time (trapezoidal rule on the square)", "none",
                  _finite_or_nan(_rms)),
        Reduction("drift", "max |x - x(0)| over the rows", "none",
                  _finite_or_nan(_drift)),
        Reduction("time_of", "the time at which the named stop condition ended the run (NaN if it did not)",
                  "stop", _time_of),
    )
}  # fmt: skip
"""Every reduction by name. Without a reduction a quantity is taken at every row."""


def reduction_names() -> tuple[str, ...]:
    return tuple(REDUCTIONS)


def reduction_schema() -> dict:
    """The JSON Schema of a ``reduction:`` value, derived from :data:`REDUCTIONS`."""
    plain = [r.name for r in REDUCTIONS.values() if r.argument == "none"]
    forms: list[dict] = [{"enum": plain, "description": "; ".join(f"`{r.name}`: {r.description}"
                                                             for r in REDUCTIONS.values() if r.argument == "none")}]
    for r in REDUCTIONS.values():
        if r.argument == "time":
            value = {"type": ["string", "number"], "description": r.description}
        elif r.argument == "stop":
            value = {"type": "string", "description": r.description}
        else:
            continue
        forms.append({"type": "object", "properties": {r.name: value}, "required": [r.name],
                      "additionalProperties": False})  # fmt: skip
    return {"oneOf": forms}


def reduction_forms() -> str:
    """The reductions as a user writes them, for hints: ``final``, ..., ``{at: <time>}``, ..."""
    shown = []
    for r in REDUCTIONS.values():
        if r.argument == "none":
            shown.append(f"`{r.name}`")
        elif r.argument == "time":
            shown.append(f"`{{{r.name}: <time>}}`")
        else:
            shown.append(f"`{{{r.name}: <stop condition>}}`")
    return ", ".join(shown)
