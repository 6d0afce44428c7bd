"""Quaternion attitudes for `bodies:`: the spherical joint and the quaternion free joint.

A body on such a joint has the states q = (w, x, y, z) and its angular velocity ω in body
axes, q̇ = ½ Ξ(q) ω (``mechc/kinematics/quaternion.py``), and mechc derives Kane's equations
M(q) ω̇ + h = Q in these velocities (``derive/lagrange.py``), keeping |q| = 1 by projection.

* ``models/heavy_top.yaml``: a symmetric top with its tip fixed, started tilted by θ0 with spin
  ω3 and no transverse rate. E, L_z = C ω3 cos θ0 and ω3 are conserved, and the tilt θ nutates
  between θ0 and the root θ1 of the turning-point condition (Lagrange top, notes sec. 3.9):
  with u = cos θ, E and L_z conserved and θ̇ = 0 give
  2 A' m g l (1 − u²) = (C ω3)² (u0 − u), A' = A + m l² the transverse moment about the tip.
* ``models/free_rigid_body_quaternion.yaml``: I = diag(10, 20, 26), ω0 = (1, 15, 1): T = 2268 J,
  |L| = 301.2906 kg m²/s over 100 s through many flips about the intermediate axis, through
  θ = ±90° without a stop.
* the quaternion free joint gives the same motion as the ZYX free joint away from the
  singularity (``models/free_rigid_body.yaml``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechc.kinematics.quaternion import from_zyx, rotation, xi
from mechc.kinematics.rotation import zyx
from mechc.log.body_columns import body_columns
from mechc.pipeline import compile_model
from mechc.simulate import Dopri5, Outcome

from .conftest import MODELS

# dopri5 at rtol 1e-12 over 100 s (45,000 steps): measured 2.6e-11 (T) and 1.3e-11 (|L|); the bound.
CONSERVED_100S = 1e-9
# The heavy top at rtol 1e-10 over 5 s: measured |ΔE|/E 2.3e-10, |ΔL_z|/L_z 1.0e-9.
TOP_CONSERVED = 5e-9
# The tilt's extremes over 5 s sampled every 0.5 ms (about 30 nutation periods): the sampled extremum misses
# the turning point by ½ θ̈ δt² ≈ 1e-6 rad at most.
TURNING_POINT_ATOL = 1e-5
# The projection after every step leaves |q| − 1 at rounding.
UNIT_NORM_ATOL = 1e-14


def _rotations(run, body):
    q = np.column_stack([run.column(f"{body}_q{c}") for c in "wxyz"])
    return q, np.array([np.array(rotation(row), dtype=float) for row in q])


def test_the_quaternion_rotation_is_the_zyx_rotation_and_xi_keeps_the_norm():
    rng = np.random.default_rng(3)
    for phi, theta, psi in rng.uniform(-3, 3, size=(20, 3)):
        q = np.array(from_zyx(phi, theta, psi))
        assert abs(np.linalg.norm(q) - 1) < 1e-15
        np.testing.assert_allclose(np.array(rotation(q), dtype=float), np.array(zyx(phi, theta, psi), dtype=float),
                                   atol=1e-14)  # fmt: skip
        np.testing.assert_allclose(q @ np.array(xi(q), dtype=float), 0.0, atol=1e-15)  # d|q|²/dt = 0
        # Ṙ = R S(ω) (eq. 2.88) along q̇ = ½ Ξ ω, by a central difference
        omega, h = rng.normal(size=3), 1e-6
        dq = 0.5 * np.array(xi(q), dtype=float) @ omega
        dR = (np.array(rotation(q + h * dq), dtype=float) - np.array(rotation(q - h * dq), dtype=float)) / (2 * h)
        S = np.array([[0, -omega[2], omega[1]], [omega[2], 0, -omega[0]], [-omega[1], omega[0], 0]])
        np.testing.assert_allclose(dR, np.array(rotation(q), dtype=float) @ S, atol=1e-8)


@pytest.fixture(scope="module")
def top():
    compiled = compile_model(MODELS / "heavy_top.yaml")
    return compiled, compiled.simulate(dt=5e-4)


def test_heavy_top_conserves_energy_vertical_momentum_and_spin(top):
    compiled, run = top
    assert run.outcome is Outcome.finished, run.outcome_detail
    assert compiled.state_names == ("top_qw", "top_qx", "top_qy", "top_qz", "top_wx", "top_wy", "top_wz")
    v = run.parameters
    q, R = _rotations(run, "top")
    tip_inertia = np.array([v["A"] + v["m"] * v["l"] ** 2, v["A"] + v["m"] * v["l"] ** 2, v["C"]])
    omega = np.column_stack([run.column(f"top_w{c}") for c in "xyz"])
    L_z = np.einsum("kij,kj->ki", R, omega * tip_inertia)[:, 2]
    assert L_z[0] == pytest.approx(v["C"] * v["spin"] * math.cos(v["theta0"]), rel=1e-12)
    np.testing.assert_allclose(L_z, L_z[0], rtol=TOP_CONSERVED)
    energy = run.column("E")
    np.testing.assert_allclose(energy, energy[0], rtol=TOP_CONSERVED)
    np.testing.assert_allclose(omega[:, 2], v["spin"], rtol=1e-10)  # ω3 constant: I1 = I2 (Euler's equations)
    assert np.abs(np.linalg.norm(q, axis=1) - 1).max() <= UNIT_NORM_ATOL
    np.testing.assert_allclose(run.column("top_quaternion_norm"), 1.0, atol=UNIT_NORM_ATOL)


def test_heavy_top_nutates_between_the_closed_form_turning_points(top):
    _, run = top
    v = run.parameters
    _, R = _rotations(run, "top")
    tilt = np.arccos(np.clip(R[:, 2, 2], -1, 1))
    A_tip, mgl, spin_momentum = v["A"] + v["m"] * v["l"] ** 2, v["m"] * v["g"] * v["l"], v["C"] * v["spin"]
    u0 = math.cos(v["theta0"])
    # 2 A' m g l u² − (C ω3)² u + (C ω3)² u0 − 2 A' m g l = 0: the root other than u0 in [−1, 1]
    roots = np.roots([2 * A_tip * mgl, -(spin_momentum**2), spin_momentum**2 * u0 - 2 * A_tip * mgl])
    u1 = float(roots[np.abs(roots) <= 1][0])
    assert tilt.min() == pytest.approx(v["theta0"], abs=TURNING_POINT_ATOL)
    assert tilt.max() == pytest.approx(math.acos(u1), abs=TURNING_POINT_ATOL)
    assert math.degrees(math.acos(u1) - v["theta0"]) > 30  # a wide nutation: not a small-angle check


def test_heavy_top_initial_tilt_follows_set_without_recompiling(top):
    compiled, _ = top
    run = compiled.simulate(parameters={"theta0": 0.2}, duration=0.01)
    _, R = _rotations(run, "top")
    assert math.acos(R[0, 2, 2]) == pytest.approx(0.2, abs=1e-12)


def test_torque_free_quaternion_body_flips_through_the_pole_and_conserves_T_and_L():
    compiled = compile_model(MODELS / "free_rigid_body_quaternion.yaml")
    run = compiled.simulate()
    assert run.outcome is Outcome.finished and run.times[-1] == pytest.approx(100.0), run.outcome_detail
    inertia = np.array([10.0, 20.0, 26.0])
    omega = np.column_stack([run.column(f"body_w{c}") for c in "xyz"])
    T = 0.5 * (inertia * omega**2).sum(axis=1)
    L = np.linalg.norm(inertia * omega, axis=1)
    assert T[0] == pytest.approx(2268.0, rel=1e-15) and L[0] == pytest.approx(301.2906, abs=5e-5)
    assert np.abs(T / 2268.0 - 1).max() <= CONSERVED_100S
    assert np.abs(L / math.sqrt(90776.0) - 1).max() <= CONSERVED_100S
    np.testing.assert_allclose(run.column("T"), 2268.0, rtol=CONSERVED_100S)
    flips = int((np.diff(np.sign(omega[:, 1])) != 0).sum())
    assert flips >= 40, flips  # the spin about y turns over again and again (85 sign changes measured)
    table = body_columns(compiled, run)
    assert np.abs(table["body.theta"]).max() > math.radians(89)  # through the ZYX pole, no stop
    for c in "xyz":  # a root body: its body-axes angular velocity is the state ω
        np.testing.assert_allclose(table[f"body.body_w{c}"], run.column(f"body_w{c}"), atol=1e-12)


QUATERNION_FREE_BOX = """\
mechc: 1
name: free_box_quaternion
parameters:
  m: {value: 0.5, unit: kg}
  a: {value: 0.1, unit: m}
  b: {value: 0.3, unit: m}
  c: {value: 0.2, unit: m}
  g: {value: 9.81, unit: m/s^2}
coordinates:
  x: {initial: 0.0, rate: 1.0}
  y: {initial: 0.0, rate: 0.5}
  z: {initial: 1.0, rate: 6.0}
bodies:
  box:
    joint: {type: free, coordinates: [x, y, z], initial: {angular_velocity: [0.05, 0.05, 8.0]}}
    mass: m
    inertia: shape
    shape: {type: box, size: [a, b, c]}
gravity: [0, 0, -g]
points:
  corner: {body: box, position: [a/2, b/2, c/2]}
simulate: {duration: 4.0, dt: 0.01}
"""


def test_quaternion_and_euler_free_joints_give_the_same_motion(tmp_path):
    """``models/free_rigid_body.yaml`` (ZYX angles, Θ0 = 0, Θ̇0 = (0.05, 0.05, 8)) and the same box on a quaternion
    free joint with ω0 = E_d(0) Θ̇0 = Θ̇0: the corner's path agrees to the integrator's accuracy."""
    path = tmp_path / "free_box_quaternion.yaml"
    path.write_text(QUATERNION_FREE_BOX)
    tight = Dopri5(rtol=1e-11, atol=1e-13)
    euler = compile_model(MODELS / "free_rigid_body.yaml").simulate(integrator=tight)
    quaternion = compile_model(path).simulate(integrator=tight)
    assert euler.outcome is quaternion.outcome is Outcome.finished
    for c in ("x", "y", "z", "vx", "vy", "vz"):
        np.testing.assert_allclose(quaternion.column(f"corner_{c}"), euler.column(f"corner_{c}"), atol=1e-8)
    np.testing.assert_allclose(quaternion.column("E"), euler.column("E"), rtol=1e-10)


def test_body_axes_angular_velocity_of_a_zyx_free_joint_is_ed_times_the_euler_rates(compiled_models):
    compiled = compiled_models("free_rigid_body")
    run = compiled.simulate(duration=1.0)
    table = body_columns(compiled, run)
    phi, theta = run.column("phi"), run.column("theta")
    dphi, dtheta, dpsi = run.column("phi_dot"), run.column("theta_dot"), run.column("psi_dot")
    expected = (dphi - dpsi * np.sin(theta), dtheta * np.cos(phi) + dpsi * np.sin(phi) * np.cos(theta),
                -dtheta * np.sin(phi) + dpsi * np.cos(phi) * np.cos(theta))  # E_d(Θ) Θ̇ (2.85)  # fmt: skip
    for c, values in zip("xyz", expected):
        np.testing.assert_allclose(table[f"box.body_w{c}"], values, atol=1e-12)


def test_the_quaternion_is_projected_onto_the_unit_sphere_unless_the_run_says_no():
    """RK4 at h = 0.01 s (h |ω| = 0.15) leaves |q| = 1 by 1.8e-5 over 100 s (measured); the default projection after
    every step holds it at rounding; ``constraint_projection=False`` (``--no-project``) turns it off."""
    from mechc.simulate import RK4

    compiled = compile_model(MODELS / "free_rigid_body_quaternion.yaml")
    projected = compiled.simulate(integrator=RK4(step=0.01))
    free = compiled.simulate(integrator=RK4(step=0.01), constraint_projection=False)
    assert np.abs(projected.column("body_quaternion_norm") - 1).max() <= UNIT_NORM_ATOL
    assert np.abs(free.column("body_quaternion_norm") - 1).max() > 1e-6
