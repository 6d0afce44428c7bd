"""The float value of a constant symengine expression, or a located refusal of a non-finite one.

Every value symengine can produce either prints as a finite float or is refused
with a :class:`~mechc.errors.ModelError` ("while generating code: ..."): NaN,
±∞, complex infinity ``zoo`` and complex numbers (``I``) have no place in the
equations of a real mechanical system, and a kernel that computes them at every
step is a broken model, not a result. Validation refuses every constant source
of them in the model text; what reaches the printer comes from simplification
(``1/(x - x)`` is ``zoo``) or differentiation.
"""

from __future__ import annotations

import math
from fractions import Fraction

import symengine as se

from ..errors import Diagnostic, ModelError

_HINT = (
    "validation refuses constants like this in the model text, so it comes from simplification "
    "or differentiation: look for a division by an expression that cancels, such as `1/(x - x)`, "
    "or a power or root of a quantity that is negative or zero"
)
_SPECIAL_VALUES = {
    "NaN": "an undefined value (NaN, e.g. 0/0 or 0*oo)",
    "Infinity": "an infinite value (oo)",
    "NegativeInfinity": "an infinite value (-oo)",
    "ComplexInfinity": "complex infinity (zoo), the value of a division by zero such as 1/(x - x)",
}


def _refuse(what: str) -> ModelError:
    return ModelError(Diagnostic(f"while generating code: the equations contain {what}", None, _HINT))


def real_constant(expr) -> float:
    """The float value of a constant symengine expression; ModelError if it is not a finite real."""
    kind = type(expr).__name__
    if kind in _SPECIAL_VALUES:
        raise _refuse(_SPECIAL_VALUES[kind])
    for special in (se.zoo, se.nan, se.oo, -se.oo):
        if expr.has(special):
            raise _refuse(f"{_SPECIAL_VALUES[type(special).__name__]} in `{_shown(expr)}`")
    if expr.is_Rational:  # exactly, correctly rounded: symengine divides rounded numerator and denominator
        numerator, denominator = expr.get_num_den()
        try:
            return float(Fraction(int(numerator), int(denominator)))
        except OverflowError:
            raise _refuse(f"a constant beyond the float range (`{_shown(expr)}`)") from None
    for evaluate in (float, lambda e: float(e.n(113))):  # doubles (correctly rounded), then MPFR where
        try:  # a huge rational part overflows doubles: (64 + 49/10**325)*pi is NaN in doubles
            real = evaluate(expr)
        except (RuntimeError, TypeError, ValueError, OverflowError):
            real = math.nan
        if math.isfinite(real):
            return real
    try:  # NaN from float() may be a complex value (acos(2)): tell them apart
        value = complex(expr)
    except (RuntimeError, TypeError, ValueError, OverflowError):
        raise _refuse(f"a constant that has no float value (`{_shown(expr)}`)") from None
    if math.isnan(value.real) or math.isnan(value.imag):
        raise _refuse(f"{_SPECIAL_VALUES['NaN']} (`{_shown(expr)}`)")
    if value.imag != 0.0:
        raise _refuse(f"a complex number (`{_shown(expr)}`), e.g. the root or logarithm of a negative constant")
    if not math.isfinite(value.real):
        raise _refuse(f"a constant beyond the float range (`{_shown(expr)}`)")
    return value.real


def _shown(expr, limit: int = 60) -> str:
    text = str(expr) if se.count_ops(expr) < 40 else f"{type(expr).__name__}(...)"
    return text if len(text) <= limit else text[: limit - 3] + "..."
