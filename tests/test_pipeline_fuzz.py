"""Random expressions through the whole pipeline: a located ModelError or source that compiles, nothing else.

Expressions are random trees over the whitelisted grammar (numbers from 0 to the float limits,
declared names, ``t``, ``pi``, ``e``, ``+ - * / **``, unary minus, every function, ``where``),
inserted into the potential or the force of a pendulum. Each one must be refused by validation
with a located error, refused while deriving or generating code with a ModelError, or give a
module whose source Python compiles; a few of those are compiled and called with numba too.
The budget is bounded for CI: ``FUZZ_EXAMPLES`` examples, each within ``FUZZ_DEADLINE``.
"""

from __future__ import annotations

from datetime import timedelta

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mechc.errors import ModelError
from mechc.schema import validate
from mechc.source import load_source_text

FUZZ_EXAMPLES = 150
FUZZ_DEADLINE = timedelta(seconds=20)  # derive + source of one small model: ~0.1 s idle, far more under load

NUMBERS = ["0", "1", "2", "3", "0.5", "0.1", "10", "64", "100"]
NUMBERS += ["1e-300", "4.9e-324", "1e300", "1e308", "1.7976931348623157e308"]  # the float limits
CONFIGURATION = ["theta", "m", "l", "g", "t", "pi", "e"]
ONE_ARGUMENT = ["sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh"]
ONE_ARGUMENT += ["exp", "log", "sqrt", "abs", "sign"]
COMPARISONS = ["<", "<=", ">", ">=", "==", "!="]

MODEL = """\
mechc: 1
name: fuzzed
parameters: {{m: 1.0, l: 1.0, g: 9.81}}
coordinates:
  theta: {{initial: 0.5, rate: 0.1}}
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta)) + {potential}
forces:
  theta: {force}
simulate: {{duration: 0.1, dt: 0.01}}
"""


def expressions(names: list[str]) -> st.SearchStrategy[str]:
    """Random expression text over the grammar, with the given names."""
    leaves = st.one_of(st.sampled_from(NUMBERS), st.sampled_from(names))

    def extend(children: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
        return st.one_of(
            st.tuples(children, st.sampled_from(["+", "-", "*", "/", "**"]), children).map(
                lambda t: f"({t[0]} {t[1]} {t[2]})"
            ),
            st.lists(children, min_size=3, max_size=6).flatmap(
                lambda items: st.sampled_from([" + ", " * ", " - "]).map(lambda op: "(" + op.join(items) + ")")
            ),
            children.map(lambda c: f"(-{c})"),
            st.tuples(st.sampled_from(ONE_ARGUMENT), children).map(lambda t: f"{t[0]}({t[1]})"),
            st.tuples(st.sampled_from(["atan2", "min", "max"]), children, children).map(
                lambda t: f"{t[0]}({t[1]}, {t[2]})"
            ),
            st.tuples(children, st.sampled_from(COMPARISONS), children, children, children).map(
                lambda t: f"where({t[0]} {t[1]} {t[2]}, {t[3]}, {t[4]})"
            ),
        )

    return st.recursive(leaves, extend, max_leaves=14)


def _pipeline(potential: str, force: str):
    """The generated module source of the model, or the ModelError that refused it."""
    from mechc.codegen.generate import module_source
    from mechc.pipeline import derive_model

    text = MODEL.format(potential=potential, force=force)
    try:
        model = validate(load_source_text(text, file="fuzzed.yaml"))
    except ModelError as error:
        assert all(d.span is not None and d.span.line_text for d in error.diagnostics), error.format()
        return None, error
    try:
        return module_source(derive_model(model), "digest"), None
    except ModelError as error:  # while deriving or generating code: refused, never a crash
        assert error.diagnostics and all(d.message for d in error.diagnostics)
        return None, error


@settings(
    max_examples=FUZZ_EXAMPLES,
    deadline=FUZZ_DEADLINE,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
@given(
    placed=st.one_of(
        expressions(CONFIGURATION).map(lambda e: (e, "0")),
        expressions(CONFIGURATION + ["theta_dot"]).map(lambda e: ("0", e)),
    )
)
def test_every_expression_is_refused_with_a_model_error_or_compiles(placed):
    source, _ = _pipeline(*placed)
    if source is not None:
        compile(source, "fuzzed.py", "exec")


# A few expressions that validate, compiled and run by numba: the printed source is numba's too.
NUMBA_CASES = [
    ("where(theta > 1e300, 1e308, min(sin(theta), 0.5))", "-0.1*theta_dot*sign(theta_dot)"),
    ("sqrt(abs(theta) + 1e-300)*max(theta, -theta, 0.1)", "atan2(theta_dot, 1e-300)"),
    ("log(cosh(theta))*tanh(theta)**3 + exp(-1e300*theta**2)", "where(theta_dot != 0, theta_dot/abs(theta_dot), 0)"),
]


@pytest.mark.parametrize("index", range(len(NUMBA_CASES)))
def test_generated_kernels_compile_and_run_under_numba(index, tmp_path):
    from mechc.codegen.module_loader import load_generated_module

    source, error = _pipeline(*NUMBA_CASES[index])
    assert error is None, error.format()
    from mechc.codegen.native import ModelKernels

    kernels = ModelKernels(load_generated_module(source, cache_dir=tmp_path, module_name=f"fuzzed_numba_{index}"))
    dx = np.empty(2)
    assert kernels.rhs(0.0, np.array([0.5, 0.1]), np.array([1.0, 1.0, 9.81]), dx) == 0  # numba's machine code
    assert np.all(np.isfinite(dx))
