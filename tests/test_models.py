"""Every shipped model reproduces a closed form of the notes or a conservation law, end to end.

YAML -> validation -> derivation -> generated kernels -> integrator -> trajectory.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechc.pipeline import compile_model
from mechc.simulate import Dopri5, Outcome

from .conftest import MODELS

# Dormand–Prince at rtol 1e-12 reaches ~1e-11 relative on these smooth, short problems.
TIGHT = Dopri5(rtol=1e-12, atol=1e-14)
# A conservative model integrated at rtol 1e-10 for 100 s keeps |ΔE|/|E| far below this.
ENERGY_BOUND_100S = 1e-7


def _with_stop(tmp_path, name, stop_block):
    text = (MODELS / f"{name}.yaml").read_text()
    path = tmp_path / f"{name}_stop.yaml"
    lines = text.splitlines(keepends=True)
    at = lines.index("simulate:\n") + 1  # the block goes into the simulate section, wherever it is in the file
    path.write_text("".join(lines[:at]) + stop_block + "".join(lines[at:]))
    return compile_model(path)


# Every file in models/ and the test module that checks its physics.
TESTED_MODELS = {
    "pendulum": "test_models",
    "damped_pendulum": "test_models",
    "double_pendulum": "test_models",
    "mass_spring_2dof": "test_models",
    "cylinder_on_slope": "test_models",
    "pendulum_hamiltonian": "test_hamiltonian",
    "mass_spring_2dof_hamiltonian": "test_hamiltonian",
    "mass_spring_2dof_phs": "test_hamiltonian",
    "energy_shaping_full": "test_hamiltonian",
    "energy_shaping_underactuated": "test_hamiltonian",
    "double_pendulum_ida_pbc": "test_hamiltonian",
    "double_pendulum_hamiltonian": "test_double_pendulum_hamiltonian",
    "pendulum_cartesian": "test_constraints",
    "cylinder_on_slope_dependent": "test_constraints",
    "rolling_disk": "test_constraints",
    "unicycle": "test_constraints",
    "two_particles_rigid": "test_constraints",
    "planar_manipulator": "test_bodies",
    "double_pendulum_bodies": "test_bodies",
    "spherical_pendulum": "test_bodies",
    "rigid_rod_pendulum": "test_bodies",
    "free_rigid_body": "test_free_joint",
    "puck_on_incline": "test_planar_joint",
    "rolling_disk_monte_carlo": "test_sweep",
    "heavy_top": "test_quaternion_joints",
    "free_rigid_body_quaternion": "test_quaternion_joints",
    "projectile_ned": "test_navigation",
    "free_rigid_body_vehicle": "test_vehicles",
    "naval_vessel_4dof": "test_vehicles",
    "naval_vessel_4dof_blocks": "test_vehicles",
    "underwater_vehicle_6dof": "test_vehicles",
    "quadrotor": "test_vehicles",
    "aircraft_navion": "test_aircraft",
}


def test_every_shipped_model_has_a_physics_test():
    shipped = {p.stem for p in MODELS.glob("*.yaml")}
    assert shipped == set(TESTED_MODELS), "add the new model to TESTED_MODELS with the test that checks it"


def test_pendulum_small_amplitude_period(tmp_path):
    """Period 2π√(l/g) (small-angle limit of eq. 1.20) to 1e-6 relative, located as a stop condition.

    Starting at rest at θ0, θ̇ first falls to zero (from + to −) again after one period.
    The finite-amplitude correction is θ0²/16 = 6e-8 at θ0 = 1e-3.
    """
    compiled = _with_stop(tmp_path, "pendulum", "  stop_when:\n    - {name: one_period, expression: theta_dot, direction: falling}\n")
    run = compiled.simulate(initial_state={"theta": 1e-3}, integrator=TIGHT, duration=5.0)
    assert run.outcome is Outcome.stop_condition
    values = run.parameters
    period = 2 * math.pi * math.sqrt(values["l"] / values["g"])
    assert run.outcome_time == pytest.approx(period, rel=1e-6)


def test_pendulum_period_scales_with_length_without_recompiling(tmp_path):
    compiled = _with_stop(tmp_path, "pendulum", "  stop_when:\n    - {name: one_period, expression: theta_dot, direction: falling}\n")
    signatures = _driver_signatures()
    run = compiled.simulate(parameters={"l": 4.0}, initial_state={"theta": 1e-3}, integrator=TIGHT, duration=10.0)
    assert run.outcome_time == pytest.approx(2 * math.pi * math.sqrt(4.0 / 9.81), rel=1e-6)
    assert _driver_signatures() == signatures


@pytest.mark.parametrize("name", ["pendulum", "double_pendulum", "mass_spring_2dof"])
def test_conservative_models_keep_energy_over_100_s(compiled_models, name):
    """dH/dt = 0 for Q′ = 0 (eq. 4.163): |E(t) − E(0)| stays within the bound over 100 s."""
    run = compiled_models(name).simulate(duration=100.0, dt=0.05, integrator=Dopri5(rtol=1e-10, atol=1e-12))
    assert run.outcome is Outcome.finished
    E = run.column("E")
    assert np.max(np.abs(E - E[0])) <= ENERGY_BOUND_100S * max(1.0, abs(E[0]))


def test_double_pendulum_rk4_energy_drift_is_small_at_the_shipped_step(compiled_models):
    """The shipped RK4 run (h = 1e-3, 10 s) keeps |ΔE|/|E| below 1e-7: fourth order at that step."""
    run = compiled_models("double_pendulum").simulate()
    E = run.column("E")
    assert run.steps == 10_000
    assert np.max(np.abs(E - E[0])) <= 1e-7 * abs(E[0])


def test_mass_spring_matches_closed_form(compiled_models):
    """Example 17 with F = 0: the centre of mass moves uniformly and the stretch
    oscillates at ω = √(K (1/m1 + 1/m2)) about ℓ0."""
    compiled = compiled_models("mass_spring_2dof")
    run = compiled.simulate(integrator=TIGHT, duration=10.0, dt=0.01,
                            initial_state={"q1": 0.1, "q2": 1.6, "q1_dot": 0.3, "q2_dot": -0.2})
    v = run.parameters
    m1, m2, K, l0 = v["m1"], v["m2"], v["K"], v["l0"]
    t = run.times
    total = m1 + m2
    centre = (m1 * 0.1 + m2 * 1.6) / total + (m1 * 0.3 + m2 * -0.2) / total * t
    omega = math.sqrt(K * (1 / m1 + 1 / m2))
    stretch = l0 + (1.6 - 0.1 - l0) * np.cos(omega * t) + (-0.2 - 0.3) / omega * np.sin(omega * t)
    q1, q2 = run.column("q1"), run.column("q2")
    np.testing.assert_allclose((m1 * q1 + m2 * q2) / total, centre, atol=1e-10)
    np.testing.assert_allclose(q2 - q1, stretch, atol=1e-9)
    np.testing.assert_allclose(run.column("spring_force"), K * (q2 - q1 - l0), rtol=1e-12, atol=1e-12)


def test_cylinder_on_slope_follows_eq_4_99_and_stops_at_the_end(compiled_models):
    """q(t) = g sin α t² / (4 r) from eq. 4.99, until q = ℓ/r at t* = √(4 ℓ / (g sin α))."""
    compiled = compiled_models("cylinder_on_slope")
    run = compiled.simulate(integrator=TIGHT)
    v = run.parameters
    acceleration = v["g"] * math.sin(v["alpha"]) / (2 * v["r"])
    assert run.outcome is Outcome.stop_condition
    assert "end_of_slope" in run.outcome_detail
    assert run.outcome_time == pytest.approx(math.sqrt(2 * (v["ell"] / v["r"]) / acceleration), rel=1e-10)
    np.testing.assert_allclose(run.column("q"), acceleration * run.times**2 / 2, rtol=1e-10, atol=1e-12)
    assert run.column("q")[-1] == pytest.approx(v["ell"] / v["r"], rel=1e-10)
    np.testing.assert_allclose(run.column("x"), v["r"] * run.column("q"), rtol=1e-14)


def test_damped_pendulum_energy_never_increases(compiled_models):
    """With τ = 0, dE/dt = −c θ̇² ≤ 0 (eq. 4.162)."""
    run = compiled_models("damped_pendulum").simulate(integrator=TIGHT)
    E = run.column("E")
    assert np.all(np.diff(E) <= 1e-12 * abs(E[0]))
    assert E[-1] < 0.5 * E[0]


def test_damped_pendulum_energy_rate_matches_supplied_power(compiled_models):
    """dE/dt along the trajectory (finite differences) equals q̇ᵀQ′ (eq. 4.162), with a torque input."""
    run = compiled_models("damped_pendulum").simulate(parameters={"tau_amplitude": 1.5}, integrator=TIGHT, dt=1e-3,
                                                     duration=5.0)
    E, power, t = run.column("E"), run.column("power"), run.times
    rate = (E[2:] - E[:-2]) / (t[2:] - t[:-2])  # central differences: error O(dt²) ~ 1e-6 here
    np.testing.assert_allclose(rate, power[1:-1], atol=2e-5 * np.max(np.abs(power)))
    assert np.max(np.abs(run.column("power_residual"))) < 1e-10
    values = run.parameters
    np.testing.assert_allclose(run.column("tau"), 1.5 * np.sin(values["omega"] * t), rtol=1e-12, atol=1e-14)


def _driver_signatures() -> int:
    """How many machine-code versions the drivers have in this process (one each: model-independent)."""
    from mechc.simulate.driver_module import compiled_versions

    return compiled_versions()
