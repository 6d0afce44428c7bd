"""Checks on the constant parts of an expression: number literals and constant powers.

A constant exponent is evaluated in floats over mechc's own tree (no
``eval``) and bounded, so that ``9**9**9`` never reaches symengine, which
would compute the exact integer.  A power whose base is constant too must be
a finite real float: ``(9**64)**64`` and ``(-8)**(1/3)`` are refused.
"""

from __future__ import annotations

import math
from typing import Collection

from . import refusals
from .errors import ExpressionError
from .evaluate import evaluate_node
from .limits import MAX_EXPONENT, MAX_NUMBER_LENGTH
from .tree import Binary, Name, Node, Number, walk

_CONSTANT_VALUES = {"pi": math.pi, "e": math.e}
_FAILURES = (
    (OverflowError, "it is too large for a float"),
    (ZeroDivisionError, "it divides by zero"),
    (ValueError, "it is not a real number"),
)


def read_number(value: object, source: str, *, offset: int, length: int) -> Number:
    """The node of a literal ``value`` spelled ``source``; refuses non-numbers and non-finite."""
    refusal = refusals.LITERALS.get(type(value))
    if refusal is not None:
        raise ExpressionError(refusal[0].replace("{source}", source), offset, length, refusal[1])
    assert isinstance(value, (int, float))  # ast.parse makes no other constants
    if len(source) > MAX_NUMBER_LENGTH:
        raise ExpressionError(
            f"the number is longer than {MAX_NUMBER_LENGTH} characters",
            offset,
            length,
            "a float holds 17 significant digits",
        )
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise ExpressionError(
            f"the number `{source}` is not a finite float", offset, length, "floats reach about 1.8e308"
        )
    # The exact spelling: decimal digits for ints (also from 0x1f), the source for floats.
    exact = str(value) if isinstance(value, int) else source.replace("_", "")
    return Number(number, exact, offset=offset, length=length)


def check_power(power: Binary, text: str, variables: Collection[str]) -> None:
    """Refuse ``power`` if its exponent is a constant beyond ``MAX_EXPONENT`` or not finite.

    ``variables`` are the names that are not constants (declared names and ``t``).
    """
    if not _is_constant(power.right, variables):
        return
    exponent = _constant_value(power.right, "the exponent", text)
    if abs(exponent) > MAX_EXPONENT:
        raise ExpressionError(
            f"the exponent `{_source(power.right, text)}` is {_shown(exponent)}; "
            f"a constant exponent must lie within ±{MAX_EXPONENT}",
            power.right.offset,
            power.right.length,
            "large constant powers make exact arithmetic explode; use `exp(...)` or rescale",
        )
    if _is_constant(power.left, variables):
        _constant_value(power, "the constant", text)


def _is_constant(node: Node, variables: Collection[str]) -> bool:
    return not any(isinstance(n, Name) and n.id in variables for n in walk(node))


def _constant_value(node: Node, what: str, text: str) -> float:
    try:
        value = evaluate_node(node, _CONSTANT_VALUES.__getitem__)
    except (OverflowError, ZeroDivisionError, ValueError) as error:
        reason = next(reason for kind, reason in _FAILURES if isinstance(error, kind))
        message = f"{what} `{_source(node, text)}` cannot be used: {reason}"
        raise ExpressionError(message, node.offset, node.length) from None
    if not math.isfinite(value):
        message = f"{what} `{_source(node, text)}` is not a finite number"
        raise ExpressionError(message, node.offset, node.length)
    return float(value)


def _shown(value: float) -> str:
    return str(int(value)) if value.is_integer() and abs(value) < 1e18 else f"{value:.6g}"


def _source(node: Node, text: str, limit: int = 40) -> str:
    source = text[node.offset : node.offset + node.length]
    return source if len(source) <= limit else source[: limit - 3] + "..."
