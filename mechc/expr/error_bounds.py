"""Float arithmetic with a bound on the absolute error, for the approximate values of the finiteness pass.

Once ``pi``, ``e`` or a function enters, a constant is followed as a float x with a
bound ε on |x − exact|: sums add the bounds, a product x·y has |x| ε_y + |y| ε_x + ε_x ε_y,
a quotient (ε_x + |x/y| ε_y)/(|y| − ε_y), a function |f′| times the argument's bound, and
each result adds its own rounding (one ulp, 2⁻⁵³ relative; a few for ``math`` functions).

A value whose error bound covers zero may be exactly zero for symengine (``cos(pi/2)`` is 0
exactly), so dividing by it, taking its logarithm or ``tan`` at ``pi/2`` is refused.
"""

from __future__ import annotations

import math
import operator
from typing import Callable

from .constant_value import APPROXIMATE, Problem, Refused, Value
from .evaluate import FLOAT_FUNCTIONS
from .tree import Call

ULP = 2.0**-53
FUNCTION_ERROR = 4 * ULP  # math.sin etc. are within an ulp or two; this bounds their rounding


def approximate_binary(node, op, a: Value, b: Value, division: str, integer_exponent: bool) -> Value:
    """``a op b`` within its error bound; ``division`` is the reason given when ``b`` may be zero in ``a / b``."""
    x, ex, y, ey = a.as_float, a.error, b.as_float, b.error
    if op in ("+", "-"):
        value = x + y if op == "+" else x - y
        error = ex + ey
    elif op == "*":
        value, error = x * y, abs(x) * ey + abs(y) * ex + ex * ey
    elif op == "/":
        if abs(y) <= ey:
            raise Refused(Problem(node, division))
        value = x / y
        error = (ex + abs(value) * ey) / (abs(y) - ey)
    else:
        value, error = approximate_power(node, a, b, integer_exponent)
    if not math.isfinite(value):
        raise Refused(Problem(node, "is beyond the float range (±1.8e308)"))
    return Value(APPROXIMATE, value, error + abs(value) * ULP)


def approximate_power(node, a: Value, b: Value, integer_exponent: bool) -> tuple[float, float]:
    """``a ** b`` and its error bound (a real power: refused for a negative base and a fractional exponent)."""
    x, ex, y, ey = a.as_float, a.error, b.as_float, b.error
    may_be_zero = abs(x) <= ex
    if x < -ex and not integer_exponent:
        raise Refused(Problem(node, "is not a real number (a negative number to a fractional power)"))
    if may_be_zero and y < 0:
        raise Refused(Problem(node, "raises zero to a negative power (a division by zero)"))
    base = x if integer_exponent or not may_be_zero else max(x, 0.0)  # symengine's zero, not -1e-17
    value = checked_float(lambda: math.pow(base, y))
    if value is None:
        raise Refused(Problem(node, "is beyond the float range (±1.8e308)"))
    if may_be_zero:
        return value, (abs(x) + ex) ** max(y - ey, 0.0) if y - ey > 0 else math.inf
    relative = abs(y) * ex / (abs(x) - ex) + abs(math.log(abs(x))) * ey
    return value, abs(value) * math.expm1(min(relative, 700.0))


def _approximate_function(name: str) -> Callable[..., Value]:
    function = FLOAT_FUNCTIONS[name]

    def evaluate(node: Call, *args: Value) -> Value:
        refusal = domain_problem(name, args)
        if refusal is not None:
            raise Refused(Problem(node, refusal))
        value = checked_float(lambda: function(*(a.as_float for a in args)))
        if value is None:
            raise Refused(Problem(node, "is beyond the float range (±1.8e308)"))
        return Value(APPROXIMATE, value, _propagated_error(name, value, args))

    return evaluate


def domain_problem(name: str, args: tuple[Value, ...]) -> str | None:
    """Why symengine would give a non-real or infinite value, given the error bounds; else None."""
    x, error = args[0].as_float, args[0].error
    if name == "log":
        if abs(x) <= error:
            return "is the logarithm of zero"
        if x < 0:
            return "is not a real number (the logarithm of a negative number)"
    elif name == "sqrt" and x < -error:
        return "is not a real number (the square root of a negative number)"
    elif name in ("asin", "acos") and abs(x) > 1.0 + error:
        return f"is not a real number (`{name}` is defined on [-1, 1])"
    elif name == "tan" and abs(math.cos(x)) <= error + FUNCTION_ERROR:
        return "is at a pole of `tan` (its cosine is zero)"
    elif name == "atan2":
        y_value, y_error, x_value, x_error = args[0].as_float, args[0].error, args[1].as_float, args[1].error
        if abs(y_value) <= y_error and abs(x_value) <= x_error:
            return "is undefined (`atan2(0, 0)`)"
    return None


def _propagated_error(name: str, value: float, args: tuple[Value, ...]) -> float:
    """A bound on the absolute error of ``name(args)``: |f'| times the argument's error, plus rounding."""
    x, error = args[0].as_float, args[0].error
    rounding = FUNCTION_ERROR * max(1.0, abs(value))
    if name in ("sin", "cos", "atan", "tanh", "abs"):
        return error + rounding
    if name in ("exp", "sinh", "cosh"):  # |f'| <= cosh(x) <= e^|x|, finite since f(x) is
        slope = abs(value) if name == "exp" else math.cosh(x)
        return slope * math.expm1(min(error, 700.0)) * 2 + rounding
    if name == "tan":
        return error * (1.0 + value * value) * 2 + rounding
    if name == "log":
        return error / max(abs(x) - error, 1e-300) + rounding
    if name == "sqrt":
        return (math.sqrt(error) if abs(x) <= 4 * error else error / math.sqrt(abs(x))) + rounding
    if name in ("asin", "acos"):
        margin = 1.0 - min(abs(x) + error, 1.0)
        return (error / math.sqrt(margin * (2.0 - margin)) if margin > 0 else math.sqrt(2 * error) * 2) + rounding
    if name == "atan2":
        y_error, x_error = args[0].error, args[1].error
        radius = math.hypot(args[0].as_float, args[1].as_float) - y_error - x_error
        return ((y_error + x_error) / radius if radius > 0 else math.pi) + rounding
    if name == "sign":
        return 0.0 if abs(x) > error else 1.0
    if name in ("min", "max"):
        return max(a.error for a in args) + rounding
    raise AssertionError(f"no error rule for {name}")  # pragma: no cover - every function has one


# function name -> evaluate(node, *args): the approximate value of a call on approximate constants
APPROXIMATE_FUNCTIONS = {name: _approximate_function(name) for name in FLOAT_FUNCTIONS}


def _float_power(x: float, y: float) -> float:
    if x == 0.0 and y < 0:
        raise ZeroDivisionError
    return math.pow(x, y)


# the binary operators on plain floats, for parts evaluated at the default parameter values
FLOAT_BINARY: dict[str, Callable[[float, float], float]] = {
    "+": operator.add,
    "-": operator.sub,
    "*": operator.mul,
    "/": operator.truediv,
    "**": _float_power,
}


def checked_float(compute: Callable[[], float]) -> float | None:
    """The float ``compute()`` returns, or None where it overflows; domain errors are checked before."""
    try:
        value = compute()
    except (OverflowError, ValueError, ZeroDivisionError):
        return None
    return value if math.isfinite(value) else None
