"""The outcome a run must end with: ``finished`` (the default) or a named stop condition.

``checks.outcome: {stop: name, between: [t0, t1]}`` asks for the run to end at stop
condition ``name`` at a time t0 <= t <= t1. A run that ends any other way (another stop,
max steps, a blow-up, the end time when a stop was expected) fails this check.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..summaries import RunData
from .check import CheckResult

OUTCOME_CHECK = "outcome"


@dataclass(frozen=True)
class ExpectedOutcome:
    stop: str | None = None  # None: the run must reach its end time
    window: tuple[float, float] | None = None
    line: int = 0

    @property
    def text(self) -> str:
        if self.stop is None:
            return "finished"
        window = f" in [{self.window[0]:.6g}, {self.window[1]:.6g}]" if self.window else ""
        return f"stop `{self.stop}`{window}"

    def evaluate(self, run: RunData, outcome_name: str, message: str, file: str = "") -> CheckResult:
        """``outcome_name``: the run's ``Outcome`` member name; ``message``: its one-line message."""
        if self.stop is None:
            passed = outcome_name == "finished"
        else:
            passed = outcome_name == "stop_condition" and run.stop == self.stop
            if passed and self.window is not None:
                passed = self.window[0] <= run.end_time <= self.window[1]
        return CheckResult(OUTCOME_CHECK, passed, f"{message}; expected {self.text}", run.end_time, self.text,
                           run.end_time, file, self.line, kind="outcome")  # fmt: skip
