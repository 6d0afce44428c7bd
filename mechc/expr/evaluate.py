"""A plain floating-point evaluator over the expression tree (no ``eval``).

Used by the parser to bound constant exponents before any symbolic work, by
tests as the reference semantics, and for checking constants.  ``where`` and
``and``/``or`` evaluate only the branch they need, so
``where(x > 0, sqrt(x), 0)`` is defined for every ``x``.  Domain errors and
overflow raise the ``math`` module's exceptions (``ValueError``,
``ZeroDivisionError``, ``OverflowError``).
"""

from __future__ import annotations

import math
import operator
from typing import Callable, Mapping

from .tree import Binary, Call, Compare, Expression, Logical, Name, Node, Not, Number, Unary, left_spine


def _sign(x: float) -> float:
    return float((x > 0) - (x < 0))


FLOAT_FUNCTIONS: dict[str, Callable[..., float]] = {
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
    "asin": math.asin,
    "acos": math.acos,
    "atan": math.atan,
    "atan2": math.atan2,
    "sinh": math.sinh,
    "cosh": math.cosh,
    "tanh": math.tanh,
    "exp": math.exp,
    "log": math.log,
    "sqrt": math.sqrt,
    "abs": math.fabs,
    "sign": _sign,
    "min": min,
    "max": max,
}
"""Every function of ``vocabulary.FUNCTIONS`` except ``where``, as floats."""

_BINARY: dict[str, Callable[[float, float], float]] = {
    "+": operator.add,
    "-": operator.sub,
    "*": operator.mul,
    "/": operator.truediv,
    # math.pow, not **: a negative base with a fractional exponent is a domain
    # error, where ** would return a complex number.
    "**": math.pow,
}

COMPARISONS: dict[str, Callable[[float, float], bool]] = {
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
    "==": operator.eq,
    "!=": operator.ne,
}

_CONSTANTS = {"pi": math.pi, "e": math.e}


def evaluate(expression: Expression, values: Mapping[str, float]) -> float | bool:
    """The value of ``expression`` with ``values`` for its names (a bool for a condition).

    ``values`` must hold every name of ``expression.names``; a missing one is
    a ``KeyError``.
    """

    def lookup(name: str) -> float:
        if name in expression.names:
            return float(values[name])
        return _CONSTANTS[name]

    return evaluate_node(expression.root, lookup)


def evaluate_node(node: Node, lookup: Callable[[str], float]) -> float | bool:
    """The value of one subtree; ``lookup`` gives the value of each name."""
    if isinstance(node, Binary):
        first, chain = left_spine(node)
        value = evaluate_node(first, lookup)
        for link in chain:
            value = _BINARY[link.op](value, evaluate_node(link.right, lookup))
        return value
    if isinstance(node, Number):
        return node.value
    if isinstance(node, Name):
        return lookup(node.id)
    if isinstance(node, Unary):
        value = evaluate_node(node.operand, lookup)
        return -value if node.op == "-" else value
    if isinstance(node, Call):
        if node.function == "where":
            condition, if_true, if_false = node.args
            chosen = if_true if evaluate_node(condition, lookup) else if_false
            return evaluate_node(chosen, lookup)
        return FLOAT_FUNCTIONS[node.function](*(evaluate_node(a, lookup) for a in node.args))
    if isinstance(node, Compare):
        left, right = evaluate_node(node.left, lookup), evaluate_node(node.right, lookup)
        return COMPARISONS[node.op](left, right)
    if isinstance(node, Logical):
        combine = all if node.op == "and" else any
        return combine(evaluate_node(operand, lookup) for operand in node.operands)
    if isinstance(node, Not):
        return not evaluate_node(node.operand, lookup)
    raise TypeError(f"not an expression node: {node!r}")
