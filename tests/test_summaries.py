"""Summaries: quantities of a run reduced with numpy, read from YAML with located errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechc.errors import Diagnostic
from mechc.schema.expressions import ExpressionReader
from mechc.source import load_source_text
from mechc.summaries import REDUCTIONS, RunData, SummaryContext, read_summary, reduction_schema

A, OMEGA = 0.3, 2.0  # x = A cos(ωt) over five full periods
TIMES = np.linspace(0.0, 5 * 2 * math.pi / OMEGA, 2001)
# Trapezoidal rule error for a smooth periodic integrand over whole periods is spectrally small.
QUADRATURE = 1e-12


def _oscillator_run(stop: str | None = None) -> RunData:
    x = A * np.cos(OMEGA * TIMES)
    v = -A * OMEGA * np.sin(OMEGA * TIMES)
    states = np.column_stack([x, v])
    observed = np.column_stack([0.5 * v**2, 0.5 * OMEGA**2 * x**2])
    return RunData.from_arrays(TIMES, states, observed, ("x", "x_dot"), ("T", "V"), {"w": OMEGA, "a": A}, stop=stop)


def _read(yaml_items: str, columns, parameters=(), stops=()):
    source = load_source_text("summaries:\n" + yaml_items, "model.yaml")
    diagnostics: list[Diagnostic] = []
    reader = ExpressionReader(source, diagnostics)
    context = SummaryContext(columns, parameters, stops)
    summaries = [read_summary(reader, ("summaries", k), item, context) for k, item in enumerate(source.data["summaries"])]
    return summaries, diagnostics


def _one(text: str, run: RunData):
    (summary,), diagnostics = _read(f"  - {text}\n", run.names, tuple(run.parameters), ("hit",))
    assert not diagnostics, [d.message for d in diagnostics]
    return summary.evaluate(run)


def test_reductions_of_a_closed_form_cosine():
    run = _oscillator_run()
    assert _one("{name: a, quantity: x, reduction: max}", run) == pytest.approx(A, abs=1e-15)
    assert _one("{name: a, quantity: x, reduction: min}", run) == pytest.approx(-A, abs=1e-6)
    assert _one("{name: a, quantity: x, reduction: max_abs}", run) == pytest.approx(A, abs=1e-15)
    assert _one("{name: a, quantity: x, reduction: drift}", run) == pytest.approx(2 * A, abs=1e-6)
    assert _one("{name: a, quantity: x, reduction: final}", run) == pytest.approx(A, abs=1e-12)
    assert _one("{name: a, quantity: x_dot, reduction: initial}", run) == 0.0
    assert _one("{name: a, quantity: x, reduction: mean}", run) == pytest.approx(0.0, abs=QUADRATURE)
    assert _one("{name: a, quantity: x, reduction: rms}", run) == pytest.approx(A / math.sqrt(2), abs=QUADRATURE)


def test_an_expression_of_columns_and_parameters_the_energy_is_constant():
    run = _oscillator_run()
    energy = _one("{name: e, quantity: 'T + V', reduction: drift}", run)
    assert energy == pytest.approx(0.0, abs=1e-15)
    # x(t) - a cos(w t) with the parameters: zero at every row (no reduction).
    residual = _one("{name: r, quantity: x - a*cos(w*t)}", run)
    assert residual.shape == TIMES.shape and np.max(np.abs(residual)) < 1e-15


def test_at_interpolates_linearly_and_is_nan_outside_the_run():
    run = _oscillator_run()
    quarter = math.pi / (2 * OMEGA)
    assert _one("{name: a, quantity: t, reduction: {at: 1.25}}", run) == pytest.approx(1.25, abs=1e-14)
    assert _one("{name: a, quantity: x, reduction: {at: pi/(2*w)}}", run) == pytest.approx(A * math.cos(OMEGA * quarter), abs=1e-4)
    assert math.isnan(_one("{name: a, quantity: x, reduction: {at: 100}}", run))


def test_time_of_is_the_end_time_only_when_that_stop_ended_the_run():
    assert _one("{name: s, reduction: {time_of: hit}}", _oscillator_run(stop="hit")) == pytest.approx(TIMES[-1])
    assert math.isnan(_one("{name: s, reduction: {time_of: hit}}", _oscillator_run()))


def test_a_row_that_is_not_finite_makes_the_reduction_nan():
    run = _oscillator_run()
    columns = dict(run.columns, x=np.where(TIMES > 3.0, np.nan, run.columns["x"]))
    broken = RunData(run.times, columns, run.parameters)
    assert math.isnan(_one("{name: a, quantity: x, reduction: max_abs}", broken))


def test_the_pendulum_energy_drift_follows_the_integrator_tolerance(compiled_models):
    from mechc.simulate import simulate
    from mechc.simulate.integrators.dopri5 import Dopri5

    compiled = compiled_models("pendulum")
    summaries, diagnostics = _read("  - {name: drift, quantity: E, reduction: drift}\n"
                                   "  - {name: swing, quantity: 'm*g*l*(1 - cos(theta))', reduction: max}\n",
                                   ("t",) + tuple(compiled.state_names) + tuple(compiled.observed_names),
                                   tuple(compiled.parameter_names))  # fmt: skip
    assert not diagnostics
    tight = RunData.from_trajectory(simulate(compiled))
    loose = RunData.from_trajectory(simulate(compiled, integrator=Dopri5(rtol=1e-4, atol=1e-6)))
    drift = summaries[0]
    assert drift.evaluate(tight) < 1e-8 < drift.evaluate(loose)
    # The largest potential energy is at the turning point theta = 0.5 (eq. 1.19): m g l (1 - cos 0.5).
    assert summaries[1].evaluate(tight) == pytest.approx(9.81 * (1 - math.cos(0.5)), rel=1e-9)


@pytest.mark.parametrize(
    "item, message, hint",
    [
        ("{name: a, quantity: thta, reduction: max}", "unknown name `thta`", "did you mean `theta`?"),
        ("{name: a, quantity: theta, reduction: maxx}", "unknown reduction `maxx`", "did you mean `max`?"),
        ("{name: a, quantity: theta, reduction: at}", "reduction `at` needs an argument", "{at: 2.5}"),
        ("{name: a, quantity: theta, reduction: {max: 1}}", "reduction `max` takes no argument", "reduction: max"),
        ("{name: a, reduction: {time_of: swung}}", "unknown stop condition `swung`", "did you mean `swung_up`?"),
        ("{name: a, quantity: theta, reduction: {at: theta}}", "unknown name `theta`", None),
        ("{name: a, quantity: theta, reduction: {time_of: swung_up}}", "reads no `quantity`", None),
        ("{name: a, reduction: max}", "has no `quantity`", "quantity: E"),
        ("{name: 2a, quantity: theta}", "`2a` is not a valid name", None),
    ],
)
def test_located_errors(item, message, hint):
    summaries, diagnostics = _read(f"  - {item}\n", ("t", "theta", "theta_dot", "E"), ("m",), ("swung_up",))
    assert summaries == [None]
    assert diagnostics and message in diagnostics[0].message
    assert diagnostics[0].span.line == 2
    if hint:
        assert hint in (diagnostics[0].hint or "")


def test_the_schema_lists_every_reduction_of_the_registry():
    schema = reduction_schema()
    named = set(schema["oneOf"][0]["enum"]) | {next(iter(f["properties"])) for f in schema["oneOf"][1:]}
    assert named == set(REDUCTIONS)


def test_a_body_column_is_read_by_name_and_a_wrong_one_gets_a_hint():
    columns = ("t", "theta", "rod.x", "rod.y")
    (summary,), diagnostics = _read("  - {name: a, quantity: rod.x, reduction: max}\n", columns)
    assert not diagnostics and summary.quantity.expression is None and summary.quantity.text == "rod.x"
    _, diagnostics = _read("  - {name: a, quantity: rod.xx, reduction: max}\n", columns)
    assert diagnostics[0].message == "unknown column `rod.xx`" and "did you mean `rod.x`?" in diagnostics[0].hint


def test_body_columns_are_names_inside_expressions_and_a_wrong_one_lists_the_columns():
    """A rod of length 2 turning at ω = 3 about z from the pivot: its tip is at 2 (cos ωt, sin ωt)."""
    times = np.linspace(0.0, 2.0, 201)
    columns = {"t": times, "theta": 3.0 * times, "rod.x": 2.0 * np.cos(3.0 * times), "rod.y": 2.0 * np.sin(3.0 * times)}
    run = RunData(times, columns, {"l": 2.0})
    (summary,), diagnostics = _read("  - {name: a, quantity: 'rod.x**2 + rod.y**2 - l**2', reduction: max_abs}\n",
                                    tuple(columns), ("l",))  # fmt: skip
    assert not diagnostics, [d.message for d in diagnostics]
    assert summary.quantity.expression.names == {"rod.x", "rod.y", "l"}
    assert summary.evaluate(run) == pytest.approx(0.0, abs=1e-14)
    (summary,), _ = _read("  - {name: a, quantity: 'rod.y - l*sin(theta)'}\n", tuple(columns), ("l",))
    assert np.max(np.abs(summary.evaluate(run))) == pytest.approx(0.0, abs=1e-15)
    _, diagnostics = _read("  - {name: a, quantity: 'rod.y - l*sin(thta)', reduction: max}\n", tuple(columns), ("l",))
    assert diagnostics[0].message == "unknown name `thta`" and (diagnostics[0].span.line, diagnostics[0].span.column) == (2, 40)
    assert "did you mean `theta`?" in diagnostics[0].hint and "the columns are: `theta`; for each body (`rod`): `.x`, `.y`" in diagnostics[0].hint
    _, diagnostics = _read("  - {name: a, quantity: '2*rod.z', reduction: max}\n", tuple(columns), ("l",))
    assert diagnostics[0].message == "unknown column `rod.z`" and diagnostics[0].span.column == 28
    assert "for each body (`rod`)" in diagnostics[0].hint


def test_model_expressions_still_refuse_attribute_access():
    from mechc.expr import ExpressionError, parse_expression

    with pytest.raises(ExpressionError, match="attribute access `rod.x` is not allowed"):
        parse_expression("1 + rod.x", names={"rod", "x"})
    assert parse_expression("1 + rod.x", names={"rod.x"}).names == {"rod.x"}
