"""How large an expression is once its definitions are written out, and once differentiated.

A definition costs one name in the text but its whole expression wherever it
is used: thirty definitions that each square the one before are a line each
and 2**30 operations written out. Derivation works on the written-out form
(symengine shares equal parts, but differentiation, CSE and printing still
grow with it), so the budget of ``limits.MAX_EXPRESSION_SIZE`` applies to
these measures, computed here exactly and cheaply by dynamic programming: each
definition is measured once, in dependency order, from the measures of the
definitions it uses.

* ``size``: nodes of the tree with every definition written out (``abs``,
  ``sign``, ``min``, ``max`` count the conditions symengine builds for them:
  ``max`` of n arguments is about n²/2 comparisons).
* ``derivative``: an upper estimate of the size of the first derivative with
  respect to one variable. The product rule makes it grow with the square of
  the number of factors: the derivative of a product of k varying factors has
  k terms of k factors each. Parts that do not vary (numbers, parameters)
  differentiate to zero and cost nothing.
* ``depth``: nesting, written out; a run of ``+``/``-`` (or ``*``/``/``)
  counts once, as symengine flattens it.

Values saturate at ``CAP`` (far above any budget), so that measuring a chain
of squares stays cheap.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterator

from .tree import Binary, Call, Compare, Expression, Logical, Name, Node, Not, Number, Unary, left_spine

CAP = 10**18
"""Measures saturate here; any budget is far below."""

SUM, PRODUCT = "sum", "product"
_FAMILY = {"+": SUM, "-": SUM, "*": PRODUCT, "/": PRODUCT}
_PIECEWISE = ("abs", "sign", "min", "max", "where")


def _cap(value: int) -> int:
    return value if value < CAP else CAP


@dataclass(frozen=True)
class Measure:
    """The measures of one (sub)expression with its definitions written out.

    For a sum or product (``family``), ``operands`` counts its operands after
    flattening (``a*(b*c)`` has three), ``operand_size`` their total size and
    ``varying`` how many of them vary; these let a product that uses a
    product-valued definition be measured as the one flat product symengine makes.
    """

    size: int
    derivative: int
    depth: int
    varies: bool
    family: str | None = None
    operands: int = 1
    operand_size: int = 0
    varying: int = 0
    varying_derivative: int = 0


LEAF = Measure(size=1, derivative=1, depth=1, varies=False)
VARYING_LEAF = Measure(size=1, derivative=1, depth=1, varies=True)

Lookup = Callable[[str], Measure]


def measure(expression: Expression, lookup: Lookup) -> Measure:
    """The measures of ``expression``; ``lookup(name)`` gives those of each name it uses.

    ``lookup`` returns the measure of a definition or input, ``VARYING_LEAF`` for a
    coordinate, rate, ``t`` or state, ``LEAF`` for a parameter. The constants
    ``pi`` and ``e`` are leaves.
    """

    def name_measure(name: str) -> Measure:
        return lookup(name) if name in expression.names else LEAF

    return _measure(expression.root, name_measure)


def _measure(node: Node, lookup: Lookup) -> Measure:
    # Recursion is bounded by the parser's MAX_DEPTH; a chain a + b + ... is a loop.
    if isinstance(node, Number):
        return LEAF
    if isinstance(node, Name):
        return lookup(node.id)
    if isinstance(node, Binary):
        return _chain(node, lookup)
    if isinstance(node, Unary):
        operand = _measure(node.operand, lookup)
        if node.op == "+":
            return operand
        return _combine(PRODUCT, [LEAF, operand])  # -x is (-1)*x for symengine
    if isinstance(node, Call):
        return _call(node.function, [_measure(argument, lookup) for argument in node.args])
    if isinstance(node, (Compare, Logical, Not)):
        children = [_measure(child, lookup) for child in _children(node)]
        size = _cap(1 + sum(c.size for c in children))
        return Measure(size, size, 1 + max(c.depth for c in children), any(c.varies for c in children))
    raise TypeError(f"not an expression node: {node!r}")


def _children(node: Node) -> tuple[Node, ...]:
    if isinstance(node, Compare):
        return (node.left, node.right)
    if isinstance(node, Not):
        return (node.operand,)
    return node.operands


def _chain(node: Binary, lookup: Lookup) -> Measure:
    first, chain = left_spine(node)
    value = _measure(first, lookup)
    family: str | None = None
    operands: list[Measure] = []
    for link in chain:
        right = _measure(link.right, lookup)
        link_family = _FAMILY.get(link.op)
        if link_family is None:  # a power ends any run
            if operands:
                value = _combine(family, operands)
                operands, family = [], None
            value = _power(value, right)
            continue
        if link_family != family:
            if operands:
                value = _combine(family, operands)
            family, operands = link_family, [value]
        operands.append(_inverse(right) if link.op == "/" else right)
    return _combine(family, operands) if operands else value


def _inverse(m: Measure) -> Measure:
    """``b`` as the factor ``b**-1`` of a quotient."""
    return _power(m, LEAF)


def _flattened(family: str, m: Measure) -> tuple[int, int, int, int]:
    """(operands, size, varying operands, their derivative) that ``m`` contributes to a ``family`` run."""
    if m.family == family:
        return m.operands, m.operand_size, m.varying, m.varying_derivative
    return 1, m.size, int(m.varies), m.derivative if m.varies else 0


def _combine(family: str, parts: list[Measure]) -> Measure:
    """One flat sum or product of ``parts`` (each flattened into it if of the same family)."""
    count = size = varying = varying_derivative = 0
    depth = 1
    for part in parts:
        c, s, v, d = _flattened(family, part)
        count, size, varying = count + c, _cap(size + s), varying + v
        varying_derivative = _cap(varying_derivative + d)
        depth = max(depth, part.depth if part.family == family else part.depth + 1)
    if varying == 0:
        derivative = 1
    elif family == SUM:
        derivative = _cap(varying_derivative + varying)
    else:  # product rule: each varying factor's derivative times all the other factors
        derivative = _cap(varying_derivative + varying * (size + count))
    return Measure(
        size=_cap(size + count - 1),
        derivative=derivative,
        depth=depth,
        varies=varying > 0,
        family=family,
        operands=count,
        operand_size=size,
        varying=varying,
        varying_derivative=varying_derivative,
    )


def _power(base: Measure, exponent: Measure) -> Measure:
    varies = base.varies or exponent.varies
    size = _cap(base.size + exponent.size + 1)
    # d(a**b) = b*a**(b-1)*a' + log(a)*a**b*b': two copies of a and b around their derivatives.
    derivative = _cap(base.derivative + exponent.derivative + 2 * size + 4) if varies else 1
    return Measure(size, derivative, 1 + max(base.depth, exponent.depth), varies)


def _call(function: str, args: list[Measure]) -> Measure:
    varies = any(a.varies for a in args)
    total = sum(a.size for a in args)
    depth = 1 + max(a.depth for a in args)
    derivatives = sum(a.derivative for a in args if a.varies)
    if function not in _PIECEWISE:
        size = _cap(1 + total)
        # f(g)' = f'(g)*g': f'(g) repeats g (sqrt(1 - g**2) for asin), once per argument.
        derivative = _cap(derivatives + len(args) * (2 * size + 6)) if varies else 1
        return Measure(size, derivative, depth, varies)
    n = len(args)
    if function == "abs":  # Piecewise((x, x >= 0), (-x, True))
        size = 3 * total + 5
    elif function == "sign":  # Piecewise((-1, x < 0), (1, x > 0), (0, True))
        size = 2 * total + 7
    elif function == "where":  # Piecewise((a, c), (b, True))
        size = total + 2
    else:  # min, max: branch i holds argument i and its comparisons with every later argument
        size = total + (n - 1) * total + n * (n - 1) // 2 + 2 * n
    size = _cap(size)
    # A Piecewise differentiates branch by branch and keeps its conditions.
    derivative = _cap(size + derivatives) if varies else 1
    return Measure(size, derivative, depth + 1, varies)


def names_by_weight(expression: Expression, weight: Callable[[str], int]) -> Iterator[tuple[str, int]]:
    """The names of ``expression`` with how often each is used, heaviest first (``weight`` × uses)."""
    from .tree import walk

    uses: dict[str, int] = {}
    for node in walk(expression.root):
        if isinstance(node, Name) and node.id in expression.names:
            uses[node.id] = uses.get(node.id, 0) + 1
    ranked = sorted(uses.items(), key=lambda item: -_cap(weight(item[0]) * item[1]))
    yield from ranked
