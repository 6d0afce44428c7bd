"""What a summary reads from a finished run: its rows by column name, parameters and end.

A :class:`RunData` is built from a :class:`~mechc.simulate.Trajectory` or straight from
the arrays a run returns (times, states, observed quantities and their names), so that
a sweep can summarise each run without building a trajectory.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np


@dataclass(frozen=True)
class RunData:
    """Rows of one run: ``columns[name][k]`` at ``times[k]``.

    ``stop`` is the name of the stop condition that ended the run (``None`` if none did)
    and ``end_time`` the time the run ended.
    """

    times: np.ndarray
    columns: Mapping[str, np.ndarray]
    parameters: Mapping[str, float] = field(default_factory=dict)
    stop: str | None = None
    end_time: float = float("nan")

    @classmethod
    def from_arrays(
        cls,
        times: np.ndarray,
        states: np.ndarray,
        observed: np.ndarray,
        state_names: Sequence[str],
        observed_names: Sequence[str],
        parameters: Mapping[str, float] | None = None,
        *,
        stop: str | None = None,
        end_time: float | None = None,
        extra: Mapping[str, np.ndarray] | None = None,
    ) -> "RunData":
        """The run of these arrays (``states[k]``, ``observed[k]`` at ``times[k]``); ``extra`` adds columns."""
        times = np.asarray(times, dtype=float)
        columns: dict[str, np.ndarray] = {"t": times}
        columns.update((name, states[:, i]) for i, name in enumerate(state_names))
        columns.update((name, observed[:, i]) for i, name in enumerate(observed_names))
        columns.update(extra or {})
        end = float(times[-1]) if end_time is None and len(times) else end_time
        return cls(times, columns, dict(parameters or {}), stop, float("nan") if end is None else float(end))

    @classmethod
    def from_trajectory(
        cls, run: Any, stop_names: Sequence[str] = (), extra: Mapping[str, np.ndarray] | None = None
    ) -> "RunData":
        """The run of a :class:`~mechc.simulate.Trajectory` (``stop_names``: the model's stop conditions)."""
        return cls.from_arrays(
            run.times, run.states, run.observed, run.state_names, run.observed_names, run.parameters,
            stop=stop_of(run, stop_names), end_time=run.outcome_time, extra=extra,
        )  # fmt: skip

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.columns)


def stop_of(run: Any, stop_names: Sequence[str] = ()) -> str | None:
    """The name of the stop condition that ended ``run``, or ``None`` when none did.

    The run says which in its outcome detail (``stop condition `name```).
    """
    if getattr(run.outcome, "name", "") != "stop_condition":
        return None
    detail = run.outcome_detail or ""
    for name in stop_names:
        if f"`{name}`" in detail:
            return name
    start = detail.find("`")
    end = detail.find("`", start + 1)
    return detail[start + 1 : end] if 0 <= start < end else None
