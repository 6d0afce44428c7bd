"""Print symengine expressions as Python source, for scalars (numba) or arrays (numpy).

The printer knows only the symbol names it is given (state, parameter and
common-subexpression names chosen by mechc, never user text). The scalar dialect
emits ``math`` functions and conditional expressions, which numba compiles to
machine code; the array dialect emits numpy ufuncs and ``np.where``, evaluating
one expression over every stored row of a trajectory at once.
"""

from __future__ import annotations

_MATH_FUNCTIONS = {
    "sin": "math.sin",
    "cos": "math.cos",
    "tan": "math.tan",
    "asin": "math.asin",
    "acos": "math.acos",
    "atan": "math.atan",
    "sinh": "math.sinh",
    "cosh": "math.cosh",
    "tanh": "math.tanh",
    "log": "math.log",
    "atan2": "math.atan2",
    "Abs": "abs",
    "sign": "_sign",
    "Max": "max",
    "Min": "min",
}
_ARRAY_FUNCTIONS = {
    **{name: f"np.{name}" for name in ("sin", "cos", "tan", "sinh", "cosh", "tanh", "log")},
    "asin": "np.arcsin",
    "acos": "np.arccos",
    "atan": "np.arctan",
    "atan2": "np.arctan2",
    "Abs": "np.abs",
    "sign": "np.sign",
    "Max": "np.maximum",
    "Min": "np.minimum",
}
_RELATIONS = {"StrictLessThan": "<", "LessThan": "<=", "Equality": "==", "Unequality": "!="}
_LARGEST_UNROLLED_POWER = 4


class PythonPrinter:
    """Turns one expression at a time into source, with ``names`` for its free symbols."""

    def __init__(self, names: dict, *, arrays: bool = False):
        self.names = names
        self.arrays = arrays
        self.functions = _ARRAY_FUNCTIONS if arrays else _MATH_FUNCTIONS
        self.module = "np" if arrays else "math"

    def __call__(self, expr) -> str:
        return self._print(expr)

    def _print(self, expr) -> str:
        kind = type(expr).__name__
        if kind in ("Symbol", "Dummy"):
            return self.names[expr]
        if kind == "BooleanTrue":
            return "True"
        if kind == "BooleanFalse":
            return "False"
        if kind in _RELATIONS:
            left, right = expr.args
            return f"({self._print(left)} {_RELATIONS[kind]} {self._print(right)})"
        if kind in ("And", "Or"):
            if self.arrays:
                joiner = " & " if kind == "And" else " | "
            else:
                joiner = " and " if kind == "And" else " or "
            return "(" + joiner.join(self._print(a) for a in expr.args) + ")"
        if kind == "Not":
            operand = self._print(expr.args[0])
            return f"np.logical_not({operand})" if self.arrays else f"(not {operand})"
        if kind == "Piecewise":
            return self._piecewise(expr.args)
        if not expr.free_symbols:
            return repr(float(expr))
        if kind == "Add":
            return self._add(expr)
        if kind == "Mul":
            return self._mul(expr)
        if kind == "Pow":
            return self._pow(*expr.args)
        if kind in self.functions:
            return f"{self.functions[kind]}({', '.join(self._print(a) for a in expr.args)})"
        raise NotImplementedError(f"cannot generate code for {kind}: {expr}")

    def _piecewise(self, args) -> str:
        text = f"{self.module}.nan"  # no branch applies: symengine leaves such a Piecewise undefined too
        for value, condition in reversed(list(zip(args[0::2], args[1::2]))):
            if type(condition).__name__ == "BooleanTrue":
                text = self._print(value)
            elif self.arrays:
                text = f"np.where({self._print(condition)}, {self._print(value)}, {text})"
            else:
                text = f"({self._print(value)} if {self._print(condition)} else {text})"
        return text

    def _add(self, expr) -> str:
        text = ""
        for term in expr.args:
            coefficient, rest = _split_sign(term)
            piece = self._print(rest)
            if not text:
                text = f"-{piece}" if coefficient < 0 else piece
            else:
                text += f" - {piece}" if coefficient < 0 else f" + {piece}"
        return f"({text})"

    def _mul(self, expr) -> str:
        numerator, denominator = [], []
        for factor in expr.args:
            if type(factor).__name__ == "Pow" and _is_negative_number(factor.args[1]):
                base, exponent = factor.args
                denominator.append(self._pow(base, -exponent))
            else:
                numerator.append(self._print(factor))
        top = "*".join(numerator) if numerator else "1.0"
        if not denominator:
            return f"({top})"
        bottom = "*".join(denominator)
        return f"({top}/({bottom}))"

    def _pow(self, base, exponent) -> str:
        if type(base).__name__ == "Exp1":
            return f"{self.module}.exp({self._print(exponent)})"
        if not exponent.free_symbols:
            value = float(exponent)
            if value == 0.5:
                return f"{self.module}.sqrt({self._print(base)})"
            if value == -0.5:
                return f"(1.0/{self.module}.sqrt({self._print(base)}))"
            if value.is_integer() and abs(value) <= _LARGEST_UNROLLED_POWER:
                power = "*".join([self._print(base)] * int(abs(value)))
                return f"({power})" if value > 0 else f"(1.0/({power}))"
            return f"({self._print(base)}**{value!r})"
        return f"({self._print(base)}**{self._print(exponent)})"


def _is_negative_number(expr) -> bool:
    return not expr.free_symbols and type(expr).__name__ not in ("Pi", "Exp1") and float(expr) < 0


def _split_sign(term):
    """(-1, -term) for a term with a negative numeric coefficient, else (1, term)."""
    if type(term).__name__ == "Mul":
        first = term.args[0]
        if not first.free_symbols and float(first) < 0:
            return -1, -term
    elif not term.free_symbols and float(term) < 0:
        return -1, -term
    return 1, term


def python_source(expr, names: dict, *, arrays: bool = False) -> str:
    """One expression as Python source; ``names`` maps every free symbol to a source name."""
    return PythonPrinter(names, arrays=arrays)(expr)
