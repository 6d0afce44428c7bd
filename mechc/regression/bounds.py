"""Bounds a check's value must satisfy, each as the *excess* of a value over its bound.

``excess(value) <= 0`` means the bound holds; a positive excess is by how much it is
broken (in the quantity's unit). A value that is not finite has an infinite excess:
it never satisfies a bound.

    below b          excess = x − b
    above b          excess = b − x
    between lo, hi   excess = max(lo − x, x − hi)
    equals e         excess = |x − e| − (atol + rtol |e|)   (e may vary with t, row by row)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..expr import Expression
from ..summaries.array_evaluate import evaluate_array

EQUALS_RTOL = 1e-9
EQUALS_ATOL = 1e-12
"""Default tolerances of ``equals``: rounding of a tight run (rtol 1e-10 to 1e-12 in the shipped models)."""


def _finite_or_inf(excess: np.ndarray, value: np.ndarray) -> np.ndarray:
    return np.where(np.isfinite(value), excess, np.inf)


@dataclass(frozen=True)
class Below:
    limit: float

    def excess(self, value: np.ndarray, times: np.ndarray, parameters: dict) -> np.ndarray:
        return _finite_or_inf(value - self.limit, value)

    @property
    def text(self) -> str:
        return f"<= {self.limit:.6g}"


@dataclass(frozen=True)
class Above:
    limit: float

    def excess(self, value: np.ndarray, times: np.ndarray, parameters: dict) -> np.ndarray:
        return _finite_or_inf(self.limit - value, value)

    @property
    def text(self) -> str:
        return f">= {self.limit:.6g}"


@dataclass(frozen=True)
class Between:
    low: float
    high: float

    def excess(self, value: np.ndarray, times: np.ndarray, parameters: dict) -> np.ndarray:
        return _finite_or_inf(np.maximum(self.low - value, value - self.high), value)

    @property
    def text(self) -> str:
        return f"in [{self.low:.6g}, {self.high:.6g}]"


@dataclass(frozen=True)
class Equals:
    expected: Expression
    rtol: float = EQUALS_RTOL
    atol: float = EQUALS_ATOL

    def expected_values(self, times: np.ndarray, parameters: dict) -> np.ndarray:
        return np.broadcast_to(evaluate_array(self.expected, {**parameters, "t": times}), np.shape(times))

    def excess(self, value: np.ndarray, times: np.ndarray, parameters: dict) -> np.ndarray:
        expected = self.expected_values(times, parameters)
        with np.errstate(invalid="ignore"):
            excess = np.abs(value - expected) - (self.atol + self.rtol * np.abs(expected))
        return np.where(np.isfinite(value) & np.isfinite(expected), excess, np.inf)

    @property
    def text(self) -> str:
        return f"= {self.expected.text} (rtol {self.rtol:.3g}, atol {self.atol:.3g})"


Bound = Below | Above | Between | Equals
BOUND_KEYS = ("below", "above", "between", "equals")
