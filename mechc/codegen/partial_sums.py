"""Angle sums of a chain as running sums: θ₁ + … + θ_k = (θ₁ + … + θ_{k−1}) + θ_k, one addition each.

A chain of rotations about one axis leaves cos(θ₁ + … + θ_k) and sin(θ₁ + … + θ_k) in the
steps of link k (``kinematics.tree.ChainRotation`` folds the angles): k − 1 additions each,
O(n²) over a chain of n links, and as much again in their derivatives. :func:`running_sums`
names every sum of symbols that is a function's argument as the largest sum named before it
that it contains plus the rest, so that a chain pays O(n). The rhs and observe kernels of a
tree of bodies take the recursion's steps through it (the 50-link chain's rhs: 9,828 -> 7,429
operations). The sums are the same numbers up to the order of their additions (the last bits):
a chain of three or more links about one axis rounds differently from before; no shipped model
has one (their trajectories are bit for bit the same).
"""

from __future__ import annotations

from collections.abc import Sequence

import symengine as se

from ..system.internal_symbols import internal_symbol


def running_sums(steps: Sequence[tuple]) -> list[tuple]:
    """``steps`` (symbol, expression) with every function argument that is a sum of three or more
    symbols replaced by a named running sum (new steps placed before the step that uses them)."""
    named: list[tuple[frozenset, object]] = []  # (terms, symbol), in the order they were named
    out: list[tuple] = []

    def sum_of(terms: frozenset):
        for have, symbol in named:
            if have == terms:
                return symbol
        best = max((entry for entry in named if entry[0] < terms), key=lambda entry: len(entry[0]), default=None)
        if best is None:
            value = se.Add(*sorted(terms, key=str))
        else:
            value = best[1] + se.Add(*sorted(terms - best[0], key=str))
        symbol = internal_symbol("running_sum", str(len(named)))
        out.append((symbol, value))
        named.append((terms, symbol))
        return symbol

    def rewrite(expression):
        if not isinstance(expression, se.Basic) or expression.is_Atom:
            return expression
        args = expression.args
        if isinstance(expression, se.Function) and len(args) == 1 and _is_sum_of_symbols(args[0]):
            return expression.xreplace({args[0]: sum_of(frozenset(args[0].args))})
        new = [rewrite(a) for a in args]
        return expression if all(a is b for a, b in zip(new, args)) else expression.func(*new)

    for symbol, expression in steps:
        rewritten = rewrite(expression)
        out.append((symbol, rewritten))
    return out


def _is_sum_of_symbols(expression) -> bool:
    return expression.is_Add and len(expression.args) >= 3 and all(a.is_Symbol for a in expression.args)
