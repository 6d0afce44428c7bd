"""Evaluate an expression tree over numpy arrays, row by row at once (no ``eval``).

The same semantics as :func:`mechc.expr.evaluate` (the float reference), vectorised:
each name is an array of one value per row (a column of a run) or a scalar (a
parameter, ``t`` at one time). ``where(c, a, b)`` is ``numpy.where``, so both branches
are computed and the one not taken may be NaN or infinite without effect; domain
errors and overflow give NaN or ±inf (numpy's rules) instead of raising, which a
reduction then reports as a value that is not finite.
"""

from __future__ import annotations

import math
from typing import Callable, Mapping

import numpy as np

from ..expr.tree import Binary, Call, Compare, Expression, Logical, Name, Node, Not, Number, Unary, left_spine

ARRAY_FUNCTIONS: dict[str, Callable[..., np.ndarray]] = {
    "sin": np.sin,
    "cos": np.cos,
    "tan": np.tan,
    "asin": np.arcsin,
    "acos": np.arccos,
    "atan": np.arctan,
    "atan2": np.arctan2,
    "sinh": np.sinh,
    "cosh": np.cosh,
    "tanh": np.tanh,
    "exp": np.exp,
    "log": np.log,
    "sqrt": np.sqrt,
    "abs": np.abs,
    "sign": np.sign,
    "min": np.minimum,
    "max": np.maximum,
}
"""Every function of ``vocabulary.FUNCTIONS`` except ``where``, elementwise."""


def _power(base, exponent):
    # A negative base with a fractional exponent is NaN (as math.pow refuses it), not complex.
    return np.power(np.asarray(base, dtype=float), exponent)


_BINARY = {
    "+": np.add,
    "-": np.subtract,
    "*": np.multiply,
    "/": np.divide,
    "**": _power,
}
_COMPARISONS = {
    "<": np.less,
    "<=": np.less_equal,
    ">": np.greater,
    ">=": np.greater_equal,
    "==": np.equal,
    "!=": np.not_equal,
}
_CONSTANTS = {"pi": math.pi, "e": math.e}


def evaluate_array(expression: Expression, values: Mapping[str, np.ndarray | float]) -> np.ndarray:
    """The value of ``expression`` with ``values`` (arrays of one length, or scalars) for its names."""

    def lookup(name: str):
        if name in expression.names:
            return values[name]
        return _CONSTANTS[name]

    with np.errstate(all="ignore"):
        return np.asarray(_node(expression.root, lookup), dtype=float)


def _node(node: Node, lookup):
    if isinstance(node, Binary):
        first, chain = left_spine(node)
        value = _node(first, lookup)
        for link in chain:
            value = _BINARY[link.op](value, _node(link.right, lookup))
        return value
    if isinstance(node, Number):
        return node.value
    if isinstance(node, Name):
        return lookup(node.id)
    if isinstance(node, Unary):
        value = _node(node.operand, lookup)
        return np.negative(value) if node.op == "-" else value
    if isinstance(node, Call):
        if node.function == "where":
            condition, if_true, if_false = node.args
            return np.where(_node(condition, lookup), _node(if_true, lookup), _node(if_false, lookup))
        args = [_node(a, lookup) for a in node.args]
        if node.function in ("min", "max"):  # any number of arguments, folded pairwise
            value = args[0]
            for arg in args[1:]:
                value = ARRAY_FUNCTIONS[node.function](value, arg)
            return value
        return ARRAY_FUNCTIONS[node.function](*args)
    if isinstance(node, Compare):
        return _COMPARISONS[node.op](_node(node.left, lookup), _node(node.right, lookup))
    if isinstance(node, Logical):
        combine = np.logical_and if node.op == "and" else np.logical_or
        operands = [_node(operand, lookup) for operand in node.operands]
        result = operands[0]
        for operand in operands[1:]:
            result = combine(result, operand)
        return result
    if isinstance(node, Not):
        return np.logical_not(_node(node.operand, lookup))
    raise TypeError(f"not an expression node: {node!r}")
