"""Print symengine expressions as Python source, for scalars (numba) or arrays (numpy).

The printer knows only the symbol names it is given (state, parameter and
common-subexpression names chosen by mechc, never user text). The scalar dialect
emits ``math`` functions and conditional expressions, which numba compiles to
machine code; the array dialect emits numpy ufuncs and ``np.where``, evaluating
one expression over every stored row of a trajectory at once.

Every constant prints as a finite float or is refused with a located ModelError
(:mod:`mechc.codegen.real_constant`: NaN, ±∞, ``zoo``, complex numbers). Source that
Python cannot compile is never produced: long sums and products print as bracketed
groups (:mod:`mechc.codegen.operand_groups`), and
:func:`~mechc.codegen.statement_bounds.bounded_statements` (re-exported here) splits
what would nest beyond the parser's limits into several statements.
"""
from __future__ import annotations

from ..errors import Diagnostic, ModelError
from .operand_groups import joined, signed_sum
from .real_constant import real_constant
from .statement_bounds import bounded_statements

__all__ = ["PythonPrinter", "python_source", "real_constant", "bounded_statements"]  # the last two: re-exported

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
_BOOLEANS = ("And", "Or")
_LARGEST_UNROLLED_POWER = 4


_TABLE_PREFIX = "mechc_table_"  # system/table_lookup.HELPER_PREFIX: a call to a table's helper


def _table_in(expr) -> str | None:
    """The name of a table helper call inside ``expr``, or None."""
    stack = [expr]
    while stack:
        node = stack.pop()
        if type(node).__name__ == "FunctionSymbol" and node.get_name().startswith(_TABLE_PREFIX):
            return node.get_name()[len(_TABLE_PREFIX):]
        stack.extend(node.args)
    return None


class PythonPrinter:
    """Turns one expression at a time into source, with ``names`` for its free symbols.

    Expressions should come through :func:`bounded_statements` first: the printer
    recurses once per level of the expression.
    """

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
        if kind in _BOOLEANS:
            if self.arrays:
                joiner = " & " if kind == "And" else " | "
            else:
                joiner = " and " if kind == "And" else " or "
            return "(" + joined([self._print(a) for a in expr.args], joiner) + ")"
        if kind == "Not":
            operand = self._print(expr.args[0])
            return f"np.logical_not({operand})" if self.arrays else f"(not {operand})"
        if kind == "Piecewise":
            return self._piecewise(expr.args)
        if kind == "FunctionSymbol" and expr.get_name().startswith(_TABLE_PREFIX):
            helper = "_table_" + expr.get_name()[len(_TABLE_PREFIX):] + ("_array" if self.arrays else "")
            return f"{helper}({', '.join(self._print(a) for a in expr.args)})"
        if kind in ("Derivative", "Subs") and _table_in(expr):
            name = _table_in(expr)
            raise ModelError(Diagnostic(
                f"while generating code: the equations need the derivative of the table `{name}`, which is "
                "looked up by a compiled helper (it has more than 32 values) and has none",
                None, "use a large table in forces, inputs, loads and outputs only, or resample it to 32 values "
                "or fewer, which are written out as differentiable conditionals"))  # fmt: skip
        if not expr.free_symbols:
            return repr(real_constant(expr))
        if kind == "Add":
            return self._add(expr)
        if kind == "Mul":
            return self._mul(expr)
        if kind == "Pow":
            return self._pow(*expr.args)
        if kind in self.functions:
            return f"{self.functions[kind]}({', '.join(self._print(a) for a in expr.args)})"
        raise ModelError(
            Diagnostic(
                f"while generating code: the equations contain `{kind}`, which mechc cannot generate code for",
                None,
                "this is a gap in mechc's code printer: please report it with the model",
            )
        )

    def _piecewise(self, args) -> str:
        # No branch applies: symengine leaves such a Piecewise undefined too.
        fallback = f"{self.module}.nan"
        pairs = list(zip(args[0::2], args[1::2]))
        if self.arrays:
            text = fallback
            for value, condition in reversed(pairs):
                if type(condition).__name__ == "BooleanTrue":
                    text = self._print(value)
                else:
                    text = f"np.where({self._print(condition)}, {self._print(value)}, {text})"
            return text
        # One chained conditional `a if c else b if d else e`: right-associative, no nested brackets.
        pieces = []
        for value, condition in pairs:
            if type(condition).__name__ == "BooleanTrue":
                fallback = self._print(value)
                break
            pieces.append(f"{self._print(value)} if {self._print(condition)} else ")
        if not pieces:
            return fallback
        return "(" + "".join(pieces) + fallback + ")"

    def _add(self, expr) -> str:
        terms = []
        for term in expr.args:
            coefficient, rest = _split_sign(term)
            terms.append((coefficient < 0, self._print(rest)))
        return signed_sum(terms)

    def _mul(self, expr) -> str:
        numerator, denominator = [], []
        for factor in expr.args:
            if type(factor).__name__ == "Pow" and _is_negative_number(factor.args[1]):
                base, exponent = factor.args
                denominator.append(self._pow(base, -exponent))
            else:
                numerator.append(self._print(factor))
        top = joined(numerator, "*") if numerator else "1.0"
        if not denominator:
            return f"({top})"
        return f"({top}/({joined(denominator, '*')}))"

    def _pow(self, base, exponent) -> str:
        if type(base).__name__ == "Exp1":
            return f"{self.module}.exp({self._print(exponent)})"
        if not exponent.free_symbols:
            value = real_constant(exponent)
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
    return not expr.free_symbols and type(expr).__name__ not in ("Pi", "Exp1") and real_constant(expr) < 0


def _split_sign(term):
    """(-1, -term) for a term with a negative numeric coefficient, else (1, term)."""
    if type(term).__name__ == "Mul":
        first = term.args[0]
        if not first.free_symbols and real_constant(first) < 0:
            return -1, -term
    elif not term.free_symbols and real_constant(term) < 0:
        return -1, -term
    return 1, term


def python_source(expr, names: dict, *, arrays: bool = False) -> str:
    """One expression as Python source; ``names`` maps every free symbol to a source name."""
    return PythonPrinter(names, arrays=arrays)(expr)

