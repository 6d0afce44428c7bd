"""Size bombs spread over many small pieces get a located error; large real models stay below the budget.

The budget (``MECHC_MAX_EXPRESSION_SIZE``, default ``MAX_EXPRESSION_SIZE``) applies to each expression
with its definitions written out, to the estimate of its derivative and to the derived equations;
nesting written out is limited to ``MAX_NESTING``. Code generation splits what it prints so that
Python can always compile it.
"""

from __future__ import annotations

import pytest

from benchmarks.n_link_bodies import n_link_bodies_yaml
from benchmarks.n_link_pendulum import n_link_pendulum_yaml
from mechc.errors import MechcError, ModelError
from mechc.expr.limits import EXPRESSION_SIZE_VARIABLE, MAX_EXPRESSION_SIZE, MAX_NESTING
from mechc.schema import validate
from mechc.source import load_source_text

from .conftest import MODELS
from .test_articulated_body import _spatial_chain_yaml

# The largest real models must leave the budget this many times over: room to grow.
MARGIN = 4


def _pendulum(potential: str, definitions: list[tuple[str, str]] = ()) -> str:
    lines = ["mechc: 1", "name: bomb", "parameters: {m: 1.0, g: 9.81}", "coordinates:", "  theta: 0.5"]
    if definitions:
        lines += ["definitions:"] + [f"  {name}: {expression}" for name, expression in definitions]
    lines += ["lagrangian:", "  kinetic: 0.5*m*theta_dot**2", f"  potential: {potential}"]
    return "\n".join(lines + ["simulate: {duration: 0.1, dt: 0.01}"]) + "\n"


def _refused(text: str):
    with pytest.raises(ModelError) as raised:
        validate(load_source_text(text, file="bomb.yaml"))
    return raised.value.diagnostics


def test_thirty_definitions_that_square_each_other_are_refused_where_they_grow_too_large():
    squares = [("d1", "theta**2")] + [(f"d{k}", f"d{k - 1}*d{k - 1}") for k in range(2, 31)]
    (diagnostic,) = _refused(_pendulum("m*g*d30", squares))
    first = int(diagnostic.span.line_text.split(":")[0].strip()[1:])
    assert diagnostic.span.line == 6 + first and 2 < first < 30  # `  dK: ...` is line 6 + K
    assert f"the budget is {MAX_EXPRESSION_SIZE:,}" in diagnostic.message
    assert f"`d{first - 1}` (2 uses) -> `d{first - 2}` (2 uses)" in diagnostic.message  # the definitions involved
    assert EXPRESSION_SIZE_VARIABLE in diagnostic.hint


def test_five_thousand_chained_definitions_are_refused_at_the_nesting_limit_not_by_recursion():
    chain = [("d1", "theta")] + [(f"d{k}", f"sin(d{k - 1})") for k in range(2, 5001)]
    (diagnostic,) = _refused(_pendulum("m*g*d5000", chain))
    assert diagnostic.span.line == 6 + MAX_NESTING + 1  # d101, the first nested too deep
    assert f"nested {MAX_NESTING + 1} deep; the limit is {MAX_NESTING}" in diagnostic.message
    assert f"`d{MAX_NESTING}` -> `d{MAX_NESTING - 1}`" in diagnostic.message


def test_five_thousand_flat_chained_definitions_are_fine():
    chain = [("d1", "theta")] + [(f"d{k}", f"d{k - 1} + theta/{k}") for k in range(2, 5001)]
    model = validate(load_source_text(_pendulum("m*g*d5000", chain)))
    assert len(model.definitions) == 5000


def test_a_product_of_two_thousand_factors_is_refused_for_the_size_of_its_derivative():
    product = "*".join(f"(theta + {k})" for k in range(2000))
    (diagnostic,) = _refused(_pendulum("m*g*d1", [("d1", product)]))
    assert (diagnostic.span.line, diagnostic.span.column) == (7, 7)
    assert "the derivative of this expression would have about" in diagnostic.message
    assert "is a product of 2,000 varying factors" in diagnostic.message


def test_the_budget_is_raised_by_the_environment_not_by_the_model(monkeypatch):
    product = "*".join(f"(theta + {k})" for k in range(300))
    text = _pendulum("m*g*d1", [("d1", product)])
    assert _refused(text)
    monkeypatch.setenv(EXPRESSION_SIZE_VARIABLE, "10_000_000")
    validate(load_source_text(text))
    monkeypatch.setenv(EXPRESSION_SIZE_VARIABLE, "lots")
    with pytest.raises(MechcError, match=f"{EXPRESSION_SIZE_VARIABLE} must be a positive whole number"):
        validate(load_source_text(text))


def test_derived_equations_beyond_the_budget_are_refused_before_code_generation(monkeypatch, tmp_path):
    from mechc.pipeline import compile_model

    path = tmp_path / "chain.yaml"
    path.write_text(n_link_bodies_yaml(12))
    monkeypatch.setenv(EXPRESSION_SIZE_VARIABLE, "2000")  # validation passes: each expression is small
    with pytest.raises(ModelError) as raised:
        compile_model(path, cache_dir=tmp_path / "cache")
    (diagnostic,) = raised.value.diagnostics
    assert diagnostic.message.startswith("while deriving: the derived equations have more than 2,000 operations")
    # the parts the kernels evaluate: a tree's expanded M and f are not built for them (system/deferred.py)
    assert "the articulated-body recursion" in diagnostic.message and "the mass matrix" not in diagnostic.message
    assert diagnostic.span.line_text.startswith("bodies:")
    assert not (tmp_path / "cache").exists() or not list((tmp_path / "cache").glob("**/*.py"))


@pytest.mark.parametrize(
    "name, text",
    [
        ("n_link_bodies_20", n_link_bodies_yaml(20)),
        ("n_link_pendulum_20", n_link_pendulum_yaml(20)),
        ("spatial_chain_12", _spatial_chain_yaml(12)),
    ],
)
def test_large_real_models_stay_well_below_the_budget(name, text):
    from mechc.derive.size_budget import _parts, distinct_operations
    from mechc.pipeline import derive_model

    eom = derive_model(validate(load_source_text(text, file=f"{name}.yaml")))
    size = distinct_operations([expression for _, expression in _parts(eom)], limit=MAX_EXPRESSION_SIZE)
    assert size * MARGIN <= MAX_EXPRESSION_SIZE, size


def _expressions_in(node) -> list:
    """Every ``Expression`` in a dynamics spec (dataclasses, mappings and sequences, walked)."""
    import dataclasses

    from mechc.expr import Expression

    found, pending = [], [node]
    while pending:
        item = pending.pop()
        if isinstance(item, Expression):
            found.append(item)
        elif dataclasses.is_dataclass(item) and not isinstance(item, type):
            pending.extend(getattr(item, f.name) for f in dataclasses.fields(item))
        elif isinstance(item, dict) or hasattr(item, "values") and callable(item.values):
            pending.extend(item.values())
        elif isinstance(item, (list, tuple)):
            pending.extend(item)
    return found


@pytest.mark.parametrize("path", sorted(MODELS.glob("*.yaml")), ids=lambda path: path.stem)
def test_shipped_models_are_far_below_every_limit(path):
    from mechc.expr.size import LEAF, VARYING_LEAF, measure
    from mechc.pipeline import load_model

    model = load_model(path)
    measures: dict = {}

    def lookup(name):
        return measures.get(name) or (LEAF if name in model.parameters else VARYING_LEAF)

    for name, expression in {**model.definitions, **model.inputs}.items():
        measures[name] = measure(expression, lookup)
    expressions = [*_expressions_in(model.dynamics), *model.outputs.values()]
    assert expressions, "every model has energies or a Hamiltonian to measure"
    for expression in expressions + list(model.definitions.values()):
        m = measure(expression, lookup)
        assert m.derivative * 100 <= MAX_EXPRESSION_SIZE and m.depth * 4 <= MAX_NESTING


# -- code that compiles, however deep or wide ----------------------------------------------------


def _module_source(text: str) -> str:
    from mechc.codegen.generate import module_source
    from mechc.pipeline import derive_model

    return module_source(derive_model(validate(load_source_text(text))), "digest")


def test_a_chain_of_definitions_at_the_nesting_limit_compiles_and_prints():
    # 33 levels of 1/(1 + theta*d) nest 99 deep written out; an output is not differentiated,
    # so CSE leaves the chain whole. `mechc equations` follows it through sympy as well.
    from mechc.cli.equations import format_equations
    from mechc.pipeline import derive_model

    chain = [("d1", "theta")] + [(f"d{k}", f"1/(1 + theta*d{k - 1})") for k in range(2, 34)]
    text = _pendulum("m*g*cos(theta)", chain).replace("simulate:", "outputs: {deep: d33}\nsimulate:")
    compile(_module_source(text), "deep.py", "exec")
    assert format_equations(derive_model(validate(load_source_text(text))), latex=True)


def test_expressions_deeper_than_python_parses_are_split_into_statements():
    # What differentiation or simplification could nest beyond the model's own limit: 300 levels
    # of 1/(1 + x*f) print 900 brackets deep unsplit (Python refuses more than 200).
    import symengine as se

    from mechc.codegen.printer import PythonPrinter
    from mechc.codegen.statement_bounds import MAX_STATEMENT_BRACKETS, bounded_statements

    x = se.Symbol("x")
    deep = x
    for _ in range(300):
        deep = 1 / (1 + x * deep)
    statements, (result,) = bounded_statements([], [deep])
    names = {x: "x"}
    printer = PythonPrinter(names)
    lines = []
    for k, (symbol, value) in enumerate(statements):
        names[symbol] = f"_h{k}"
        lines.append(f"_h{k} = {printer(value)}")
    lines.append(f"result = {printer(result)}")
    assert len(statements) >= 3 and all(line.count("(") <= MAX_STATEMENT_BRACKETS for line in lines)
    namespace = {"x": 0.5}
    exec(compile("\n".join(lines), "split.py", "exec"), namespace)  # our own generated code, not model text
    reference = 0.5
    for _ in range(300):
        reference = 1 / (1 + 0.5 * reference)
    assert abs(namespace["result"] - reference) <= 1e-15


def test_a_sum_of_three_thousand_terms_compiles():
    # CPython's compiler recurses once per operand of a + b + c + ...: 3,000 fail unsplit. Four
    # definitions of 750 terms each make one flat sum of 3,000 for symengine.
    parts = [(f"s{j}", " + ".join(f"{k}*cos({k}*theta)" for k in range(750 * j + 1, 750 * j + 751))) for j in range(4)]
    source = _module_source(_pendulum("s0 + s1 + s2 + s3", parts))
    assert "math.sin((3000.0*_x0))" in source  # one flat sum of all 3,000 derivatives
    compile(source, "wide.py", "exec")
