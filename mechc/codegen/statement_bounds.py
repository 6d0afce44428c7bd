"""Common-subexpression output split into statements that CPython parses and compiles.

:func:`bounded_statements` splits an expression whose printed nesting could exceed the
parser's limits (200 nested brackets) into several statements. Printing recurses once
per level of an expression, which ``bounded_statements`` bounds too.
"""

from __future__ import annotations

import symengine as se

from ..system.internal_symbols import internal_symbol
from .operand_groups import CHUNK, group_levels

MAX_STATEMENT_BRACKETS = 100
"""Nested brackets of one printed statement (CPython refuses more than 200)."""

MAX_STATEMENT_DEPTH = 400
"""Nesting of the syntax tree of one printed statement (CPython's compiler fails near 3000)."""

MAX_PIECEWISE_BRANCHES = 32
"""Branches of one printed conditional; a longer ``Piecewise`` is split into nested ones."""


def _weight(expr, args) -> tuple[int, int]:
    """(brackets, syntax depth) that printing ``expr`` itself adds around its operands: upper bounds."""
    kind = type(expr).__name__
    if kind in ("Add", "Mul", "And", "Or"):
        levels = group_levels(len(args))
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
