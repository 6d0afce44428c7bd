"""Build symengine objects directly from the expression tree (no text, no sympify).

Number literals become exact rationals from their text, so ``0.5*m*v**2`` is
exactly ``m*v**2/2``.  ``abs``, ``sign``, ``min``, ``max`` and ``where``
become ``Piecewise`` objects, whose derivatives are again ``Piecewise``
objects: ``symengine.diff`` leaves no unevaluated ``Derivative`` behind (it
would for ``Abs`` and ``sign``), and code generation needs none.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Callable, Mapping

import symengine

from .evaluate import evaluate as evaluate  # re-exported: the float counterpart
from .tree import Binary, Call, Compare, Expression, Logical, Name, Node, Not, Number, Unary, left_spine

Basic = symengine.Basic


def _abs(x: Basic) -> Basic:
    return symengine.Piecewise((x, symengine.Ge(x, 0)), (-x, True))


def _sign(x: Basic) -> Basic:
    # Strict inequalities only: symengine 0.15 finds a float and an equal exact
    # number (0.0 and 0) neither <=, >= nor ==, but correctly neither < nor >.
    return symengine.Piecewise((-1, symengine.Lt(x, 0)), (1, symengine.Gt(x, 0)), (0, True))


def _extremum(relation: Callable[[Basic, Basic], Basic]) -> Callable[..., Basic]:
    # Argument i is chosen when it is <= (or >=) every later argument: if an
    # earlier one is not chosen, some later one beats it, so the first
    # argument that beats all later ones is the extremum.  The size grows as
    # n**2, not as 2**n like nested two-argument Piecewise objects.
    def extremum(*args: Basic) -> Basic:
        pieces = [
            (arg, symengine.And(*(relation(arg, later) for later in args[i + 1 :])))
            for i, arg in enumerate(args[:-1])
        ]
        return symengine.Piecewise(*pieces, (args[-1], True))

    return extremum


def _atan2(y: Basic, x: Basic) -> Basic:
    # symengine rewrites atan2(x, x) (and ±x, ±x) with its own sign(x), whose derivative stays an
    # unevaluated Derivative and whose constant value it cannot evaluate: use the Piecewise sign.
    value = symengine.atan2(y, x)
    signs, stack, seen = {}, [value], set()
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        if type(node).__name__ == "sign":
            signs[node] = _sign(node.args[0])
        stack.extend(node.args)
    return value.xreplace(signs) if signs else value


SYMENGINE_FUNCTIONS: dict[str, Callable[..., Basic]] = {
    "sin": symengine.sin,
    "cos": symengine.cos,
    "tan": symengine.tan,
    "asin": symengine.asin,
    "acos": symengine.acos,
    "atan": symengine.atan,
    "atan2": _atan2,
    "sinh": symengine.sinh,
    "cosh": symengine.cosh,
    "tanh": symengine.tanh,
    "exp": symengine.exp,
    "log": symengine.log,
    "sqrt": symengine.sqrt,
    "abs": _abs,
    "sign": _sign,
    "min": _extremum(symengine.Le),
    "max": _extremum(symengine.Ge),
}
"""Every function of ``vocabulary.FUNCTIONS`` except ``where``, in symengine."""

_BINARY: dict[str, Callable[[Basic, Basic], Basic]] = {
    "+": lambda a, b: a + b,
    "-": lambda a, b: a - b,
    "*": lambda a, b: a * b,
    "/": lambda a, b: a / b,
    "**": lambda a, b: a**b,
}

_COMPARE: dict[str, Callable[[Basic, Basic], Basic]] = {
    "<": symengine.Lt,
    "<=": symengine.Le,
    ">": symengine.Gt,
    ">=": symengine.Ge,
    "==": symengine.Eq,
    "!=": symengine.Ne,
}

_CONSTANTS = {"pi": symengine.pi, "e": symengine.E}


def to_symengine(expression: Expression, symbols: Mapping[str, Basic]) -> Basic:
    """The symengine object of ``expression``, with ``symbols`` for its names.

    ``symbols`` must hold every name of ``expression.names`` (validation
    guarantees the names exist); a missing one is a ``KeyError``.
    """

    def lookup(name: str) -> Basic:
        if name in expression.names:
            return symbols[name]
        return _CONSTANTS[name]

    return _build(expression.root, lookup)


def number(text: str) -> Basic:
    """The exact symengine number of a literal's text: ``"0.1"`` is ``1/10``."""
    value = Fraction(text)
    if value.denominator == 1:
        return symengine.Integer(value.numerator)
    return symengine.Rational(value.numerator, value.denominator)


def _build(node: Node, lookup: Callable[[str], Basic]) -> Basic:
    if isinstance(node, Binary):
        first, chain = left_spine(node)
        value = _build(first, lookup)
        for link in chain:
            value = _BINARY[link.op](value, _build(link.right, lookup))
        return value
    if isinstance(node, Number):
        return number(node.text)
    if isinstance(node, Name):
        return lookup(node.id)
    if isinstance(node, Unary):
        operand = _build(node.operand, lookup)
        return -operand if node.op == "-" else operand
    if isinstance(node, Call):
        args = [_build(argument, lookup) for argument in node.args]
        if node.function == "where":
            condition, if_true, if_false = args
            return symengine.Piecewise((if_true, condition), (if_false, True))
        return SYMENGINE_FUNCTIONS[node.function](*args)
    if isinstance(node, Compare):
        return _COMPARE[node.op](_build(node.left, lookup), _build(node.right, lookup))
    if isinstance(node, Logical):
        combine = symengine.And if node.op == "and" else symengine.Or
        return combine(*(_build(operand, lookup) for operand in node.operands))
    if isinstance(node, Not):
        return symengine.Not(_build(node.operand, lookup))
    raise TypeError(f"not an expression node: {node!r}")
