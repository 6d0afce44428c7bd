"""Stage 2 on invalid models: clear, located messages, and never a traceback."""

from __future__ import annotations

import copy

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from mechc.errors import ModelError
from mechc.schema import validate
from mechc.source import load_source_text

BASE = {
    "mechc": 1,
    "name": "oscillator",
    "parameters": {"k": 2.0, "m": {"value": 1.0, "unit": "kg"}},
    "coordinates": {"x": {"initial": 1.0, "rate": 0.0}},
    "definitions": {"spring": "0.5*k*x**2"},
    "lagrangian": {"kinetic": "0.5*m*x_dot**2", "potential": "spring"},
    "forces": {"x": "-0.1*x_dot + push"},
    "inputs": {"push": "sin(t)"},
    "outputs": {"energy": "0.5*m*x_dot**2 + spring"},
    "simulate": {"duration": 1.0, "dt": 0.1, "stop_when": [{"expression": "x + 2", "direction": "falling"}]},
}


def errors_of(changes: dict) -> list:
    data = copy.deepcopy(BASE)
    for path, value in changes.items():
        *parents, last = path.split(".")
        target = data
        for key in parents:
            target = target[key]
        if value is _DELETE:
            del target[last]
        else:
            target[last] = value
    with pytest.raises(ModelError) as raised:
        validate(load_source_text(yaml.safe_dump(data, sort_keys=False), file="m.yaml"))
    return raised.value.diagnostics


_DELETE = object()


def test_the_base_model_is_valid():
    model = validate(load_source_text(yaml.safe_dump(BASE, sort_keys=False)))
    assert list(model.inputs) == ["push"]


@pytest.mark.parametrize(
    "changes, message, hint",
    [
        ({"simulate.dtt": 0.1, "simulate.dt": _DELETE}, "unknown field `dtt` in `simulate`", "did you mean `dt`?"),
        ({"kinetic": "x"}, "unknown field `kinetic` at the top level", "`kinetic` belongs under `lagrangian:`"),
        ({"coordinates": _DELETE}, "missing required field `coordinates`", "coordinates: {x:"),
        ({"mechc": _DELETE}, "missing required field `mechc`", "add `mechc: 1` as the first line"),
        ({"parameters.k": "abc"}, "parameter `k`: expected a number, got the text `abc`", "definitions"),
        ({"parameters.k": "2*m"}, "expected a number, got the text `2*m`", "compute derived values"),
        ({"parameters.k": "2.0 N/m"}, "expected a number, got the text `2.0 N/m`", "`k: {value: 2.0, unit: N/m}`"),
        ({"parameters.m.value": "1kg"}, "got the text `1kg`", "`m: {value: 1, unit: kg}`"),
        ({"coordinates.x.rate": True},
         "`rate` of coordinate `x`: expected a number or an expression of the parameters, got the boolean `true`",
         "YAML"),
        ({"simulate.integrator": "RK4"}, "unknown integrator `RK4`", "rk4, dopri5"),
        ({"simulate.rtol": 1.5}, "`simulate.rtol` must be less than 1, got 1.5", None),
        ({"simulate.max_steps": 0}, "`simulate.max_steps` must be at least 1, got 0", None),
        ({"simulate.stop_when": "x"}, "expected a list, got the text `x`", "stop_when: ["),
        ({"simulate.dt": 2.0}, "`dt` (2) must not exceed `duration` (1)", None),
        ({"simulate.step": 0.5}, "`step` (0.5) must not exceed `dt` (0.1)", None),
        ({"name": "a/b"}, "model name `a/b` may contain only", "try `name: a_b`"),
        ({"parameters.x": 1.0}, "`x` is declared twice: as a coordinate and as a parameter on line", None),
        ({"outputs.push": "1"}, "`push` is declared twice: as an output and as an input", None),
        ({"parameters.e": 1.0}, "`e` is the constant e", None),
        ({"parameters.where": 1.0}, "`where` is the function where()", None),
        ({"parameters.if": 1.0}, "`if` is a Python keyword", None),
        ({"parameters.a" * 1 + "b" * 70: 1.0}, "longer than 64 characters", None),
        ({"parameters.2x": 1.0}, "`2x` is not a valid name", None),
        ({"forces.y": "1"}, "force on unknown coordinate `y`", "forces are given per coordinate: `x`"),
        ({"forces.x_dot": "1"}, "force on unknown coordinate `x_dot`", "did you mean `x`?"),
        ({"lagrangian.L": "x_dot**2"}, "give either `L` or `kinetic` and `potential`, not both", None),
        ({"lagrangian": {}}, "`lagrangian` needs `kinetic` or `L`", None),
        ({"definitions.spring": "0.5*k*x**2 + spring"}, "definition `spring` refers to itself", None),
        ({"definitions.spring": "push"}, "definition `spring` uses the input `push`", None),
        ({"inputs.push": "x_dot*0 + 1", "lagrangian.potential": "spring + push"},
         "the potential depends on the rate `x_dot` through the input `push`", None),
        ({"outputs.twice": "2*energy"}, "output `twice` uses the output `energy`", "definitions"),
        ({"simulate.stop_when": ["x < -2"]}, "not a comparison",
         '`{expression: "x - (-2)", direction: falling}`'),
        ({"simulate.stop_when": [{"expression": "x", "direction": "down"}]}, "unknown direction `down`", None),
        ({"simulate.stop_when": [{"name": "bad name", "expression": "x"}]}, "not a valid stop condition name", None),
        ({"mechc": 3}, "unsupported model format version 3", "write `mechc: 1`"),
        ({"parameters.k": float("nan")}, "parameter `k` must be a finite number", None),
    ],
)  # fmt: skip
def test_messages(changes, message, hint):
    diagnostics = errors_of(changes)
    matching = [d for d in diagnostics if message in d.message]
    assert matching, "\n".join(d.format() for d in diagnostics)
    if hint is not None:
        assert hint in (matching[0].hint or ""), matching[0].format()
    assert matching[0].span is not None and matching[0].span.line_text


def test_a_misspelt_field_is_not_also_reported_missing():
    diagnostics = errors_of({"simulate.dtt": 0.1, "simulate.dt": _DELETE})
    assert [d.message for d in diagnostics] == ["unknown field `dtt` in `simulate`"]


def test_a_newer_format_version_is_reported_alone():
    diagnostics = errors_of({"mechc": 2, "name": "a b", "simulate.dt": -1})
    assert len(diagnostics) == 1


def test_all_cycles_are_named():
    diagnostics = errors_of({"definitions": {"a": "b", "b": "c", "c": "a", "d": "d + 1"}})
    messages = [d.message for d in diagnostics]
    assert "definitions form a cycle: a -> b -> c -> a" in messages
    assert "definition `d` refers to itself" in messages


_LEAVES = st.one_of(
    st.none(), st.booleans(), st.integers(-3, 3), st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["x", "x_dot", "", "1 +", "sin(x)", "t", "k*", "a.b", "x > 0", "rk4", "any", "  "]),
)  # fmt: skip
_VALUES = st.recursive(
    _LEAVES,
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text("xyz_kt", max_size=3), inner, max_size=3),
    max_leaves=6,
)


def _paths(value, prefix=()):
    yield prefix
    if isinstance(value, dict):
        for key, item in value.items():
            yield from _paths(item, prefix + (key,))
    elif isinstance(value, list):
        for index, item in enumerate(value):
            yield from _paths(item, prefix + (index,))


_ALL_PATHS = [path for path in _paths(BASE) if path]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(_ALL_PATHS), _VALUES), min_size=1, max_size=3))
def test_any_mutation_is_valid_or_a_located_model_error(mutations):
    data = copy.deepcopy(BASE)
    for path, value in mutations:
        target = data
        try:
            for key in path[:-1]:
                target = target[key]
            target[path[-1]] = value
        except (KeyError, IndexError, TypeError):
            continue
    text = yaml.safe_dump(data, sort_keys=False)
    try:
        validate(load_source_text(text, file="fuzz.yaml"))
    except ModelError as error:
        assert error.diagnostics
        for diagnostic in error.diagnostics:
            assert diagnostic.span is not None and diagnostic.message
            diagnostic.format()
