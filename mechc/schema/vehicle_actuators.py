"""The actuators of a `vehicle:` section: first-order lags with limits on the command and the rate.

δ̇ = clip((clip(command, limits) − δ) / time_constant, ±rate_limit); each actuator's δ is a state
named after it. Its time constant, limits and rate limit are constants; at the default parameters
the time constant and the rate limit are > 0 and the limits are ordered.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable

from ..errors import Diagnostic
from ..expr import Expression
from .expressions import ExpressionReader
from .mass_properties import _evaluate, numeric_values, parameter_defaults

if TYPE_CHECKING:  # pragma: no cover
    from .vehicle_section import VehicleSection


@dataclass(frozen=True)
class Actuator:
    """δ̇ = clip((clip(command, limits) − δ) / time_constant, ±rate_limit) (``vehicle_spec.ActuatorSpec``)."""

    name: str
    command: Expression
    time_constant: Expression
    limits: tuple[Expression, Expression] | None = None
    rate_limit: Expression | None = None


def read_actuators(reader: ExpressionReader, raw: dict, expression: Callable, visible: set[str],
                   constant: set[str]) -> list[Actuator]:  # fmt: skip
    """The parsed `actuators:` of the section, in file order (``expression`` reads one field with its names)."""
    loc = ("vehicle",)
    source = reader.source
    actuators = []
    for name, spec in raw.items():
        spec = spec if isinstance(spec, dict) else {}
        a_loc = (*loc, "actuators", name)
        command = expression((*a_loc, "command"), spec.get("command"), visible)
        time_constant = expression((*a_loc, "time_constant"), spec.get("time_constant"), constant)
        limits = spec.get("limits")
        bounds = None
        if isinstance(limits, list):
            if len(limits) != 2:
                reader.diagnostics.append(Diagnostic(
                    f"`limits` takes two values [lowest, highest], got {len(limits)}", source.span((*a_loc, "limits")),
                    "write e.g. `limits: [-0.6, 0.6]`",
                ))  # fmt: skip
            else:
                bounds = tuple(expression((*a_loc, "limits", k), c, constant) for k, c in enumerate(limits))
                bounds = bounds if None not in bounds else None
        rate = expression((*a_loc, "rate_limit"), spec.get("rate_limit"), constant)
        if command is not None and time_constant is not None:
            actuators.append(Actuator(str(name), command, time_constant, bounds, rate))
    return actuators


def refuse_impossible_actuators(reader: ExpressionReader, section: VehicleSection, definitions) -> None:
    """An actuator's time constant and rate limit are > 0, its limits ordered, at the default parameters."""
    values = numeric_values(parameter_defaults(reader.source.data), (definitions,))
    for actuator in section.actuators:
        loc = ("vehicle", "actuators", actuator.name)
        for key, value in (("time_constant", actuator.time_constant), ("rate_limit", actuator.rate_limit)):
            number = _evaluate(value, values) if value is not None else None
            if number is not None and not number > 0:
                reader.diagnostics.append(Diagnostic(
                    f"the `{key}` of actuator `{actuator.name}` must be > 0, got {number:g}",
                    reader.source.span((*loc, key)), "a first-order lag needs T > 0 (a rate limit, a positive rate)",
                ))  # fmt: skip
        if actuator.limits is not None:
            low, high = (_evaluate(b, values) for b in actuator.limits)
            if low is not None and high is not None and not low < high:
                reader.diagnostics.append(Diagnostic(
                    f"the `limits` of actuator `{actuator.name}` must be [lowest, highest] with lowest < highest, "
                    f"got [{low:g}, {high:g}]", reader.source.span((*loc, "limits")), "swap them, or widen the range",
                ))  # fmt: skip
