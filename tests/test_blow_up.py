"""A state that grows without bound is reported as a blow-up (non-finite state), never as a singularity.

Once a stage state overflows, M(q) holds cos(inf) = NaN and fails the positive-definiteness
test of the solve exactly as a singular mass matrix would; and a state of 1e197 under a
bounded force stays finite and "finished". Both are blow-ups of the state.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechc.pipeline import compile_model
from mechc.simulate import RK4, Dopri5, ImplicitMidpoint, Outcome

from .conftest import MODELS

# x'' = +k x/M to first order: an inverted spring, |x| grows like exp(sqrt(k/m) t); M = m (2 + cos x)
# is positive definite for every finite x, so no configuration is singular.
UNSTABLE_SPRING = """\
mechc: 1
name: unstable_spring
parameters:
  m: 1.0
  k: 1.0e8
coordinates:
  x: {initial: 1.0, rate: 0.0}
lagrangian:
  kinetic: 0.5*m*(2 + cos(x))*x_dot**2
  potential: -0.5*k*x**2
simulate:
  duration: 100.0
  dt: 0.01
  integrator: rk4
"""


@pytest.fixture(scope="module")
def unstable_spring(tmp_path_factory):
    path = tmp_path_factory.mktemp("models") / "unstable_spring.yaml"
    path.write_text(UNSTABLE_SPRING)
    return compile_model(path)


def test_an_unstable_spring_blows_up_and_keeps_the_rows_before(unstable_spring):
    run = unstable_spring.simulate()  # before: "The mass matrix stopped being positive definite" at t = 0.02
    assert run.outcome is Outcome.non_finite_state, run.message
    assert np.all(np.isfinite(run.states)) and np.all(np.abs(run.states) <= 1e150)
    assert run.times[-1] == run.outcome_time < 1.0


@pytest.mark.parametrize("integrator", [RK4(), Dopri5(), ImplicitMidpoint()], ids=lambda i: i.name)
def test_huge_gravity_blows_up_the_double_pendulum(compiled_models, integrator):
    # Before: rk4 "singular mass matrix", implicit_midpoint "singular constraints", dopri5 a ZeroDivisionError.
    run = compiled_models("double_pendulum").simulate(parameters={"g": 1e200}, integrator=integrator)
    assert run.outcome is Outcome.non_finite_state, run.message
    assert np.all(np.abs(run.states) <= 1e150)


def test_a_state_beyond_the_blow_up_limit_is_not_finished(compiled_models):
    # Before: rk4 ran to the end time with rates of ~1e197 (finite under the bounded force sin θ).
    run = compiled_models("pendulum").simulate(parameters={"g": 1e200}, integrator=RK4(step=0.01))
    assert run.outcome is Outcome.non_finite_state
    assert run.outcome_time == 0.0 and len(run.times) == 1
    assert math.isfinite(run.column("E")[0])
