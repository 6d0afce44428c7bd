"""``--set name=value`` assignments: parameters, initial coordinates (``q``) and rates (``q_dot``)."""

from __future__ import annotations

import difflib
import math

from ..errors import SimulationError


def parse_assignments(texts: list[str]) -> dict[str, float]:
    """``["m=2", "theta=0.1"]`` -> ``{"m": 2.0, "theta": 0.1}``, refusing malformed or non-finite values."""
    values: dict[str, float] = {}
    for text in texts:
        name, sep, value = text.partition("=")
        name = name.strip()
        if not sep or not name:
            raise SimulationError(f"--set expects name=value; got `{text}`. Example: --set m=2.5")
        try:
            number = float(value)
        except ValueError:
            number = math.nan
        if not math.isfinite(number):
            raise SimulationError(f"--set {name}: `{value.strip()}` is not a finite number. Example: --set {name}=1.0")
        values[name] = number
    return values


def split_overrides(compiled, values: dict[str, float]) -> tuple[dict[str, float], dict[str, float]]:
    """Separate parameter overrides from initial-state overrides, with did-you-mean for unknown names."""
    from ..simulate.legendre_initial_state import legendre_rate_names

    parameters, state = {}, {}
    rates = legendre_rate_names(compiled)  # (q, p) models from a Lagrangian: q̇0 sets p0
    if "qw" in compiled.state_names:  # a quaternion vehicle: its initial attitude by ZYX angles
        rates = rates + ("phi", "theta", "psi")
    known = tuple(compiled.parameter_names) + tuple(compiled.state_names) + rates
    for name, value in values.items():
        if name in compiled.parameter_names:
            parameters[name] = value
        elif name in compiled.state_names or name in rates:
            state[name] = value
        else:
            close = difflib.get_close_matches(name, list(known), n=1)
            hint = f" Did you mean `{close[0]}`?" if close else ""
            raise SimulationError(
                f"--set {name}: no parameter, coordinate or rate is called `{name}`.{hint} "
                f"Known names: {', '.join(known)}."
            )
    return parameters, state
