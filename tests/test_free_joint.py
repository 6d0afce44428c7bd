"""The free joint (three translations, ZYX Euler angles) on ``models/free_rigid_body.yaml``.

A box in free flight under gravity: its centre of mass follows the parabola
r0 + v0 t + g t²/2, the angular momentum about the centre of mass in the world frame
h = R I_C ω^b (ω^b = E_d Θ̇, eq. 2.85; equivalently ω^a = E_a Θ̇, eq. 2.84) and the
energy are conserved, and a spin about the intermediate principal axis flips over.
A run that reaches the Euler-angle singularity θ = ±π/2 (det E_d = cos θ, 2.86–2.87)
stops with the joint's stop condition and keeps the rows before it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechc.simulate import Dopri5, Outcome

TIGHT = Dopri5(rtol=1e-11, atol=1e-13)
# The translation is decoupled and quadratic in t; DOPRI5 (order 5) integrates it exactly,
# so only rounding over ~1200 steps remains (measured 2e-13 m on positions of order 1 m).
PARABOLA_ABS = 1e-11
# |Δh|/|h| and |ΔE|/|E| at rtol 1e-11 over 4 s with one flip of the spin: the local errors
# of ~1200 steps add up (measured 8e-12 and 3e-14); the bound leaves a factor of ~100.
CONSERVED_REL = 1e-9
# The stop condition ends the run where cos θ = 1/1000 (kinematics/gimbal_lock.EULER_SINGULARITY_COS).
SINGULARITY_COS = 1e-3


def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def _rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def _columns(run, *names):
    return [run.column(n) for n in names]


def _angular_momenta(run):
    """h = R I_C ω^b per row, and the same from ω^a = E_a Θ̇ as R I_C Rᵀ ω^a."""
    v = run.parameters
    m, a, b, c = v["m"], v["a"], v["b"], v["c"]
    inertia = m / 12 * np.diag([b**2 + c**2, a**2 + c**2, a**2 + b**2])  # box about its centre
    phi, theta, psi, dphi, dtheta, dpsi = _columns(run, "phi", "theta", "psi", "phi_dot", "theta_dot", "psi_dot")
    body, world = [], []
    for k in range(len(run.times)):
        R = _rz(psi[k]) @ _ry(theta[k]) @ _rx(phi[k])  # (2.64)
        rates = np.array([dphi[k], dtheta[k], dpsi[k]])
        cph, sph, cth, sth = math.cos(phi[k]), math.sin(phi[k]), math.cos(theta[k]), math.sin(theta[k])
        cps, sps = math.cos(psi[k]), math.sin(psi[k])
        E_d = np.array([[1, 0, -sth], [0, cph, sph * cth], [0, -sph, cph * cth]])  # (2.85)
        E_a = np.array([[cps * cth, -sps, 0], [sps * cth, cps, 0], [-sth, 0, 1]])  # (2.84)
        body.append(R @ inertia @ (E_d @ rates))
        world.append(R @ inertia @ R.T @ (E_a @ rates))
    return np.array(body), np.array(world)


@pytest.fixture(scope="module")
def flight(compiled_models):
    run = compiled_models("free_rigid_body").simulate(integrator=TIGHT)
    assert run.outcome is Outcome.finished
    return run


def test_centre_of_mass_follows_the_parabola(flight):
    v, t = flight.parameters, flight.times
    for name, g in (("x", 0.0), ("y", 0.0), ("z", -v["g"])):
        r0, v0 = flight.column(name)[0], flight.column(name + "_dot")[0]
        np.testing.assert_allclose(flight.column(name), r0 + v0 * t + g * t**2 / 2, rtol=0, atol=PARABOLA_ABS)
        np.testing.assert_allclose(flight.column(name + "_dot"), v0 + g * t, rtol=0, atol=PARABOLA_ABS)


def test_angular_momentum_about_the_centre_of_mass_is_conserved(flight):
    h, h_from_reference_rates = _angular_momenta(flight)
    np.testing.assert_allclose(h_from_reference_rates, h, rtol=0, atol=1e-14 * np.max(np.abs(h)))  # 2.84 = R · 2.85
    size = np.linalg.norm(h[0])
    assert np.max(np.linalg.norm(h - h[0], axis=1)) <= CONSERVED_REL * size


def test_energy_is_conserved(flight):
    E = flight.column("E")
    assert np.max(np.abs(E - E[0])) <= CONSERVED_REL * abs(E[0])


def test_spin_near_the_intermediate_axis_flips_over(flight):
    """Dzhanibekov: the body z axis (the intermediate one, I_y < I_z < I_x) turns against h and back.

    Rows of R e_z · ĥ start at ~1 and reach below -0.99; the pitch stays below ~65°, as the
    separatrix of Euler's equations allows (sin θ ≤ √(r/(1+r)), r = (1/I_y − 1/I_z)/(1/I_z − 1/I_x)).
    """
    h, _ = _angular_momenta(flight)
    axis = h[0] / np.linalg.norm(h[0])
    phi, theta = flight.column("phi"), flight.column("theta")
    body_z = np.stack([np.cos(phi) * np.sin(theta), -np.sin(phi), np.cos(phi) * np.cos(theta)], axis=1)  # R_ψ=0 e_z
    psi = flight.column("psi")
    world_z = np.stack([np.cos(psi) * body_z[:, 0] - np.sin(psi) * body_z[:, 1],
                        np.sin(psi) * body_z[:, 0] + np.cos(psi) * body_z[:, 1], body_z[:, 2]], axis=1)  # fmt: skip
    along = world_z @ axis
    assert along[0] > 0.99 and along.min() < -0.99
    v = flight.parameters
    Ix, Iy, Iz = v["b"] ** 2 + v["c"] ** 2, v["a"] ** 2 + v["c"] ** 2, v["a"] ** 2 + v["b"] ** 2
    r = (1 / Iy - 1 / Iz) / (1 / Iz - 1 / Ix)
    assert np.max(np.abs(np.sin(theta))) <= math.sqrt(r / (1 + r)) * 1.01  # 1 %: h is slightly off the z axis


def test_pure_pitch_spin_stops_at_the_euler_singularity(compiled_models):
    """ω^b = (0, θ̇, 0) about a principal axis: θ = θ0 + θ̇ t, so the stop comes at cos θ = 1e-3 exactly then."""
    compiled = compiled_models("free_rigid_body")
    start = {"theta": 1.4, "theta_dot": 2.0, "phi_dot": 0.0, "psi_dot": 0.0}
    run = compiled.simulate(initial_state=start, integrator=TIGHT, duration=1.0)
    assert run.outcome is Outcome.stop_condition
    assert "box_euler_singularity" in run.outcome_detail
    assert run.outcome_time == pytest.approx((math.acos(SINGULARITY_COS) - 1.4) / 2.0, rel=1e-9)


# (θ0, θ̇) of a pure pitch spin and the pitch θ* where |cos θ| first reaches the threshold on its way to the pole.
_TOWARDS_THE_POLE = {
    "0.5 up to +pi/2": (0.5, 2.0, math.acos(SINGULARITY_COS)),
    "2.5 down to +pi/2": (2.5, -2.0, math.acos(-SINGULARITY_COS)),
    "-0.5 down to -pi/2": (-0.5, -2.0, -math.acos(SINGULARITY_COS)),
    "-2.5 up to -pi/2": (-2.5, 2.0, -math.acos(-SINGULARITY_COS)),
}


@pytest.mark.parametrize("integrator", [TIGHT, None], ids=["dopri5", "rk4"])
@pytest.mark.parametrize("start", _TOWARDS_THE_POLE.values(), ids=_TOWARDS_THE_POLE.keys())
def test_pure_pitch_spin_stops_at_the_euler_singularity_from_either_side(compiled_models, start, integrator):
    """θ = θ0 + θ̇ t (torque-free spin about the principal y axis): from cos θ > 0 or cos θ < 0, the run stops where
    |cos θ| = 1e-3, at t* = (θ* − θ0)/θ̇, before the pole; the pitch of the last row is θ*."""
    theta0, rate, theta_stop = start
    compiled = compiled_models("free_rigid_body")
    state = {"theta": theta0, "theta_dot": rate, "phi_dot": 0.0, "psi_dot": 0.0}
    options = {} if integrator is None else {"integrator": integrator}
    run = compiled.simulate(initial_state=state, duration=1.0, **options)
    assert run.outcome is Outcome.stop_condition
    assert "box_euler_singularity" in run.outcome_detail
    expected = (theta_stop - theta0) / rate
    assert run.outcome_time == pytest.approx(expected, rel=1e-9 if integrator is not None else 1e-6)
    assert run.column("theta")[-1] == pytest.approx(theta_stop, abs=1e-9)
    assert np.all(np.abs(np.cos(run.column("theta")[:-1])) > SINGULARITY_COS)


def test_pure_pitch_spin_away_from_the_pole_runs_on(compiled_models):
    """From θ0 = 2.5 turning up, the pitch goes through π (cos θ = −1) and never nears ±π/2 within the run."""
    compiled = compiled_models("free_rigid_body")
    state = {"theta": 2.5, "theta_dot": 1.0, "phi_dot": 0.0, "psi_dot": 0.0}
    run = compiled.simulate(initial_state=state, integrator=TIGHT, duration=1.0)
    assert run.outcome is Outcome.finished
    np.testing.assert_allclose(run.column("theta"), 2.5 + run.times, atol=1e-9)


@pytest.mark.parametrize("integrator", [TIGHT, None], ids=["dopri5", "rk4"])
def test_wobbling_body_near_the_pole_stops_and_keeps_the_rows_before(compiled_models, integrator):
    """Started at θ = 1.4 with a wobble: the run ends with the singularity stop, rows up to it kept."""
    compiled = compiled_models("free_rigid_body")
    start = {"theta": 1.4, "theta_dot": 2.0, "phi_dot": 0.01, "psi_dot": -0.01}
    options = {} if integrator is None else {"integrator": integrator}
    run = compiled.simulate(initial_state=start, duration=1.0, **options)
    assert run.outcome is Outcome.stop_condition
    assert "box_euler_singularity" in run.outcome_detail
    t, dt = run.times, 0.01
    assert t[-1] == pytest.approx(run.outcome_time) and 0 < run.outcome_time < 0.2
    np.testing.assert_allclose(t[:-1], dt * np.arange(len(t) - 1), atol=1e-12)  # every output time before the stop
    cos_theta = np.cos(run.column("theta"))
    assert np.all(cos_theta[:-1] > SINGULARITY_COS) and cos_theta[-1] == pytest.approx(SINGULARITY_COS, abs=1e-6)
    assert np.all(np.isfinite(run.states))


def test_a_body_passing_the_pole_at_a_distance_runs_on(compiled_models):
    """A larger wobble passes θ = π/2 at cos θ ≈ 3.5e-3 (θ ≈ 89.8°): above the stop threshold, so the run goes
    on through the fast φ, ψ turn and the energy stays constant through it."""
    compiled = compiled_models("free_rigid_body")
    start = {"theta": 1.4, "theta_dot": 2.0, "phi_dot": 0.3, "psi_dot": -0.3}
    run = compiled.simulate(initial_state=start, integrator=TIGHT, duration=1.0, dt=5e-4)
    assert run.outcome is Outcome.finished
    cos_theta = np.cos(run.column("theta"))
    assert SINGULARITY_COS < cos_theta.min() < 10 * SINGULARITY_COS
    E = run.column("E")
    assert np.max(np.abs(E - E[0])) <= CONSERVED_REL * abs(E[0])


@pytest.mark.filterwarnings("error::RuntimeWarning")
def test_recording_the_flight_raises_no_runtime_warning(flight, compiled_models, tmp_path):
    """The default run, written with its 3D view (body poses → quaternions), warns of no numpy division or invalid
    value: a run of the shipped model prints nothing but its report."""
    from mechc.log import write_rrd
    from mechc.log.rerun_bodies import body_logger

    compiled = compiled_models("free_rigid_body")
    write_rrd(flight, tmp_path / "flight.rrd", extra_logger=body_logger(compiled, flight), spatial=True)
