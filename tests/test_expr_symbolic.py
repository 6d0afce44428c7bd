"""The symengine builder and the float evaluator agree with each other and with ``math``.

Three implementations of every whitelisted operator and function are compared
at random points: Python's ``math`` (the reference), ``evaluate`` over the
tree, and the symengine object from ``to_symengine`` with floats substituted.
"""

from __future__ import annotations

import math

import pytest
import symengine
from hypothesis import given, settings
from hypothesis import strategies as st

from mechc.expr import evaluate, parse_expression, to_symengine

SYMBOLS = {name: symengine.Symbol(name) for name in ("x", "y", "z", "m", "v", "t")}
X = SYMBOLS["x"]
REL, ABS = 1e-9, 1e-12  # evaluation order differs between the three; a few ulps apart

REAL = st.floats(-10, 10, allow_nan=False)
SMALL = st.floats(-2, 2, allow_nan=False)
POSITIVE = st.floats(0.01, 10)
UNIT = st.floats(-1, 1)
ANGLE = st.floats(-1.5, 1.5)
NONZERO = st.one_of(st.floats(-10, -0.1), st.floats(0.1, 10))
GRID = st.sampled_from([-2.0, -1.0, -0.0, 0.0, 0.5, 1.0, 2.0])  # hits ties and zeros
# Conditions compare variables with variables, or use literals off the grid:
# symengine 0.15 finds a substituted float and an equal exact number (2.0 and
# 2) neither <=, >= nor ==.  Generated code compares floats and is unaffected.

# (text, math reference of (x, y, z), strategies for x, y, z)
CASES = [
    ("x + y", lambda x, y, z: x + y, REAL, REAL, REAL),
    ("x - y", lambda x, y, z: x - y, REAL, REAL, REAL),
    ("x * y", lambda x, y, z: x * y, REAL, REAL, REAL),
    ("x / y", lambda x, y, z: x / y, REAL, NONZERO, REAL),
    ("x ** y", lambda x, y, z: x**y, POSITIVE, st.floats(-3, 3), REAL),
    ("x ** 3 - x ** -2", lambda x, y, z: x**3 - x**-2, NONZERO, REAL, REAL),
    ("2 ** x * x ** 0.5", lambda x, y, z: 2**x * x**0.5, POSITIVE, REAL, REAL),
    ("-x + +y", lambda x, y, z: -x + +y, REAL, REAL, REAL),
    ("0.1 * x + 1e-3 * y + 2.5e3", lambda x, y, z: 0.1 * x + 1e-3 * y + 2.5e3, REAL, REAL, REAL),
    ("sin(x)", lambda x, y, z: math.sin(x), REAL, REAL, REAL),
    ("cos(x)", lambda x, y, z: math.cos(x), REAL, REAL, REAL),
    ("tan(x)", lambda x, y, z: math.tan(x), ANGLE, REAL, REAL),
    ("asin(x)", lambda x, y, z: math.asin(x), UNIT, REAL, REAL),
    ("acos(x)", lambda x, y, z: math.acos(x), UNIT, REAL, REAL),
    ("atan(x)", lambda x, y, z: math.atan(x), REAL, REAL, REAL),
    ("atan2(y, x)", lambda x, y, z: math.atan2(y, x), NONZERO, REAL, REAL),
    ("sinh(x)", lambda x, y, z: math.sinh(x), REAL, REAL, REAL),
    ("cosh(x)", lambda x, y, z: math.cosh(x), REAL, REAL, REAL),
    ("tanh(x)", lambda x, y, z: math.tanh(x), REAL, REAL, REAL),
    ("exp(x)", lambda x, y, z: math.exp(x), REAL, REAL, REAL),
    ("log(x)", lambda x, y, z: math.log(x), POSITIVE, REAL, REAL),
    ("sqrt(x)", lambda x, y, z: math.sqrt(x), POSITIVE, REAL, REAL),
    ("abs(x)", lambda x, y, z: abs(x), st.one_of(REAL, GRID), REAL, REAL),
    ("sign(x)", lambda x, y, z: (x > 0) - (x < 0), st.one_of(REAL, GRID), REAL, REAL),
    ("min(x, y)", lambda x, y, z: min(x, y), GRID, GRID, REAL),
    ("max(x, y)", lambda x, y, z: max(x, y), REAL, REAL, REAL),
    ("min(x, y, z)", lambda x, y, z: min(x, y, z), st.one_of(REAL, GRID), GRID, REAL),
    ("max(x, y, z)", lambda x, y, z: max(x, y, z), GRID, st.one_of(REAL, GRID), GRID),
    ("where(x > y, x, y)", lambda x, y, z: x if x > y else y, GRID, GRID, REAL),
    ("where(x >= y, 1, 2)", lambda x, y, z: 1 if x >= y else 2, GRID, GRID, REAL),
    ("where(x < y, 1, 2)", lambda x, y, z: 1 if x < y else 2, GRID, GRID, REAL),
    ("where(x <= y, 1, 2)", lambda x, y, z: 1 if x <= y else 2, GRID, GRID, REAL),
    ("where(x != y, 1, 2)", lambda x, y, z: 1 if x != y else 2, GRID, GRID, REAL),
    ("where(x == y, 1, 2)", lambda x, y, z: 1 if x == y else 2, GRID, GRID, REAL),
    (
        "where(x > 0.25 and not y < 0.75 or z == y, 1, 2)",
        lambda x, y, z: 1 if x > 0.25 and not y < 0.75 or z == y else 2,
        GRID,
        GRID,
        GRID,
    ),
    ("where(x < y < z, x, z)", lambda x, y, z: x if x < y < z else z, GRID, GRID, GRID),
    ("where(x > 0, sqrt(x), 0)", lambda x, y, z: math.sqrt(x) if x > 0 else 0, REAL, REAL, REAL),
    ("pi * x + e", lambda x, y, z: math.pi * x + math.e, REAL, REAL, REAL),
]


def _three_ways(text, values):
    expression = parse_expression(text, names={"x", "y", "z"})
    built = to_symengine(expression, SYMBOLS)
    substituted = built.subs({SYMBOLS[name]: value for name, value in values.items()})
    return evaluate(expression, values), float(substituted)


@pytest.mark.parametrize(
    ("text", "reference", "xs", "ys", "zs"), CASES, ids=[case[0] for case in CASES]
)
@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_symengine_evaluate_and_math_agree(text, reference, xs, ys, zs, data):
    values = {"x": data.draw(xs, "x"), "y": data.draw(ys, "y"), "z": data.draw(zs, "z")}
    expected = reference(values["x"], values["y"], values["z"])
    evaluated, symbolic = _three_ways(text, values)
    assert math.isclose(evaluated, expected, rel_tol=REL, abs_tol=ABS)
    assert math.isclose(symbolic, expected, rel_tol=REL, abs_tol=ABS)


# A random tree is a pair (text, reference) where reference maps values to a float.
def _combine(template, function):
    """Join child trees: ``template`` formats their texts, ``function`` their values."""

    def join(children):
        text = template.format(*(child[0] for child in children))
        return text, lambda v: function(v, *(child[1](v) for child in children))

    return join


def _extend(trees):
    pairs = st.tuples(trees, trees)
    unary = {"sin": math.sin, "cos": math.cos, "atan": math.atan, "tanh": math.tanh, "abs": abs}
    calls = [
        st.tuples(trees).map(_combine(name + "({})", lambda v, a, f=function: f(a)))
        for name, function in unary.items()
    ]
    return st.one_of(
        pairs.map(_combine("({} + {})", lambda v, a, b: a + b)),
        pairs.map(_combine("({} - {})", lambda v, a, b: a - b)),
        pairs.map(_combine("({} * {})", lambda v, a, b: a * b)),
        pairs.map(_combine("min({}, {})", lambda v, a, b: min(a, b))),
        pairs.map(_combine("max({}, {})", lambda v, a, b: max(a, b))),
        # Conditions and sign look at leaves only: a tie decided by rounding would differ.
        pairs.map(_combine("where(x < y, {}, {})", lambda v, a, b: a if v["x"] < v["y"] else b)),
        st.tuples(trees).map(_combine("sign(y) * {}", lambda v, a: ((v["y"] > 0) - (v["y"] < 0)) * a)),
        *calls,
    )


_LEAVES = st.sampled_from([("x", lambda v: v["x"]), ("y", lambda v: v["y"]), ("0.5", lambda v: 0.5)])
TREES = st.recursive(_LEAVES, _extend, max_leaves=10)


@settings(max_examples=200, deadline=None)
@given(tree=TREES, x=st.one_of(SMALL, GRID), y=st.one_of(SMALL, GRID))
def test_random_compositions_agree(tree, x, y):
    text, reference = tree
    evaluated, symbolic = _three_ways(text, {"x": x, "y": y, "z": 0.0})
    expected = reference({"x": x, "y": y})
    assert math.isclose(evaluated, expected, rel_tol=REL, abs_tol=1e-9)
    assert math.isclose(symbolic, expected, rel_tol=REL, abs_tol=1e-9)


def _build(text, names=("x", "y", "z", "m", "v", "t")):
    return to_symengine(parse_expression(text, names=set(names)), SYMBOLS)


def test_decimal_literals_are_exact_rationals():
    m, v = SYMBOLS["m"], SYMBOLS["v"]
    assert _build("0.5*m*v**2") == m * v**2 / 2
    assert _build("0.1") == symengine.Rational(1, 10)
    assert _build("1e-3") == symengine.Rational(1, 1000)
    assert _build("0.1 + 0.2") == symengine.Rational(3, 10)
    assert isinstance(_build("2.5e3"), symengine.Integer) and _build("2.5e3") == 2500
    assert to_symengine(parse_expression(0.1, names=()), {}) == symengine.Rational(1, 10)


def test_constants_and_time():
    assert _build("pi + e") == symengine.pi + symengine.E
    assert _build("t * x") == SYMBOLS["t"] * X
    shadowing = parse_expression("e * x", names={"e", "x"})
    assert to_symengine(shadowing, {"e": SYMBOLS["m"], "x": X}) == SYMBOLS["m"] * X


def test_a_missing_symbol_is_a_key_error():
    with pytest.raises(KeyError):
        to_symengine(parse_expression("x + y", names={"x", "y"}), {"x": X})


def test_conditions_build_to_symengine_booleans():
    expression = parse_expression("x > 0 and not y < 1", names={"x", "y"}, allow_comparisons=True)
    condition = to_symengine(expression, SYMBOLS)
    for x, y in [(1.0, 2.0), (1.0, 0.0), (-1.0, 2.0)]:
        assert bool(condition.subs({X: x, SYMBOLS["y"]: y})) == evaluate(expression, {"x": x, "y": y})


PIECEWISE = [
    "abs(x)",
    "sign(x)",
    "min(x, y)",
    "max(x, y, x**2)",
    "where(x > 0, x**2, -x)",
    "abs(sin(x)) * sign(x - 1) + max(min(x, 1), -1)",
    "where(abs(x) < 1 or x > y, exp(-x), sqrt(1 + x**2))",
]


@pytest.mark.parametrize("text", PIECEWISE)
def test_derivatives_of_piecewise_functions_leave_no_derivative(text):
    built = _build(text)
    derivative = built.diff(X)
    assert not derivative.atoms(symengine.Derivative), derivative
    assert not derivative.diff(X).atoms(symengine.Derivative)
    step = 1e-6
    for x, y in [(0.3, 0.7), (-1.7, 0.2), (2.5, -3.0)]:  # away from every kink
        at = {SYMBOLS["y"]: y}
        above, below = (float(built.subs({X: x + h, **at})) for h in (step, -step))
        difference = (above - below) / (2 * step)
        assert math.isclose(float(derivative.subs({X: x, **at})), difference, rel_tol=1e-6, abs_tol=1e-6)
