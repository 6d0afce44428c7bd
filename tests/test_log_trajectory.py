"""A synthetic trajectory of a known motion, shared by the mechc.log tests.

Harmonic oscillator ``m x'' = -k x`` with ``x(0) = A, x'(0) = 0``: ``x = A cos(w t)``,
``x_dot = -A w sin(w t)``, ``w = sqrt(k / m)``; no generalised force, so the power
and the power-balance residual are zero and ``T + V = E = H = k A^2 / 2``.
"""

from __future__ import annotations

import numpy as np

from mechc.simulate.outcome import Outcome
from mechc.simulate.trajectory import Trajectory

MASS, STIFFNESS, AMPLITUDE = 2.0, 8.0, 0.5
OBSERVED = ("T", "V", "E", "H", "power", "power_residual", "drive", "spring_force")
SOURCE = """name: oscillator
parameters:
  m: {value: 2.0, unit: kg}
  k: {value: 8.0, unit: N/m}
coordinates:
  x: {initial: 0.5, unit: m}
kinetic: m*x_dot**2/2
potential: k*x**2/2
outputs:
  spring_force: -k*x
"""


class FakeRK4:
    """Stands in for the integrator object the simulator records."""

    name = "rk4"

    def __init__(self, step: float):
        self.step = step

    def __repr__(self) -> str:
        return f"RK4(step={self.step})"


def harmonic_trajectory(rows: int = 10_000, dt: float = 1e-3) -> Trajectory:
    t = np.arange(rows) * dt
    omega = np.sqrt(STIFFNESS / MASS)
    x = AMPLITUDE * np.cos(omega * t)
    x_dot = -AMPLITUDE * omega * np.sin(omega * t)
    kinetic = 0.5 * MASS * x_dot**2
    potential = 0.5 * STIFFNESS * x**2
    zeros = np.zeros(rows)
    drive = 0.1 * np.sin(3.0 * t)
    observed = np.column_stack(
        [kinetic, potential, kinetic + potential, kinetic + potential, zeros, zeros, drive, -STIFFNESS * x]
    )
    return Trajectory(
        model_name="oscillator",
        times=t,
        states=np.column_stack([x, x_dot]),
        observed=observed,
        state_names=("x", "x_dot"),
        observed_names=OBSERVED,
        parameters={"m": MASS, "k": STIFFNESS},
        integrator=FakeRK4(dt),
        outcome=Outcome.finished,
        outcome_time=float(t[-1]),
        steps=rows - 1,
        units={"x": "m", "m": "kg", "k": "N/m"},
        source_text=SOURCE,
        mechc_version="0.1.0",
    )


def test_synthetic_trajectory_is_the_analytic_motion():
    run = harmonic_trajectory(rows=1000)
    assert run.names == ("t", "x", "x_dot") + OBSERVED
    assert run.table().shape == (1000, 1 + 2 + len(OBSERVED))
    np.testing.assert_allclose(run.column("E"), 0.5 * STIFFNESS * AMPLITUDE**2, rtol=1e-12)
    assert run.column("x")[0] == AMPLITUDE
