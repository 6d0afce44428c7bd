"""Expressions that are not finite reals: refused where they are written, or while generating code.

Constant parts are refused at validation with the column of the innermost offending part;
parts of parameters are evaluated at the default values; whatever symengine still produces
(complex infinity from ``1/(x - x)``, NaN, ±oo, ``I``) is a ModelError while generating code,
never a traceback, never a module that does not compile, and never a module in the cache.
"""

from __future__ import annotations

import math

import pytest
import symengine as se

from mechc.errors import ModelError
from mechc.schema import validate
from mechc.source import load_source_text

PENDULUM = """\
mechc: 1
name: pendulum
parameters:
  m: 1.0
  l: 1.0
  g: 9.81
  c: 0.0
coordinates:
  theta: {{initial: 0.5, rate: 0.0}}
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta)) + {extra}
simulate: {{duration: 0.1, dt: 0.01}}
"""
LINE, PREFIX = 12, "  potential: m*g*l*(1 - cos(theta)) + "


def _model(extra: str):
    return validate(load_source_text(PENDULUM.format(extra=extra), file="p.yaml"))


def _refusal(extra: str):
    with pytest.raises(ModelError) as raised:
        _model(extra)
    (diagnostic,) = raised.value.diagnostics
    return diagnostic


@pytest.mark.parametrize(
    "extra, offending, reason",
    [
        ("log(0)", "log(0)", "logarithm of zero"),
        ("tan(pi/2)", "tan(pi/2)", "pole of `tan`"),
        ("tan(3*pi/2)*theta", "tan(3*pi/2)", "pole of `tan`"),
        ("sqrt(-1)", "sqrt(-1)", "not a real number"),
        ("acos(2)", "acos(2)", "not a real number"),
        ("asin(2)*theta", "asin(2)", "not a real number"),
        ("1e300*1e300", "1e300*1e300", "beyond the float range"),
        ("exp(1000)", "exp(1000)", "beyond the float range"),
        ("0/0", "0/0", "divides by zero"),
        ("1/0", "1/0", "divides by zero"),
        ("theta/0", "theta/0", "divides by zero"),
        ("log(0)*theta", "log(0)", "logarithm of zero"),  # the innermost part, not the product
        ("1/cos(pi/2)", "1/cos(pi/2)", "which is zero"),  # cos(pi/2) is 0 exactly for symengine
        ("log(sin(pi))", "log(sin(pi))", "logarithm of zero"),
        ("1/(exp(0) - 1)", "1/(exp(0) - 1)", "which is zero"),
        ("atan2(0, 0)", "atan2(0, 0)", "undefined"),
        ("theta*1e300*1e300", "theta*1e300*1e300", "beyond the float range"),  # symengine: 1e600*theta
        ("where(theta > 0, log(0), 1)", "log(0)", "logarithm of zero"),  # folded in either branch
        ("(2e300*theta)*(3e300*theta)", "(2e300*theta)*(3e300*theta)", "beyond the float range"),  # 6e600*theta**2
        ("0**theta", "0**theta", "logarithm of zero"),  # its derivative
        ("(-10)**theta", "(-10)**theta", "logarithm of a negative number"),
    ],
)
def test_a_non_finite_constant_is_refused_where_it_is_written(extra, offending, reason):
    diagnostic = _refusal(extra)
    assert f"`{offending}`" in diagnostic.message and reason in diagnostic.message
    assert diagnostic.span.line == LINE
    assert diagnostic.span.column == len(PREFIX) + extra.index(offending) + 1
    assert diagnostic.span.length == len(offending)


@pytest.mark.parametrize(
    "extra",
    [
        "1/(1 - 0.9999999999999999)",  # exactly 1e16: literals are exact rationals
        "tan(pi/4) + log(e) + acos(-1) + asin(1)",
        "tan(pi/2 + 1e-10)",
        "sqrt(0) + 0**0.5 + (-2)**2 + (-pi)**3",
        "1e-300*1e-300*theta",  # tiny, not infinite
        "exp(709)",
        "where(m > 1, log(m - 1), 0)",  # the branch the defaults take is finite
        "where(c > 0, 1/c, 0)",
        "1e300*1e300/1e300",
    ],
)
def test_finite_constants_are_accepted(extra):
    _model(extra)


def test_a_part_of_parameters_is_checked_at_the_default_values():
    diagnostic = _refusal("log(m - 1)*theta")
    assert "`log(m - 1)` is the logarithm of zero at the default parameter values (m = 1)" in diagnostic.message
    assert diagnostic.span.column == len(PREFIX) + 1
    assert "where(" in diagnostic.hint
    message = _refusal("theta/c").message
    assert "`theta/c` divides by `c`, which is zero at the default parameter values (c = 0)" in message
    assert "(c = 0)" in _refusal("where(theta > 0, 1/c, 0)").message  # a state decides: either branch runs


def test_a_definition_is_reported_once_where_it_is_defined():
    text = PENDULUM.format(extra="bad + bad*theta")
    text = text.replace("lagrangian:", "definitions:\n  bad: log(pi - pi)\nlagrangian:")
    with pytest.raises(ModelError) as raised:
        validate(load_source_text(text, file="p.yaml"))
    (diagnostic,) = raised.value.diagnostics
    assert (diagnostic.span.line, diagnostic.span.column) == (11, 8)  # `  bad: log(pi - pi)`
    assert "`log(pi - pi)` is the logarithm of zero" in diagnostic.message


# -- code generation -----------------------------------------------------------------------------


def _printed(expr):
    from mechc.codegen.printer import PythonPrinter
    from mechc.codegen.statement_bounds import bounded_statements

    x = se.Symbol("x")
    statements, (result,) = bounded_statements(*se.cse([expr]))
    names = {x: "x"}
    printer = PythonPrinter(names)
    lines = []
    for k, (symbol, value) in enumerate(statements):
        names[symbol] = f"_c{k}"
        lines.append(f"_c{k} = {printer(value)}")
    return "\n".join(lines + [f"result = {printer(result)}"])


@pytest.mark.parametrize(
    "value, words",
    [
        (se.zoo, "complex infinity"),
        (se.nan, "undefined value"),
        (se.oo, "infinite value"),
        (-se.oo, "infinite value"),
        (se.I, "complex number"),
        (se.sqrt(-2), "complex number"),
        (se.Integer(2) + 3 * se.I, "complex number"),
        (se.acos(2), "complex number"),  # float() of it is a silent NaN
        (se.log(-1), "complex number"),
        (se.Integer(10) ** 400, "beyond the float range"),
    ],
)
def test_the_printer_refuses_every_value_that_is_not_a_finite_real(value, words):
    x = se.Symbol("x")
    for expr in (value * x + 1, se.sin(x) ** value, se.Piecewise((value, se.Lt(x, 0)), (x, True))):
        with pytest.raises(ModelError) as raised:
            _printed(expr)
        message = raised.value.diagnostics[0].message
        assert message.startswith("while generating code: the equations contain") and words in message


def test_constants_print_as_correctly_rounded_floats():
    x = se.Symbol("x")
    source = _printed(se.sqrt(3) * x + se.pi)
    assert repr(math.sqrt(3)) in source and repr(math.pi) in source


def test_a_huge_exact_rational_prints_as_its_float():
    # symengine's own float() divides the rounded numerator by the rounded denominator: inf/inf.
    x = se.Symbol("x")
    assert "(-64.0 + x)" in _printed(x - 64 - se.Rational(49, 10**325))
    assert "1.7976931348623157e+308" in _printed(x + se.Rational(17976931348623157 * 10**293 + 1, 10))


def test_atan2_of_equal_arguments_differentiates_without_a_derivative_left():
    # symengine rewrites atan2(x, x) with its sign(x), whose derivative it leaves unevaluated.
    from mechc.codegen.generate import module_source
    from mechc.pipeline import derive_model

    source = module_source(derive_model(_model("atan2(theta, theta) + atan2(sin(2), sin(2))")), "digest")
    compile(source, "atan2.py", "exec")


def test_a_model_whose_equations_simplify_to_complex_infinity_is_refused_before_the_cache(tmp_path):
    from mechc.pipeline import compile_model

    path = tmp_path / "cancel.yaml"
    path.write_text(PENDULUM.format(extra="theta/(theta - theta)"))
    cache = tmp_path / "cache"
    with pytest.raises(ModelError) as raised:
        compile_model(path, cache_dir=cache)
    assert "complex infinity" in raised.value.format()
    assert not list(cache.glob("**/*.py")) if cache.exists() else True
