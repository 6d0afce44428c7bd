"""The expression parser: what it accepts, and for what it refuses, the message, place and hint.

The refusals are a catalogue kept as data (text, message, offset, length,
hint) walked by one test, so that adding a refused construct is one line.
"""

from __future__ import annotations

import pytest

from mechc.errors import MechcError
from mechc.expr import (
    Binary,
    Call,
    Compare,
    ExpressionError,
    Logical,
    Name,
    Not,
    Number,
    Unary,
    parse_expression,
    walk,
)
from mechc.expr.limits import MAX_DEPTH, MAX_NUMBER_LENGTH

NAMES = frozenset({"theta", "theta_dot", "m", "g", "l", "x", "y", "z", "v"})


def parse(text, **options):
    return parse_expression(text, names=NAMES, **options)


# (text, message fragment, offset, length, hint fragment or None)
REFUSALS = [
    ("os.system(1)", "attribute access `os.system`", 0, 9, None),
    ("x.real", "attribute access `x.real`", 0, 6, None),
    ("x[0]", "subscripts `x[0]`", 0, 4, None),
    ("foo(x)", "unknown function `foo`", 0, 3, "the functions are sin, cos"),
    ("sinn(x)", "unknown function `sinn`", 0, 4, "did you mean `sin`?"),
    ("sin(x)(y)", "only the built-in functions can be called", 0, 6, "sin(x)"),
    ("sin(x=1)", "keyword arguments are not supported", 4, 3, "by position"),
    ("max(*x)", "`*` unpacking", 4, 2, None),
    ("max(**x)", "`**` unpacking", 4, 3, None),
    ("lambda: 0", "`lambda` is not allowed", 0, 9, "definitions"),
    ("[x for x in y]", "list comprehensions", 0, 14, None),
    ("{x for x in y}", "set comprehensions", 0, 14, None),
    ("{x: y for x in y}", "dict comprehensions", 0, 17, None),
    ("(x for x in y)", "generator expressions", 0, 14, None),
    ("[x, y]", "lists", 0, 6, "(...)"),
    ("{x}", "sets", 0, 3, None),
    ("{x: 1}", "dicts", 0, 6, None),
    ("x, y", "tuples are not allowed", 0, 4, "atan2(y, x)"),
    ("'s'", "strings are not allowed", 0, 3, None),
    ("x + b'\\x00'", "strings are not allowed", 4, 7, None),
    ("f'{x}'", "f-strings are not allowed", 0, 6, None),
    ("x if y > 0 else z", "`... if ... else ...`", 0, 17, "where(condition, value_if_true, value_"),
    ("x ^ 2", "`^` is not a power operator", 2, 1, "use `**` for powers"),
    ("x // 2", "floor division `//`", 2, 2, "use `/`"),
    ("x % 2", "remainder operator `%`", 2, 1, None),
    ("x @ y", "matrix multiplication `@`", 2, 1, None),
    ("(x) & (y)", "bitwise `&`", 4, 1, "`and`"),
    ("x | y", "bitwise `|`", 2, 1, "`or`"),
    ("x << 1", "bit shift `<<`", 2, 2, None),
    ("x + ~y", "bitwise `~`", 4, 1, "`not`"),
    ("(y := 1)", "assignment expressions `:=`", 1, 6, None),
    ("x = 1", "`=` (assignment)", 0, 5, "`==`"),
    ("await x", "`await`", 0, 7, None),
    ("(yield x)", "`yield`", 1, 7, None),
    ("x < y", "comparison is only allowed as the condition of `where", 0, 5, "put it inside `where(...)`"),
    ("1 + (x == y)", "comparison is only allowed", 5, 6, "where(...)"),
    ("not x", "comparison is only allowed", 0, 5, None),
    ("x and y", "comparison is only allowed", 0, 7, None),
    ("where(x < 1, x < 2, 0)", "comparison is only allowed", 13, 5, None),
    ("where(x, 1, 2)", "expected a condition such as `x > 0`", 6, 1, "compare it"),
    ("where(x > 0 and y, 1, 2)", "expected a condition", 16, 1, None),
    ("where(x is y, 1, 2)", "`is` is not supported", 8, 2, "use `==`"),
    ("where(x is not y, 1, 2)", "`is not` is not supported", 8, 6, "use `!=`"),
    ("where(x in y, 1, 2)", "`in` is not supported", 8, 2, None),
    ("thta", "unknown name `thta`", 0, 4, "did you mean `theta`?"),
    ("m*g*l*(1 - cos(thta))", "unknown name `thta`", 15, 4, "did you mean `theta`?"),
    ("theta_dto**2", "unknown name `theta_dto`", 0, 9, "did you mean `theta_dot`?"),
    ("__import__", "unknown name `__import__`", 0, 10, None),
    ("sin + 1", "`sin` is a function; call it", 0, 3, "`sin(x)`"),
    ("m(x + 1)", "`m` is not a function", 0, 1, "`m*(...)`"),
    ("pi(2)", "`pi` is not a function", 0, 2, None),
    ("atan2(x)", "`atan2` takes 2 arguments, got 1", 0, 8, None),
    ("sin(x, y)", "`sin` takes 1 argument, got 2", 0, 9, None),
    ("exp()", "`exp` takes 1 argument, got 0", 0, 5, None),
    ("min(x)", "`min` takes at least 2 arguments, got 1", 0, 6, None),
    ("max()", "`max` takes at least 2 arguments, got 0", 0, 5, None),
    ("where(x > 0, 1)", "`where` takes 3 arguments, got 2", 0, 15, "value_if_true"),
    ("True", "`True` is not a number", 0, 4, None),
    ("x * None", "`None` is not a number", 4, 4, None),
    ("1 + 2j", "complex numbers", 4, 2, None),
    ("...", "`...` is not allowed", 0, 3, None),
    ("2 * 1e400", "the number `1e400` is not a finite float", 4, 5, None),
    ("1" * (MAX_NUMBER_LENGTH + 1), f"longer than {MAX_NUMBER_LENGTH}", 0, MAX_NUMBER_LENGTH + 1, None),
    ("9**9**9", "the exponent `9**9` is 387420489", 3, 4, None),
    ("x**65", "the exponent `65` is 65", 3, 2, None),
    ("x**-65", "the exponent `-65` is -65", 3, 3, None),
    ("x**(64 + pi)", "the exponent `64 + pi`", 4, 7, None),
    ("x**(1/0)", "the exponent `1/0` cannot be used: it divides by zero", 4, 3, None),
    ("x**log(-1)", "it is not a real number", 3, 7, None),
    ("(9**64)**64", "the constant `(9**64)**64` cannot be used: it is too large", 0, 11, None),
    ("(-8)**(1/3)", "the constant `(-8)**(1/3)` cannot be used: it is not a real number", 0, 11, None),
    ("x +", "the expression ends too early", 3, 1, "complete"),
    ("x +\n", "the expression ends too early", 4, 1, None),
    ("2 x", "two values side by side without an operator", 0, 3, "`*` to multiply"),
    ("2x", "a number runs into a name", 0, 1, "`*` to multiply"),
    ("x $ y", "syntax error: invalid syntax", 2, 1, None),
    ("import os", "syntax error", 0, 6, None),
    ("x…y", "syntax error: invalid character '…'", 1, 1, None),
    ("((x)", "`(` is never closed", 0, 1, "add `)`"),
    ("x)", "unmatched `)`", 1, 1, None),
    ("(x]", "`]` does not match the `(`", 2, 1, "close it with `)`"),
    ("", "the expression is empty", 0, 0, None),
    ("  \n ", "the expression is empty", 0, 4, None),
    ("# nothing", "the expression is empty", 0, 9, None),
    ("x\0", "NUL character", 1, 1, None),
    ("θ", "unknown name `θ`: names must be ASCII", 0, 1, "write `theta`"),
    ("x + ωθ", "unknown name `ωθ`", 4, 2, "write `omegatheta`"),
    ("sin(ｔ)", "unknown name `ｔ`", 4, 1, "ASCII"),  # fullwidth t, which Python reads as t
    ("θ(x)", "unknown name `θ`", 0, 1, None),
    ("-" * MAX_DEPTH + "x", f"nested more than {MAX_DEPTH} deep", MAX_DEPTH, 1, "definitions"),
    ("(" * (MAX_DEPTH + 1) + "x" + ")" * (MAX_DEPTH + 1), f"more than {MAX_DEPTH} deep", MAX_DEPTH, 1, None),
]


@pytest.mark.parametrize(
    ("text", "message", "offset", "length", "hint"), REFUSALS, ids=[r[0][:30] for r in REFUSALS]
)
def test_refusal_catalogue(text, message, offset, length, hint):
    with pytest.raises(ExpressionError) as caught:
        parse(text)
    error = caught.value
    assert message in error.message
    assert (error.offset, error.length) == (offset, length), text[error.offset : error.offset + error.length]
    if hint is None:
        return
    assert error.hint is not None and hint in error.hint


def test_expression_error_is_a_mechc_value_error():
    with pytest.raises(MechcError):
        parse("thta")
    with pytest.raises(ValueError):
        parse("thta")


def test_tree_of_arithmetic_follows_python_precedence():
    expression = parse("-m*g*l*(1 - cos(theta)) + 0.5*m*l**2*theta_dot**2")
    half = Number(0.5, "0.5")
    kinetic = Binary(
        "*",
        Binary("*", Binary("*", half, Name("m")), Binary("**", Name("l"), Number(2.0, "2"))),
        Binary("**", Name("theta_dot"), Number(2.0, "2")),
    )
    cos = Call("cos", (Name("theta"),))
    potential = Binary(
        "*",
        Binary("*", Binary("*", Unary("-", Name("m")), Name("g")), Name("l")),
        Binary("-", Number(1.0, "1"), cos),
    )
    assert expression.root == Binary("+", potential, kinetic)
    assert expression.names == {"m", "g", "l", "theta", "theta_dot"}


def test_names_include_t_but_not_the_constants():
    assert parse("pi * e * t + x").names == {"t", "x"}
    assert parse("2").names == frozenset()


def test_a_declared_name_shadows_a_constant():
    expression = parse_expression("e * 2", names={"e"})
    assert expression.names == {"e"}


def test_node_positions_point_into_the_text():
    text = "m*g + sin(theta)"
    expression = parse(text)
    spans = {text[n.offset : n.offset + n.length] for n in walk(expression.root)}
    assert spans == {"m*g + sin(theta)", "m*g", "m", "g", "sin(theta)", "theta"}


def test_positions_in_multi_line_text():
    text = "m*g*l\n  * (1 - cos(thta))"
    with pytest.raises(ExpressionError) as caught:
        parse(text)
    assert text[caught.value.offset :].startswith("thta")
    for newline in ("\r\n", "\r"):
        with pytest.raises(ExpressionError) as caught:
            parse(f"x +{newline}  thta")
        assert caught.value.offset == 5 + len(newline)


def test_positions_after_non_ascii_characters_count_characters_not_bytes():
    # A comment may hold any character; the offset counts characters.
    text = "x  # θ = ω\n  + thta"
    with pytest.raises(ExpressionError) as caught:
        parse(text)
    assert caught.value.offset == text.index("thta")
    text = "x + sin(θ) + ω"
    with pytest.raises(ExpressionError) as caught:
        parse(text)
    assert (caught.value.offset, caught.value.length) == (8, 1)


def test_comparisons_inside_where():
    expression = parse("where(x > 0 and not y <= 1 or z == 2, x, -x)")
    condition = expression.root.args[0]
    assert condition == Logical(
        "or",
        (
            Logical(
                "and",
                (Compare(">", Name("x"), Number(0.0, "0")), Not(Compare("<=", Name("y"), Number(1.0, "1")))),
            ),
            Compare("==", Name("z"), Number(2.0, "2")),
        ),
    )
    assert not expression.is_condition


def test_chained_comparison_is_split_into_and():
    condition = parse("where(0 < x <= 1, x, 0)").root.args[0]
    first, second = Compare("<", Number(0.0, "0"), Name("x")), Compare("<=", Name("x"), Number(1.0, "1"))
    assert condition == Logical("and", (first, second))
    assert [(c.offset, c.length) for c in condition.operands] == [(6, 5), (10, 6)]


def test_allow_comparisons_accepts_a_condition_as_the_whole_expression():
    expression = parse("x > 0 and v < 0", allow_comparisons=True)
    assert expression.is_condition
    assert parse("x - 1", allow_comparisons=True).root == Binary("-", Name("x"), Number(1.0, "1"))
    with pytest.raises(ExpressionError, match="a condition cannot be used as a number"):
        parse("(x > 0) * 2", allow_comparisons=True)


@pytest.mark.parametrize(
    ("text", "exact", "value"),
    [
        ("0.1", "0.1", 0.1),
        ("1_000", "1000", 1000.0),
        ("1_0.5e-3", "10.5e-3", 0.0105),
        ("0x1f", "31", 31.0),
        ("1.", "1.", 1.0),
        (".5", ".5", 0.5),
        ("2E3", "2E3", 2000.0),
    ],
)
def test_numbers_keep_their_exact_spelling(text, exact, value):
    root = parse(text).root
    assert root == Number(value, exact)


@pytest.mark.parametrize(("value", "text"), [(0.1, "0.1"), (3, "3"), (-2.5, "-2.5"), (1e-07, "1e-07")])
def test_yaml_numbers_are_read_from_their_repr(value, text):
    expression = parse(value)
    assert expression.text == text


@pytest.mark.parametrize(
    ("value", "message"),
    [(True, "got bool"), (None, "got nothing"), ([1], "got list"), (float("inf"), "not finite")],
)
def test_yaml_values_that_are_not_expressions(value, message):
    with pytest.raises(ExpressionError, match=message):
        parse(value)


def test_constant_exponents_within_the_limit_are_accepted():
    assert parse("x**64 + x**-64 + x**(2**6) + 2.0**-64 + x**pi + x**(y**2)").names == {"x", "y"}


def test_long_flat_sums_are_accepted():
    text = " + ".join(f"x**{k % 5}" for k in range(2000))
    assert parse(text).names == {"x"}
