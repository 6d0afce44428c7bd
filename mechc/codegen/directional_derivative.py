"""The derivative of a straight-line program along a direction, in forward mode.

For named steps ``s_k = e_k(x, s_1..s_{k-1})`` and a result ``r``, the derivative along
ẋ = d is, by the chain rule, step by step:

    ṡ_k = Σ_{y ∈ vars(e_k)} ∂e_k/∂y · ẏ,    ṙ = Σ_{y ∈ vars(r)} ∂r/∂y · ẏ,

with ẏ = d_i for the state x_i, ṡ_j for an earlier step and 0 for parameters and time.
When each step is a few operations (the articulated-body recursion's, ``derive/
articulated_body.py``), so is each derivative step: O(n) for a chain of n bodies, where
differentiating the expanded expression costs as much as its O(n²) terms, again. (It does
not pay on the output of CSE, whose last steps are large: ∂e/∂y repeats e for every y.)
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import symengine as se

from ..system.internal_symbols import internal_symbol

_ZERO = se.Integer(0)


def forward_derivative(steps: Sequence[tuple], result, direction: Mapping) -> tuple[list[tuple], object]:
    """(derivative steps, ṙ): (symbol, expression) pairs to evaluate after ``steps``, in order,
    and the derivative of ``result`` along ``direction`` (state symbol -> its rate)."""
    rates = {symbol: rate for symbol, rate in direction.items() if rate != _ZERO}
    derivative_steps: list[tuple] = []
    for k, (symbol, expression) in enumerate(steps):
        rate = _along(expression, rates)
        if rate == _ZERO:
            continue
        if not (rate.is_Symbol or rate.is_Number):
            named = internal_symbol("forward_rate", str(k))
            derivative_steps.append((named, rate))
            rate = named
        rates[symbol] = rate
    return derivative_steps, _along(result, rates)


def _along(expression, rates: Mapping):
    """The derivative of ``expression`` along the rates, by the sum, product, power and chain
    rules node by node (linear in the size of the expression: a per-variable ∂e/∂y would repeat
    e.g. cos(θ₁ + … + θ_k) once for every θ in it)."""
    expression = expression if isinstance(expression, se.Basic) else se.Integer(int(expression))
    if expression.is_Symbol:
        return rates.get(expression, _ZERO)
    if expression.is_Number or not (expression.free_symbols & rates.keys()):
        return _ZERO
    args = expression.args
    if expression.is_Add:
        return se.Add(*[_along(a, rates) for a in args])
    if expression.is_Mul:
        terms = []
        for i, a in enumerate(args):
            rate = _along(a, rates)
            if rate != _ZERO:
                terms.append(se.Mul(rate, *(b for j, b in enumerate(args) if j != i)))
        return se.Add(*terms)
    if expression.is_Pow and args[1].is_Number:
        base, exponent = args
        return exponent * base ** (exponent - 1) * _along(base, rates)
    if len(args) == 1 and isinstance(expression, se.Function):  # f(u)' = f'(u) u'
        (argument,) = args
        placeholder = internal_symbol("forward_argument")
        outer = expression.xreplace({argument: placeholder}).diff(placeholder).xreplace({placeholder: argument})
        return outer * _along(argument, rates)
    variables = sorted((y for y in expression.free_symbols if y in rates), key=str)
    return se.Add(*[expression.diff(y) * rates[y] for y in variables])
