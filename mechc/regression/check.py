"""A check: a summary of the run and the bound it must satisfy, and the result of one.

A check without a reduction holds at every row; its reported value is the one at the
row where the bound is broken most (or, when it holds, comes closest to breaking).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..summaries import RunData, Summary
from .bounds import Bound, Equals


@dataclass(frozen=True)
class CheckResult:
    """What one check found: plain data (it crosses process boundaries and goes into reports)."""

    name: str
    passed: bool
    message: str  # one line: the value, the bound and where
    value: float = float("nan")
    bound: str = ""
    time: float | None = None  # the row a check at every row reports
    file: str = ""
    line: int = 0
    kind: str = "bound"  # bound, outcome, default, golden
    details: tuple[str, ...] = field(default=())


@dataclass(frozen=True)
class Check:
    summary: Summary
    bound: Bound
    line: int = 0
    description: str = ""

    @property
    def name(self) -> str:
        return self.summary.name

    def evaluate(self, run: RunData, file: str = "") -> CheckResult:
        value = self.summary.evaluate(run)
        label, parameters = self.summary.label, dict(run.parameters)
        if self.summary.every_row:
            values = np.asarray(value, dtype=float)
            if len(values) == 0:
                return CheckResult(self.name, False, f"{label}: the run has no rows", file=file, line=self.line)
            excess = self.bound.excess(values, run.times, parameters)
            worst = int(np.argmax(excess))
            passed = bool(excess[worst] <= 0)
            if passed and isinstance(self.bound, Equals):  # show the row furthest from the closed form
                expected = self.bound.expected_values(run.times, parameters)
                worst = int(np.argmax(np.abs(values - expected)))
            at, measured = float(run.times[worst]), float(values[worst])
            shown = f"{label} = {measured:.6g} at t = {at:.6g}"
            if isinstance(self.bound, Equals):
                expected = float(self.bound.expected_values(run.times[worst : worst + 1], parameters)[0])
                shown += f" (expected {expected:.6g}, off by {abs(measured - expected):.3g})"
            word = "the row furthest from the bound" if not isinstance(self.bound, Equals) else "the largest error"
            word = word if passed else "breaks the bound"
            return CheckResult(self.name, passed, f"{shown} ({word}); bound {self.bound.text} at every row",
                               measured, self.bound.text, at, file, self.line)  # fmt: skip
        measured = float(value)
        times = np.array([run.end_time if np.isfinite(run.end_time) else 0.0])
        passed = bool(self.bound.excess(np.array([measured]), times, parameters)[0] <= 0)
        shown = f"{label} = {measured:.6g}"
        if isinstance(self.bound, Equals):
            expected = float(self.bound.expected_values(times, parameters)[0])
            shown += f" (expected {expected:.6g}, off by {abs(measured - expected):.3g})"
        return CheckResult(self.name, passed, f"{shown}; bound {self.bound.text}", measured, self.bound.text,
                           None, file, self.line)  # fmt: skip
