"""The names the expression language knows without a declaration.

One table shared by the parser (arity checks, did-you-mean), the float
evaluator and the symengine builder, so that the three cannot disagree about
which functions exist.
"""

from __future__ import annotations

from dataclasses import dataclass

TIME = "t"
"""The independent variable; a symbol like a declared name."""

CONSTANTS = ("pi", "e")
"""Mathematical constants; a declared name of the same spelling shadows them."""


@dataclass(frozen=True)
class Arity:
    """How many arguments a function takes: ``minimum`` up to ``maximum`` (None: any)."""

    minimum: int
    maximum: int | None

    def accepts(self, count: int) -> bool:
        return count >= self.minimum and (self.maximum is None or count <= self.maximum)

    def describe(self) -> str:
        if self.maximum is None:
            return f"at least {self.minimum} arguments"
        return f"{self.minimum} argument" + ("" if self.minimum == 1 else "s")


_ONE = Arity(1, 1)

FUNCTIONS: dict[str, Arity] = {
    "sin": _ONE,
    "cos": _ONE,
    "tan": _ONE,
    "asin": _ONE,
    "acos": _ONE,
    "atan": _ONE,
    "atan2": Arity(2, 2),
    "sinh": _ONE,
    "cosh": _ONE,
    "tanh": _ONE,
    "exp": _ONE,
    "log": _ONE,
    "sqrt": _ONE,
    "abs": _ONE,
    "sign": _ONE,
    "min": Arity(2, None),
    "max": Arity(2, None),
    "where": Arity(3, 3),
}
"""Every callable function and its arity; ``where(condition, a, b)`` is the only
one whose first argument is a condition."""

CONDITIONAL = "where"
