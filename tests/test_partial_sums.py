"""Running angle sums (codegen/partial_sums.py): θ₁ + … + θ_k named once per link, the same values."""

from __future__ import annotations

import symengine as se

from mechc.codegen.partial_sums import running_sums


def _evaluate(steps, values: dict) -> dict:
    known = dict(values)
    for symbol, expression in steps:
        known[symbol] = float(expression.xreplace({s: se.RealDouble(v) for s, v in known.items()}))
    return known


def test_each_sum_of_a_chain_is_the_previous_sum_plus_one_angle():
    angles = se.symbols("a0:6")
    steps = [(se.Dummy(f"s{k}"), se.cos(se.Add(*angles[: k + 1])) * se.sin(se.Add(*angles[: k + 1]))) for k in range(6)]
    rewritten = running_sums(steps)
    sums = [(s, e) for s, e in rewritten if (s, e) not in steps and e.is_Add]
    assert len(sums) == 4  # a0+a1+a2, ... a0+...+a5: sums of two terms stay as they are
    assert len(sums[0][1].args) == 3
    assert all(len(e.args) == 2 and sums[k][0] in e.args for k, (_, e) in enumerate(sums[1:]))
    # every function argument is a named sum, a symbol or a sum of two
    values = {a: 0.1 * (k + 1) + 0.37 for k, a in enumerate(angles)}
    before, after = _evaluate(steps, values), _evaluate(rewritten, values)
    for symbol, _ in steps:
        assert abs(before[symbol] - after[symbol]) <= 1e-15


def test_sums_that_are_not_chains_are_left_alone():
    a, b, c, x = se.symbols("a b c x")
    steps = [(se.Dummy("s0"), se.cos(a + 2 * b + c)), (se.Dummy("s1"), x * (a + b + c))]
    assert running_sums(steps) == steps
