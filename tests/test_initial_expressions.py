"""Initial values and joint axes as constant expressions of the parameters (schema/initial_values.py).

``initial: pi/2``, ``rate: sqrt(2*g/l)``, initial momenta and port-Hamiltonian states,
and joint axes such as ``[0, sin(a), cos(a)]``: parsed by mechc's expression parser,
evaluated at validation, and — parameters being runtime inputs — evaluated again at
each run's parameters, also when the module comes from the cache.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from mechc.cli import app
from mechc.errors import ModelError, SimulationError
from mechc.pipeline import compile_model, load_model
from mechc.schema import validate
from mechc.simulate import Dopri5
from mechc.source import load_source_text

M, L, G = 1.5, 0.8, 9.81
TIGHT = Dopri5(rtol=1e-11, atol=1e-12)
ENERGY_TOL = 1e-8  # relative energy error of dopri5 at rtol 1e-11 over a few periods
TURNING_TOL = 1e-4  # a sampled extreme lies within θ̈ dt²/2 ≈ 6e-6 of the true one, dt = 1e-3

PENDULUM = f"""\
mechc: 1
name: pendulum_started_by_expressions
parameters:
  m: {M}
  l: {L}
  g: {G}
  alpha: 0.0
  kick: 0.0
coordinates:
  theta: {{initial: pi/2 - alpha, rate: kick*sqrt(2*g/l)}}
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta))
simulate: {{duration: 3.0, dt: 0.001}}
"""


def _compiled(tmp_path: Path, text: str, name: str = "model.yaml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return compile_model(path)


@pytest.fixture(scope="module")
def pendulum(tmp_path_factory):
    return _compiled(tmp_path_factory.mktemp("pendulum"), PENDULUM)


def test_a_pendulum_released_at_pi_over_2_has_the_energy_m_g_l(pendulum):
    assert pendulum.initial_state[0] == math.pi / 2  # pi/2 exactly, not a rounded literal
    run = pendulum.simulate(integrator=TIGHT)
    E = run.column("E")
    assert E[0] == pytest.approx(M * G * L * (1 - math.cos(math.pi / 2)), rel=1e-15)
    assert np.max(np.abs(E - E[0])) < ENERGY_TOL * E[0]
    assert run.column("theta").min() == pytest.approx(-math.pi / 2, abs=TURNING_TOL)  # swings to the other side


def test_an_initial_value_follows_the_parameters_of_the_run_also_from_the_cache(pendulum):
    theta0 = math.pi / 2 - 0.5
    run = pendulum.simulate(parameters={"alpha": 0.5}, duration=0.01)
    assert run.column("theta")[0] == theta0
    assert run.column("E")[0] == pytest.approx(M * G * L * (1 - math.cos(theta0)), rel=1e-14)
    warm = compile_model(_path_of(pendulum))  # the cached module, without deriving
    assert warm.equations is None and warm.content_hash == pendulum.content_hash
    assert warm.simulate(parameters={"alpha": 0.25}, duration=0.01).column("theta")[0] == math.pi / 2 - 0.25
    assert warm.simulate(duration=0.01).column("theta")[0] == math.pi / 2  # the defaults again


def _path_of(compiled) -> Path:
    return Path(compiled.model.source.file)


@pytest.mark.parametrize("g", [G, 1.62])
def test_a_rate_of_sqrt_2g_over_l_from_the_bottom_reaches_pi_over_2_for_every_g(pendulum, g):
    run = pendulum.simulate(parameters={"alpha": math.pi / 2, "kick": 1.0, "g": g}, integrator=TIGHT,
                            duration=2 * math.pi * math.sqrt(L / g))  # fmt: skip
    assert run.column("theta")[0] == 0.0 and run.column("theta_dot")[0] == math.sqrt(2 * g / L)
    assert run.column("theta").max() == pytest.approx(math.pi / 2, abs=TURNING_TOL)


def test_an_override_of_the_value_itself_still_wins(pendulum):
    run = pendulum.simulate(parameters={"alpha": 0.5}, initial_state={"theta": 0.1}, duration=0.01)
    assert run.column("theta")[0] == 0.1


def test_an_initial_value_that_is_not_finite_at_the_run_parameters_is_refused(pendulum):
    with pytest.raises(SimulationError, match=r"initial value of `theta_dot` = kick\*sqrt\(2\*g/l\) is not a finite"):
        pendulum.simulate(parameters={"kick": 1.0, "g": -1.0}, duration=0.01)


def test_the_command_line_set_re_evaluates_the_initial_values(pendulum, tmp_path):
    csv = tmp_path / "run.csv"
    result = CliRunner().invoke(app, ["simulate", str(_path_of(pendulum)), "--set", "alpha=0.5", "--no-rrd",
                                      "--csv", str(csv), "--duration", "0.01", "-q"])  # fmt: skip
    assert result.exit_code == 0, result.output
    header, first = csv.read_text().splitlines()[:2]
    row = dict(zip(header.split(","), first.split(",")))
    assert float(row["theta"]) == pytest.approx(math.pi / 2 - 0.5, abs=1e-15)
    bad = CliRunner().invoke(app, ["simulate", str(_path_of(pendulum)), "--set", "kick=1", "--set", "g=-1",
                                   "--no-rrd", "--duration", "0.01", "-q"])  # fmt: skip
    assert bad.exit_code == 2 and "is not a finite number at g=-1" in bad.output and "Traceback" not in bad.output


def test_legendre_momenta_use_the_rate_at_the_run_parameters(tmp_path):
    compiled = _compiled(tmp_path, PENDULUM.replace("simulate:", "formulation: hamiltonian\nsimulate:")
                         .replace("pendulum_started_by_expressions", "pendulum_started_in_q_p"))  # fmt: skip
    assert compiled.state_names == ("theta", "p_theta")
    for g in (G, 1.62):
        run = compiled.simulate(parameters={"alpha": math.pi / 2, "kick": 1.0, "g": g}, duration=0.01)
        assert run.column("p_theta")[0] == pytest.approx(M * L**2 * math.sqrt(2 * g / L), rel=1e-14)


def test_initial_momenta_and_port_hamiltonian_states_may_be_expressions(tmp_path):
    hamiltonian = _compiled(tmp_path, f"""\
mechc: 1
name: pendulum_momentum_expression
parameters: {{m: {M}, l: {L}, g: {G}, kick: 1.0}}
coordinates:
  theta: 0.0
hamiltonian:
  momenta: {{theta: kick*m*l**2*sqrt(2*g/l)}}
  H: p_theta**2/(2*m*l**2) + m*g*l*(1 - cos(theta))
simulate: {{duration: 1.0, dt: 0.001, integrator: dopri5}}
""", "hamiltonian.yaml")  # fmt: skip
    run = hamiltonian.simulate(integrator=TIGHT)
    assert run.column("p_theta")[0] == pytest.approx(M * L**2 * math.sqrt(2 * G / L), rel=1e-15)
    assert run.column("theta").max() == pytest.approx(math.pi / 2, abs=TURNING_TOL)
    assert hamiltonian.simulate(parameters={"kick": 0.5}, duration=0.01).column("p_theta")[0] == pytest.approx(
        0.5 * M * L**2 * math.sqrt(2 * G / L), rel=1e-15)  # fmt: skip

    port = _compiled(tmp_path, """\
mechc: 1
name: spring_state_expression
parameters: {k: 4.0, mass: 0.5, amplitude: 0.2}
port_hamiltonian:
  states: {x: amplitude, p: 0.0}
  H: k/2*x**2 + p**2/(2*mass)
  J: [[0, 1], [-1, 0]]
simulate: {duration: 1.0, dt: 0.01, integrator: discrete_gradient, step: 0.01}
""", "port.yaml")  # fmt: skip
    for amplitude in (0.2, 0.7):
        run = port.simulate(parameters={"amplitude": amplitude})
        assert run.column("x")[0] == amplitude
        assert run.column("H") == pytest.approx(np.full(len(run.times), 4.0 / 2 * amplitude**2), rel=1e-12)


TILTED = f"""\
mechc: 1
name: pendulum_on_a_tilted_axis
parameters: {{m: {M}, l: {L}, g: {G}, a: 0.3}}
coordinates:
  theta: {{initial: -pi/2 + 0.01}}
bodies:
  bob:
    joint: {{type: revolute, axis: [0, sin(a), cos(a)], coordinate: theta}}
    mass: m
    centre_of_mass: [l, 0, 0]
gravity: [0, -g, 0]
simulate: {{duration: 2.0, dt: 0.01}}
"""


@pytest.mark.parametrize("a", [0.3, 1.0])
def test_a_joint_axis_of_a_parameter_turns_with_the_parameter(tmp_path_factory, a):
    """A bob on a rod about n = (0, sin a, cos a) under gravity -g y: the plane of motion
    holds the gravity component g cos a, so V = m g l cos(a) sin θ (θ from the body x axis,
    n × x = (0, cos a, −sin a)) and small swings about θ = −π/2 have ω² = g cos(a) / l."""
    compiled = _compiled(tmp_path_factory.getbasetemp(), TILTED, "tilted.yaml")  # one module for both values
    run = compiled.simulate(parameters={"a": a}, integrator=TIGHT)
    theta = run.column("theta")
    assert run.column("V") == pytest.approx(M * G * L * math.cos(a) * np.sin(theta), rel=1e-12, abs=1e-12)
    omega = math.sqrt(G * math.cos(a) / L)
    # amplitude 0.01: the nonlinear frequency shift (A²/16 relative) moves θ by < 1e-6 here
    assert theta == pytest.approx(-math.pi / 2 + 0.01 * np.cos(omega * run.times), abs=1e-5)


def _refused(text: str) -> list:
    with pytest.raises(ModelError) as raised:
        validate(load_source_text(text, file="m.yaml"))
    return raised.value.diagnostics


@pytest.mark.parametrize(
    "change, message, hint",
    [
        ("initial: pi/2 - alpha, rate: theta", "`rate` of coordinate `theta` may use only parameters and the "
         "constants `pi` and `e`, not the coordinate `theta`", "computed from the parameters"),
        ("initial: t", "may use only parameters and the constants `pi` and `e`, not `t`", None),
        ("initial: theta_dot", "not `theta_dot`", None),
        ("initial: acos(alpha + 2)", "`initial` of coordinate `theta` = `acos(alpha + 2)` is not a finite number: it "
         "is not a real number", "evaluated at the parameters' values (alpha = 0)"),
        ("initial: 1/alpha", "= `1/alpha` is not a finite number: it divides by zero", None),
        ("initial: exp(1000*g)", "is not a finite number: it is too large for a float", None),
        ("initial: 1e300*1e300*g", "is not a finite number: it evaluates to inf", None),
        ("initial: 0.5 rad", "got the text `0.5 rad`", "`theta: {initial: 0.5, unit: rad}`"),
        ("initial: true", "expected a number or an expression of the parameters, got the boolean `true`", None),
        ("initial: [1, 2]", "expected a number or an expression of the parameters, got a list", None),
    ],
)  # fmt: skip
def test_refused_initial_values_are_located(change, message, hint):
    text = PENDULUM.replace("initial: pi/2 - alpha, rate: kick*sqrt(2*g/l)", change)
    diagnostics = _refused(text)
    matching = [d for d in diagnostics if message in d.message]
    assert matching, "\n".join(d.format() for d in diagnostics)
    assert matching[0].span.line == 10
    if hint is not None:
        assert hint in matching[0].hint


@pytest.mark.parametrize(
    "axis, message",
    [
        ("[0, sin(a), theta]", "`axis` may use only parameters and the constants `pi` and `e`, not `theta`"),
        ("[0, sin(a - 0.3), 0]", "`axis` is the zero vector at the default parameters"),
        ("[0, 0, log(a - 0.3)]", "component 3 of `axis`, `log(a - 0.3)`, is not a finite number"),
        ("[0, 0, 0]", "`axis` is the zero vector"),
    ],
)
def test_refused_joint_axes_are_located(axis, message):
    diagnostics = _refused(TILTED.replace("[0, sin(a), cos(a)]", axis))
    matching = [d for d in diagnostics if message in d.message]
    assert matching, "\n".join(d.format() for d in diagnostics)
    assert matching[0].span.line == 8


def test_plain_numbers_are_unchanged():
    model = load_model(Path(__file__).resolve().parent.parent / "models" / "pendulum.yaml")
    assert model.coordinates["theta"].initial == 0.5 and model.initial_expressions == {}
