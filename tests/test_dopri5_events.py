"""Stop conditions under dopri5: the first zero crossing, even when one step spans several.

A free rotor θ'' = 0 spinning at θ̇ = ω is integrated exactly by dopri5 (zero error
estimate), so its steps grow tenfold each time and soon span several quarter turns.
The stop condition cos θ = 0, falling, first holds at θ = π/2; before the fix a step
from below π/2 to beyond 3π/2 left cos θ positive at both ends and the run stopped at
5π/2 (or never).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from typer.testing import CliRunner

from mechc.cli import app
from mechc.pipeline import compile_model
from mechc.simulate import Dopri5, Outcome
from mechc.simulate.integrators import integrator_from_settings

CROSSING_TOL = 1e-9  # the crossing is bisected on the dense output to ~1e-13 relative in t

FREE_ROTOR = """\
mechc: 1
name: free_rotor
parameters:
  I: 1.0
coordinates:
  theta: {initial: 0.0, rate: 1.0}
lagrangian:
  kinetic: 0.5*I*theta_dot**2
simulate:
  duration: 1000.0
  dt: 1000.0
  stop_when:
    - {name: quarter_turn, expression: cos(theta), direction: falling}
"""


@pytest.fixture(scope="module")
def rotor_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("models") / "free_rotor.yaml"
    path.write_text(FREE_ROTOR)
    return path


@pytest.fixture(scope="module")
def rotor(rotor_file):
    return compile_model(rotor_file)


def _stop_angle(run) -> float:
    assert run.outcome is Outcome.stop_condition, run.message
    return float(run.column("theta")[-1])


@pytest.mark.parametrize(("rate", "start"), [(1.0, 0.5), (3.0, 0.0), (10.0, 0.0), (1000.0, 0.5)])
def test_a_spin_stops_at_its_first_quarter_turn(rotor, rate, start):
    duration = 1000.0 / rate
    run = rotor.simulate(initial_state={"theta": start, "theta_dot": rate}, duration=duration, dt=duration)
    assert _stop_angle(run) == pytest.approx(math.pi / 2, abs=CROSSING_TOL)
    assert run.outcome_time == pytest.approx((math.pi / 2 - start) / rate, abs=CROSSING_TOL)


def test_max_step_catches_a_step_that_spans_every_quarter(rotor):
    # A first step of 8π puts all of θ = 2π, 4π, 6π, 8π on cos θ = 1: no sample sees a crossing.
    spin = {"initial_state": {"theta": 0.0, "theta_dot": 1.0}, "duration": 30.0, "dt": 30.0}
    bounded = rotor.simulate(integrator=Dopri5(first_step=8 * math.pi, max_step=0.5), **spin)
    assert _stop_angle(bounded) == pytest.approx(math.pi / 2, abs=CROSSING_TOL)
    assert bounded.steps >= 3  # π/2 in steps of at most 0.5


def test_simulate_max_step_in_the_model_reaches_dopri5(tmp_path):
    path = tmp_path / "bounded_rotor.yaml"
    path.write_text(FREE_ROTOR.replace("  dt: 1000.0\n", "  dt: 1000.0\n  max_step: 0.25\n"))
    model = compile_model(path)
    assert model.settings.max_step == 0.25
    assert integrator_from_settings(model.settings) == Dopri5(max_step=0.25)
    run = model.simulate()
    assert _stop_angle(run) == pytest.approx(math.pi / 2, abs=CROSSING_TOL)
    assert run.steps >= 7  # π/2 in steps of at most 0.25


def test_cli_max_step(rotor_file, tmp_path):
    csv = tmp_path / "rotor.csv"
    runner = CliRunner()
    result = runner.invoke(app, ["simulate", str(rotor_file), "--max-step", "0.5", "--dt", "0.5", "--no-rrd", "-q",
                                 "--csv", str(csv)], catch_exceptions=False)  # fmt: skip
    assert result.exit_code == 0, result.output
    table = np.genfromtxt(csv, delimiter=",", names=True)
    assert table["theta"][-1] == pytest.approx(math.pi / 2, abs=CROSSING_TOL)
    refused = runner.invoke(app, ["simulate", str(rotor_file), "--max-step", "0.5", "--integrator", "rk4", "--no-rrd"])
    assert refused.exit_code == 2
    assert "--max-step does not apply to the integrator `rk4`; it takes --step" in refused.output
