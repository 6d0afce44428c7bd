"""∂e/∂a of a kernel expression, including the piecewise-smooth functions of the expression language.

symengine differentiates the smooth functions. For the others the derivative is taken where
the function is smooth (an operating point is assumed not to sit on a switch):
``|u|' = sign(u) u'``; ``sign``, ``floor``, ``ceiling`` have derivative 0; a ``Piecewise`` (``where``)
is differentiated branch by branch (its conditions are locally constant); ``max``/``min`` take the
derivative of the argument that is selected. Each such subexpression is replaced by a symbol
w, and ∂e/∂a = ∂e/∂a|_w + Σ ∂e/∂w ∂w/∂a.
"""

from __future__ import annotations

import symengine as se

from ..system.internal_symbols import internal_symbol

_BOOLEAN = type(se.true).__mro__[2]  # symengine.Boolean: relations, and, or, not, true, false
_NON_SMOOTH = {"Abs", "sign", "Piecewise", "Max", "Min", "floor", "ceiling"}


def derivative(expression, argument):
    """∂expression/∂argument (see the module docstring); 0 for a condition (a comparison, and, or, not)."""
    if isinstance(expression, _BOOLEAN):
        return se.Integer(0)
    found = _outermost_non_smooth(expression)
    if not found:
        return expression.diff(argument)
    stand_ins = {node: internal_symbol("derivative", f"w{i}") for i, node in enumerate(found)}
    reduced = expression.xreplace(stand_ins)
    result = reduced.diff(argument)
    for node, w in stand_ins.items():
        outer = reduced.diff(w)
        if outer != 0:
            result = result + outer * _rule(node, argument)
    return result.xreplace({w: node for node, w in stand_ins.items()})


def _rule(node, argument):
    kind = type(node).__name__
    args = node.args
    if kind in ("sign", "floor", "ceiling"):
        return se.Integer(0)
    if kind == "Abs":
        return se.sign(args[0]) * derivative(args[0], argument)
    if kind == "Piecewise":
        pairs = [(derivative(args[i], argument), args[i + 1]) for i in range(0, len(args), 2)]
        return se.Piecewise(*pairs)
    # max / min: the derivative of the argument that is selected (the first on a tie)
    pick = (lambda a, b: se.Ge(a, b)) if kind == "Max" else (lambda a, b: se.Le(a, b))
    pairs = []
    for i, chosen in enumerate(args):
        others = [pick(chosen, other) for j, other in enumerate(args) if j != i]
        condition = se.And(*others) if len(others) > 1 else others[0]
        pairs.append((derivative(chosen, argument), condition if i < len(args) - 1 else se.true))
    return se.Piecewise(*pairs)


def _outermost_non_smooth(expression) -> list:
    found, stack, seen = [], [expression], set()
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        if type(node).__name__ in _NON_SMOOTH:
            found.append(node)
            continue
        stack.extend(node.args)
    return found
