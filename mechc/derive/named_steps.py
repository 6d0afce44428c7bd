"""Straight-line code of named intermediates: the recursions' steps, and the ones a result needs.

The articulated-body and composite-rigid-body recursions name every non-trivial intermediate
(``_mechc_aba_<k>``), so that each expression stays a few operations deep and the kernel is
straight-line code of O(n) (or O(n²)) steps instead of one expanded expression per entry;
``needed_steps`` then drops the steps no result depends on.
"""

from __future__ import annotations

from typing import Any

import symengine as se

from ..system.internal_symbols import internal_symbol


class Recorder:
    """Names every non-trivial intermediate, so that expressions stay a few operations deep."""

    def __init__(self) -> None:
        self.steps: list[tuple[Any, Any]] = []
        self.named: dict = {}

    def matrix(self, matrix):
        """A 3×3 matrix with named entries, the same names each time the same matrix is asked for."""
        return tuple(tuple(self(e) for e in row) for row in matrix)

    def __call__(self, value):
        value = value if isinstance(value, se.Basic) else se.Integer(value)
        if value.is_Number or value.is_Symbol or (-value).is_Symbol:
            return value
        if value in self.named:
            return self.named[value]
        symbol = internal_symbol("aba", str(len(self.steps)))
        self.steps.append((symbol, value))
        self.named[value] = symbol
        return symbol

    def vector(self, values):
        return tuple(self(v) for v in values)

    def symmetric(self, matrix):
        """Name the upper triangle of a symmetric matrix and mirror it."""
        n = len(matrix)
        named = [[None] * n for _ in range(n)]
        for i in range(n):
            for j in range(i, n):
                named[i][j] = named[j][i] = self(matrix[i][j])
        return tuple(tuple(row) for row in named)


def needed_steps(steps, roots) -> tuple:
    """The steps that ``roots`` depend on, in order (the others are dead: e.g. out-of-plane
    terms of a planar chain)."""
    definitions = dict(steps)
    needed: set = set()
    stack = [s for r in roots for s in (r.free_symbols if isinstance(r, se.Basic) else ())]
    while stack:
        s = stack.pop()
        if s in needed or s not in definitions:
            continue
        needed.add(s)
        stack.extend(definitions[s].free_symbols)
    return tuple((s, e) for s, e in steps if s in needed)
