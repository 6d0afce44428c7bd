"""Expressions, vectors and axes of the rigid-body sections, read under the kinematic rule.

Positions, joint coordinates and mass properties depend on `t` and the coordinates only, never
on a rate (T must be quadratic in the rates); shape dimensions are of parameters only (they are
drawn); vectors have three components; a joint axis is constant and not zero at the default
parameters.
"""

from __future__ import annotations

import math

from ..errors import Diagnostic
from .expressions import ExpressionReader, is_expression_value
from .initial_values import default_parameter_values, evaluated
from .mechanism import Axis


class KinematicReader:
    """The expression reader of the rigid-body sections, with the names each kind of field may use."""

    def __init__(self, reader: ExpressionReader, signals: set[str], rate_carriers: set[str], parameters: set[str]):
        self.reader, self.signals, self.rates, self.parameters = reader, signals, rate_carriers, parameters
        self.diagnostics = reader.diagnostics
        self.source = reader.source
        self.defaults = default_parameter_values(reader.source.data)

    def problem(self, loc: tuple, message: str, hint: str | None = None, *, key: bool = False) -> None:
        span = self.source.key_span(loc) if key else self.source.span(self.source.deepest(loc))
        self.diagnostics.append(Diagnostic(message, span, hint))

    def expression(self, loc: tuple, value, *, kinematic: bool = True, constant: bool = False):
        visible = self.parameters if constant else self.signals
        expression = self.reader.read(loc, value, visible)
        if expression is None:
            return None
        if kinematic and not constant:
            what = "/".join(str(part) for part in loc[2:]) or loc[-1]
            refused = self.reader.refuse_names(
                loc, expression, self.rates, f"`{what}` of `{loc[1]}` depends on the rate `{{name}}`",
                "positions, joint coordinates and mass properties depend on `t` and the coordinates only; "
                "rates belong in `loads` or `forces`",
            )  # fmt: skip
            if refused:
                return None
        return expression

    def vector(self, loc: tuple, value, *, kinematic: bool = True, constant: bool = False):
        if value is None:
            return None
        if not isinstance(value, list):
            return None  # pydantic reports it
        if len(value) != 3:
            self.problem(loc, f"`{loc[-1]}` needs 3 components [x, y, z], got {len(value)}",
                         "write a list of three expressions, e.g. `[0, 0, l]`")  # fmt: skip
            return None
        parts = tuple(self.expression(loc + (k,), v, kinematic=kinematic, constant=constant) for k, v in enumerate(value))
        return None if any(p is None for p in parts) else parts

    def axis(self, loc: tuple, value) -> Axis | None:
        """Three numbers or constant expressions of the parameters; not zero at the default parameters.

        Numbers stay floats (an exact axis for derivation); expressions stay symbolic, so
        ``--set`` of a parameter they use turns the axis without recompiling.
        """
        if not isinstance(value, list) or not all(is_expression_value(c) for c in value):
            return None  # pydantic reports the type
        if len(value) != 3:
            self.problem(loc, f"`axis` needs 3 components [x, y, z], got {len(value)}", "e.g. `axis: [0, 0, 1]`")
            return None
        components: list = []
        for k, c in enumerate(value):
            if isinstance(c, (int, float)):
                components.append(float(c))
                continue
            expression = self.reader.read(loc + (k,), c, self.signals | self.parameters)
            if expression is None or self.reader.refuse_names(
                loc + (k,), expression, set(expression.names) - self.parameters,
                "`axis` may use only parameters and the constants `pi` and `e`, not `{name}`",
                "a joint axis is fixed in its frame: the motion belongs in the joint coordinate",
            ):  # fmt: skip
                return None
            components.append(expression)
        numbers = []
        for k, c in enumerate(components):
            if isinstance(c, float):
                numbers.append(c)
                continue
            if not set(c.names) <= self.defaults.keys():
                return None  # a parameter without a valid default: pydantic reports it
            try:
                numbers.append(evaluated(c, self.defaults))
            except ValueError as error:
                self.problem(loc + (k,), f"component {k + 1} of `axis`, `{c.text}`, is not a finite number at the "
                             f"default parameters: {error}", "give a finite direction, e.g. `axis: [0, 0, 1]`")  # fmt: skip
                return None
        if math.hypot(*numbers) == 0:
            at = " at the default parameters" if len(numbers) != sum(isinstance(c, float) for c in components) else ""
            self.problem(loc, f"`axis` is the zero vector{at}", "give a direction, e.g. `axis: [0, 0, 1]`")
            return None
        return tuple(components)  # type: ignore[return-value]
