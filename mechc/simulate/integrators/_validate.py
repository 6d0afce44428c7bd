"""Construction-time checks shared by the integrators: the rule, the value, the fix."""

from __future__ import annotations

import math

from ...errors import SimulationError


def require_positive(owner: str, name: str, value: float | None, *, example: str, optional: bool = False) -> None:
    """``value`` must be a positive finite number (or None when ``optional``)."""
    if value is None and optional:
        return
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        allowed = "a positive finite number or None" if optional else "a positive finite number"
        raise SimulationError(f"{owner}({name}=...) must be {allowed}; got {name}={value!r}. Use e.g. {owner}({name}={example}).")


def require_range(owner: str, name: str, value: float, *, low: float, high: float, rule: str, example: str) -> None:
    """``low <= value <= high`` for a finite ``value``; ``rule`` says it in words."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not (low <= value <= high):
        raise SimulationError(f"{owner}({name}=...) must be {rule}; got {name}={value!r}. Use e.g. {owner}({name}={example}).")
