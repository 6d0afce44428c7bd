"""Exact rational arithmetic on literals, as symengine folds it, for the exact values of the finiteness pass.

symengine folds every part of an expression with no free names exactly while it builds it:
``0.1`` is 1/10, so ``1/(1 - 0.9999999999999999)`` is 10**16, not a division by zero, and
``1e300*1e300`` is an integer beyond the float range. Sums, differences, products, quotients
and integer powers of Fractions stay exact (a division by an exact zero is refused); a
rational power keeps a root, real only for a base ≥ 0, and is followed as a float from there.
Exact numbers are bounded at ``LARGEST_EXACT_BITS``: ``10**10**10`` is refused before it is computed.

symengine also gathers the numbers of a run of ``+ -`` (or ``* /``) into one coefficient
even where the run varies (``theta*1e300*1e300`` is ``1e600*theta``): ``gathered`` follows
that coefficient, by the families and identities ``FAMILY`` and ``IDENTITY``.
"""

from __future__ import annotations

from decimal import Decimal, localcontext
from fractions import Fraction

from .constant_value import APPROXIMATE, EXACT, Problem, Refused, Value
from .error_bounds import ULP, checked_float

LARGEST_EXACT_BITS = 20_000  # far beyond floats (1e308 is 1024 bits); bounds exact arithmetic


def exact_binary(node, op, a: Value, b: Value, division: str) -> Value:
    """``a op b`` of two exact values; ``division`` is the reason given for ``a / 0``."""
    x, y = a.number, b.number
    if op in ("+", "-", "*"):
        result = x + y if op == "+" else x - y if op == "-" else x * y
    elif op == "/":
        if y == 0:
            raise Refused(Problem(node, division))
        result = x / y
    elif y.denominator == 1:  # an integer power, exact as in symengine
        if x == 0 and y < 0:
            raise Refused(Problem(node, "raises zero to a negative power (a division by zero)"))
        bits = abs(int(y)) * max(x.numerator.bit_length(), x.denominator.bit_length())
        if bits > LARGEST_EXACT_BITS:
            raise Refused(Problem(node, "is far beyond the float range (±1.8e308)"))
        result = x ** int(y)
    else:  # a rational power: symengine keeps a root, which is real only for x >= 0
        if x < 0:
            raise Refused(Problem(node, "is not a real number (a root of a negative number)"))
        if x == 0 and y < 0:
            raise Refused(Problem(node, "raises zero to a negative power (a division by zero)"))
        value = checked_float(lambda: float(x) ** float(y))
        if value is None:
            raise Refused(Problem(node, "is beyond the float range (±1.8e308)"))
        return Value(APPROXIMATE, value, abs(value) * 2 * ULP)
    if max(result.numerator.bit_length(), result.denominator.bit_length()) > LARGEST_EXACT_BITS:
        raise Refused(Problem(node, "is far beyond the float range (±1.8e308)"))
    return Value(EXACT, result)


def magnitude(number: Fraction) -> str:
    """``2e+600`` for a Fraction too large for a float."""
    with localcontext() as context:
        context.prec = 3
        return f"{Decimal(number.numerator) / Decimal(number.denominator):.1e}"


FAMILY = {"+": "sum", "-": "sum", "*": "product", "/": "product", "**": None}
IDENTITY = {"sum": Fraction(0), "product": Fraction(1)}


def gathered(op: str, coefficient: Fraction, number: Fraction) -> Fraction | None:
    """The coefficient after one more exact operand; None once it stops being a sensible number."""
    if op == "+":
        result = coefficient + number
    elif op == "-":
        result = coefficient - number
    elif op == "*":
        result = coefficient * number
    elif number != 0:
        result = coefficient / number
    else:
        return None  # a division by zero: refused on its own
    if max(result.numerator.bit_length(), result.denominator.bit_length()) > LARGEST_EXACT_BITS:
        return None
    return result
