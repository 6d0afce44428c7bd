"""Stage 2 on valid models: the ``ValidModel`` that later stages trust (mechc.schema)."""

from __future__ import annotations

import dataclasses
import subprocess
import sys

import pytest

from mechc.errors import ModelError
from mechc.schema import (
    Coordinate,
    ModelSpec,
    Parameter,
    SimulationSettings,
    StopCondition,
    ValidModel,
    rate_name,
    validate,
)
from mechc.source import load_source_text
from mechc.schema.dynamics import Lagrangian

PENDULUM = """\
# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: damped_pendulum
description: "A damped, driven pendulum"
parameters:
  m: 1.0
  g: 9.81
  c: 0.1
  l: {value: 2.0, unit: m, description: rod length}
  A: 0.5
  w: 2
coordinates:
  theta: {initial: 0.5, rate: -0.25, unit: rad}
  phi: 0.1
definitions:
  y_bob: -l*cos(theta) + x_bob*0
  x_bob: l*sin(theta)
  height: y_bob + l
lagrangian:
  kinetic: 0.5*m*l**2*(theta_dot**2 + phi_dot**2)
  potential: m*g*height + 0.5*phi**2
forces:
  phi: -c*phi_dot
  theta: -c*theta_dot + tau
inputs:
  tau: A*sin(w*t) + boost
  boost: 0.1*x_bob
outputs:
  bob_x: x_bob
  speed: l*theta_dot
simulate:
  duration: 10.0
  dt: 0.01
  rtol: 1e-9
  max_steps: 1e7
  stop_when:
    - {name: fell_over, expression: "pi/2 - theta", direction: falling}
    - theta - 3
    - {expression: phi, direction: rising}
"""


@pytest.fixture(scope="module")
def model() -> ValidModel:
    return validate(load_source_text(PENDULUM, file="pendulum.yaml"))


def test_scalars_and_spec(model):
    assert isinstance(model.spec, ModelSpec)
    assert model.name == "damped_pendulum"
    assert model.description == "A damped, driven pendulum"
    assert model.source.file == "pendulum.yaml"


def test_parameters_and_coordinates_in_file_order(model):
    assert list(model.parameters) == ["m", "g", "c", "l", "A", "w"]
    assert model.parameters["l"] == Parameter(2.0, "m", "rod length")
    assert model.parameters["w"] == Parameter(2.0) and isinstance(model.parameters["w"].value, float)
    assert model.coordinates == {
        "theta": Coordinate(0.5, -0.25, "rad"),
        "phi": Coordinate(0.1, 0.0),
    }


def test_definitions_and_inputs_are_topologically_ordered(model):
    # y_bob uses x_bob (declared after it); file order is kept where it can be.
    assert list(model.definitions) == ["x_bob", "y_bob", "height"]
    assert list(model.inputs) == ["boost", "tau"]
    assert model.inputs["tau"].names == {"A", "w", "t", "boost"}


def test_energies_forces_outputs(model):
    assert isinstance(model.dynamics, Lagrangian) and model.dynamics.constraints == ()
    energy, forces = model.dynamics.energy, model.dynamics.forces
    assert energy.kinetic.text == "0.5*m*l**2*(theta_dot**2 + phi_dot**2)"
    assert energy.potential.names == {"m", "g", "height", "phi"}
    assert energy.lagrangian is None
    assert list(forces) == ["theta", "phi"]  # in coordinate order
    assert forces["theta"].names == {"c", "theta_dot", "tau"}
    assert list(model.outputs) == ["bob_x", "speed"]


def test_stop_conditions(model):
    assert [(s.name, s.direction) for s in model.stop_conditions] == [
        ("fell_over", -1),
        ("stop_2", 0),
        ("stop_3", 1),
    ]
    assert all(isinstance(s, StopCondition) for s in model.stop_conditions)
    assert model.stop_conditions[0].expression.text == "pi/2 - theta"


def test_simulation_settings_with_defaults(model):
    assert model.simulation == SimulationSettings(
        duration=10.0, dt=0.01, integrator="dopri5", step=0.01, rtol=1e-9, atol=1e-10, max_steps=10_000_000
    )
    assert isinstance(model.simulation.max_steps, int)


def test_locations_of_named_items(model):
    theta = model.location(("coordinates", "theta"))
    assert (theta.line, theta.column, theta.length) == (13, 3, 5)
    assert model.location(("coordinates", "phi")).line_text == "  phi: 0.1"
    assert model.location(("lagrangian",)).line_text == "lagrangian:"
    kinetic = model.location(("lagrangian", "kinetic"))
    assert (kinetic.line, kinetic.column) == (20, 12)
    assert model.location(("lagrangian", "L")).line == 19  # missing: the parent
    assert model.location(("forces", "theta")).line == 24
    assert model.stop_location("fell_over").line == 37


def test_valid_model_is_frozen(model):
    with pytest.raises(dataclasses.FrozenInstanceError):
        model.name = "other"
    with pytest.raises(Exception):
        model.spec.name = "other"


def test_lagrangian_form_rk4_and_empty_sections():
    text = """\
mechc: 1
name: oscillator
parameters:
coordinates:
  x: 1
lagrangian:
  L: 0.5*x_dot**2 - 0.5*x**2
definitions:
simulate: {duration: 1, dt: 0.1, integrator: rk4}
"""
    model = validate(load_source_text(text))
    energy = model.dynamics.energy
    assert energy.kinetic is None and energy.potential is None
    assert energy.lagrangian.names == {"x", "x_dot"} and energy.key == "L"
    assert model.parameters == {} and model.definitions == {} and model.dynamics.forces == {}
    assert model.simulation.integrator == "rk4" and model.simulation.step == 0.1
    assert model.stop_conditions == ()


def test_numbers_as_expressions():
    text = "mechc: 1\nname: free\ncoordinates: {x: 0}\nlagrangian: {kinetic: 0.5*x_dot**2, potential: 0}\n"
    text += "outputs: {tiny: 1e-8}\nsimulate: {duration: 1, dt: 0.5}\n"
    model = validate(load_source_text(text))
    assert model.dynamics.energy.potential.names == frozenset()
    assert float(model.outputs["tiny"].text) == 1e-8


def test_rate_names():
    assert rate_name("theta") == "theta_dot"


def test_validation_imports_no_heavy_library():
    code = (
        "import sys, time\n"
        "start = time.perf_counter()\n"
        "from mechc.schema import validate\n"
        "from mechc.source import load_source_text\n"
        f"validate(load_source_text({PENDULUM!r}))\n"
        "elapsed = time.perf_counter() - start\n"
        "heavy = [m for m in ('sympy', 'symengine', 'numba', 'rerun', 'numpy') if m in sys.modules]\n"
        "print(heavy, elapsed)\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    heavy, elapsed = result.stdout.rsplit(" ", 1)
    assert heavy == "[]", f"mechc validate imported {heavy}"
    assert float(elapsed) < 1.0  # 0.2 s measured; generous for loaded CI machines


def test_error_diagnostics_carry_the_file_name():
    with pytest.raises(ModelError) as raised:
        validate(load_source_text(PENDULUM.replace("theta_dot**2 +", "thetadot**2 +"), file="p.yaml"))
    (diagnostic,) = raised.value.diagnostics
    assert diagnostic.format().startswith("p.yaml:20:")
    assert diagnostic.hint == "did you mean `theta_dot`?"
