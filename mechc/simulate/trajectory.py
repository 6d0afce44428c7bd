"""The result of a simulation: times, states and observed quantities, with names."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .outcome import Outcome


@dataclass(frozen=True)
class Trajectory:
    """Rows at the output times (plus, when a run ends early, the row where it ended).

    ``states[k]`` is the state ``x = [q, q_dot]`` at ``times[k]``; ``observed[k]`` holds
    the observed quantities (energies, power balance, inputs, outputs) at that row.
    """

    model_name: str
    times: np.ndarray
    states: np.ndarray
    observed: np.ndarray
    state_names: tuple[str, ...]
    observed_names: tuple[str, ...]
    parameters: dict[str, float]
    integrator: Any
    outcome: Outcome
    outcome_time: float
    outcome_detail: str = ""
    steps: int = 0
    rejected_steps: int = 0
    wall_time: float = 0.0
    units: dict[str, str] = field(default_factory=dict)
    source_text: str = ""
    mechc_version: str = ""
    notes: tuple[str, ...] = ()  # what mechc changed before the run (e.g. a projected initial state)

    @property
    def names(self) -> tuple[str, ...]:
        """Column names of :meth:`table`: ``t``, then the state, then the observed quantities."""
        return ("t",) + self.state_names + self.observed_names

    def column(self, name: str) -> np.ndarray:
        """One column by name (``t``, a coordinate, ``<q>_dot``, ``T``, ``V``, ``E``, an output ...)."""
        if name == "t":
            return self.times
        if name in self.state_names:
            return self.states[:, self.state_names.index(name)]
        if name in self.observed_names:
            return self.observed[:, self.observed_names.index(name)]
        known = ", ".join(self.names)
        raise KeyError(f"no column `{name}`; the columns are: {known}")

    def table(self) -> np.ndarray:
        """All columns side by side, shape ``(rows, len(names))``."""
        return np.column_stack([self.times, self.states, self.observed])

    @property
    def message(self) -> str:
        """The outcome as one line for the user."""
        detail = f"; {self.outcome_detail}" if self.outcome_detail else ""
        return f"{self.outcome.value} [t = {self.outcome_time:.6g}{detail}]"
