"""Print symengine expressions as Python source, for scalars (numba) or arrays (numpy).

The printer knows only the symbol names it is given (state, parameter and
common-subexpression names chosen by mechc, never user text). The scalar dialect
emits ``math`` functions and conditional expressions, which numba compiles to
machine code; the array dialect emits numpy ufuncs and ``np.where``, evaluating
one expression over every stored row of a trajectory at once.

Every value symengine can produce either prints as a finite float or is refused
with a :class:`~mechc.errors.ModelError` ("while generating code: ..."): NaN,
±∞, complex infinity ``zoo`` and complex numbers (``I``) have no place in the
equations of a real mechanical system, and a kernel that computes them at every
step is a broken model, not a result. Validation refuses every constant source
of them in the model text; what reaches the printer comes from simplification
(``1/(x - x)`` is ``zoo``) or differentiation.

Source that Python cannot compile is never produced: sums and products of many
terms are printed as balanced groups of at most ``CHUNK`` operands (CPython's
compiler recurses once per operand of ``a + b + c + ...`` and fails beyond
about a thousand), and :func:`bounded_statements` splits an expression whose
printed nesting could exceed the parser's limits (200 nested brackets) into
several statements. Printing recurses once per level of an expression, which
``bounded_statements`` bounds too.
"""

from __future__ import annotations

import math
from fractions import Fraction

import symengine as se

from ..errors import Diagnostic, ModelError
from ..system.internal_symbols import internal_symbol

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

CHUNK = 16
"""Operands of one flat sum or product in the source; more are grouped in brackets."""

MAX_STATEMENT_BRACKETS = 100
"""Nested brackets of one printed statement (CPython refuses more than 200)."""

MAX_STATEMENT_DEPTH = 400
"""Nesting of the syntax tree of one printed statement (CPython's compiler fails near 3000)."""

MAX_PIECEWISE_BRANCHES = 32
"""Branches of one printed conditional; a longer ``Piecewise`` is split into nested ones."""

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
            return "(" + _joined([self._print(a) for a in expr.args], joiner) + ")"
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
        return _sum(terms)

    def _mul(self, expr) -> str:
        numerator, denominator = [], []
        for factor in expr.args:
            if type(factor).__name__ == "Pow" and _is_negative_number(factor.args[1]):
                base, exponent = factor.args
                denominator.append(self._pow(base, -exponent))
            else:
                numerator.append(self._print(factor))
        top = _joined(numerator, "*") if numerator else "1.0"
        if not denominator:
            return f"({top})"
        return f"({top}/({_joined(denominator, '*')}))"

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


def _joined(pieces: list[str], joiner: str) -> str:
    """``a*b*c`` for few pieces; balanced bracketed groups of at most ``CHUNK`` for many."""
    while len(pieces) > CHUNK:
        pieces = ["(" + joiner.join(pieces[i : i + CHUNK]) + ")" for i in range(0, len(pieces), CHUNK)]
    return joiner.join(pieces)


def _sum(terms: list[tuple[bool, str]]) -> str:
    """``(a - b + c)`` from (negative, text) pairs; balanced groups of at most ``CHUNK`` for many."""
    while len(terms) > CHUNK:
        terms = [(False, _flat_sum(terms[i : i + CHUNK])) for i in range(0, len(terms), CHUNK)]
    return _flat_sum(terms)


def _flat_sum(terms: list[tuple[bool, str]]) -> str:
    text = ""
    for negative, piece in terms:
        if not text:
            text = f"-{piece}" if negative else piece
        else:
            text += f" - {piece}" if negative else f" + {piece}"
    return f"({text})"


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


# Splitting deep expressions into statements --------------------------------------------------


def _levels(count: int) -> int:
    """How many levels of bracketed groups ``_joined`` and ``_sum`` print for ``count`` operands."""
    levels = 1
    while count > CHUNK:
        count = -(-count // CHUNK)
        levels += 1
    return levels


def _weight(expr, args) -> tuple[int, int]:
    """(brackets, syntax depth) that printing ``expr`` itself adds around its operands: upper bounds."""
    kind = type(expr).__name__
    if kind in ("Add", "Mul", "And", "Or"):
        levels = _levels(len(args))
        # A sum prints as a left-nested chain of up to CHUNK operators per group level; a product
        # may add a quotient, a sign, a power's own brackets and an unrolled power of its factors.
        return 2 * levels + 4, CHUNK * levels + 8
    if kind == "Piecewise":  # a chain of conditionals, or of nested np.where(...) for arrays
        return len(args) // 2 + 3, len(args) + 4
    return 3, 6


def _heights(expr) -> dict:
    """(brackets, depth) of the printed source of every distinct subexpression, without recursion."""
    heights: dict = {}
    stack = [(expr, False)]
    while stack:
        node, expanded = stack.pop()
        if node in heights:
            continue
        args = node.args
        if not args:
            heights[node] = (0, 2)  # a name, or a number (a negative one is a unary minus)
        elif expanded:
            brackets, depth = _weight(node, args)
            heights[node] = (
                brackets + max(heights[a][0] for a in args),
                depth + max(heights[a][1] for a in args),
            )
        else:
            stack.append((node, True))
            stack.extend((a, False) for a in args if a not in heights)
    return heights


def _too_high(height: tuple[int, int], fraction: float = 1.0) -> bool:
    return height[0] > fraction * MAX_STATEMENT_BRACKETS or height[1] > fraction * MAX_STATEMENT_DEPTH


def _nested_piecewise(pairs: list):
    """The same conditional as ``Piecewise(*pairs)``, as nested ones of at most MAX_PIECEWISE_BRANCHES."""
    inner = se.Piecewise(*pairs[-MAX_PIECEWISE_BRANCHES:])
    pairs = pairs[:-MAX_PIECEWISE_BRANCHES]
    while pairs:  # Piecewise(head..., (inner, True)): inner applies where no branch of head does
        head, pairs = pairs[-(MAX_PIECEWISE_BRANCHES - 1) :], pairs[: -(MAX_PIECEWISE_BRANCHES - 1)]
        inner = se.Piecewise(*head, (inner, se.true))
    return inner


def _short_piecewise(expr):
    """``expr`` with every Piecewise of more than MAX_PIECEWISE_BRANCHES branches nested (same value)."""
    long = {}
    stack, seen = [expr], set()
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        args = node.args
        if type(node).__name__ == "Piecewise" and len(args) > 2 * MAX_PIECEWISE_BRANCHES:
            long[node] = _nested_piecewise(list(zip(args[0::2], args[1::2])))
        stack.extend(args)
    return expr.xreplace(long) if long else expr


def _split(expr, hoisted: list):
    """``expr`` with deep subexpressions replaced by new symbols appended to ``hoisted``."""
    expr = _short_piecewise(expr)
    while True:
        heights = _heights(expr)
        if not _too_high(heights[expr]):
            return expr
        # The lowest subexpressions past half the limits: none contains another, and each is
        # printable as a statement of its own (its operands are below half, its own weight small).
        cut = {}
        for node, height in heights.items():
            if _too_high(height, 0.5) and not any(_too_high(heights[a], 0.5) for a in node.args):
                cut[node] = internal_symbol("hoisted", str(len(hoisted) + len(cut)))
        for node, symbol in cut.items():
            hoisted.append((symbol, node))
        expr = expr.xreplace(cut)


def bounded_statements(replacements, reduced) -> tuple[list, list]:
    """Split common-subexpression output so that every printed statement compiles.

    ``replacements`` is a list of (symbol, expression) assigned in order and
    ``reduced`` the final expressions (what ``symengine.cse`` returns). Deep
    subexpressions become further (symbol, expression) pairs placed before the
    statement that uses them, so that no statement nests more than
    ``MAX_STATEMENT_BRACKETS`` brackets or ``MAX_STATEMENT_DEPTH`` levels of syntax.
    Shallow input (every shipped model) is returned unchanged.
    """
    statements: list = []
    for symbol, expression in replacements:
        statements.append((symbol, _split(expression, statements)))
    results = [_split(expression, statements) for expression in reduced]
    return statements, results
