"""Mechanisms from bodies: the shipped body models against the notes' closed forms, the
hand-written-energy models, and sympy.physics.mechanics (KanesMethod) as an independent oracle."""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest
import sympy

from mechc.pipeline import compile_model, derive_model, load_model
from mechc.simulate import Dopri5, Outcome

from .conftest import MODELS, ROOT

sys.path.insert(0, str(ROOT / "benchmarks"))
from n_link_bodies import n_link_bodies_yaml  # noqa: E402

TIGHT = Dopri5(rtol=1e-12, atol=1e-14)
# Two derivations of one system agree to rounding: the kernels evaluate differently
# arranged but equal expressions, ~1e-15 relative per operation.
SAME_EQUATIONS = 1e-11
# A conservative model integrated at rtol 1e-10 for 100 s keeps |ΔE| far below this (relative to max(1, |E|)).
ENERGY_BOUND_100S = 1e-7
BODY_MODELS = ["planar_manipulator", "double_pendulum_bodies", "spherical_pendulum", "rigid_rod_pendulum"]


def _random_states(compiled, count, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(-2.0, 2.0, size=(count, len(compiled.state_names)))


def _rates(compiled, x, p, t=0.0):
    dx = np.empty(len(x))
    assert compiled.kernels.rhs(t, x, p, dx) == 0
    return dx


def _observed(compiled, x, p, t=0.0):
    out = np.empty(len(compiled.observed_names))
    compiled.kernels.observe(t, x, p, out)
    return dict(zip(compiled.observed_names, out))


def _rz(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _S(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def test_manipulator_tool_position_and_velocity_are_eqs_2_102_and_2_106(compiled_models):
    compiled = compiled_models("planar_manipulator")
    p = compiled.parameters()
    v = dict(zip(compiled.parameter_names, p))
    for psi1, psi2, w1, w2 in _random_states(compiled, 20, seed=1):
        seen = _observed(compiled, np.array([psi1, psi2, w1, w2]), p)
        R1, R2 = _rz(psi1), _rz(psi2)
        rA, rB = np.array([v["l1"], 0, 0]), np.array([v["l2"], 0, 0])
        position = R1 @ rA + R1 @ R2 @ rB  # (2.102)
        omega1, omega2 = np.array([0, 0, w1]), np.array([0, 0, w2])  # (2.107)
        velocity = _S(omega1) @ R1 @ rA + _S(omega1 + omega2) @ R1 @ R2 @ rB  # (2.106)
        got_r = [seen[f"tool_{c}"] for c in "xyz"]
        got_v = [seen[f"tool_v{c}"] for c in "xyz"]
        np.testing.assert_allclose(got_r, position, rtol=0, atol=1e-14)
        np.testing.assert_allclose(got_v, velocity, rtol=0, atol=1e-13)


def test_manipulator_tool_acceleration_is_eq_2_109(compiled_models):
    """(2.109) in {0}: a = α₁×r_A + ω₁×ω₁×r_A + (α₁+α₂)×r_B + (ω₁+ω₂)×(ω₁+ω₂)×r_B, α from the rhs."""
    compiled = compiled_models("planar_manipulator")
    p = compiled.parameters({"tau": 0.7})
    v = dict(zip(compiled.parameter_names, p))
    for x in _random_states(compiled, 10, seed=2):
        dx = _rates(compiled, x, p)
        R1, R12 = _rz(x[0]), _rz(x[0] + x[1])
        rA, rB = R1 @ [v["l1"], 0, 0], R12 @ [v["l2"], 0, 0]
        w1, w12 = np.array([0, 0, x[2]]), np.array([0, 0, x[2] + x[3]])
        a1, a12 = np.array([0, 0, dx[2]]), np.array([0, 0, dx[2] + dx[3]])
        expected = np.cross(a1, rA) + np.cross(w1, np.cross(w1, rA)) + np.cross(a12, rB) + np.cross(w12, np.cross(w12, rB))
        seen = _observed(compiled, x, p)
        np.testing.assert_allclose([seen[f"tool_a{c}"] for c in "xyz"], expected, rtol=0, atol=1e-12)


MANIPULATOR_BY_HAND = """
mechc: 1
name: planar_manipulator_by_hand
parameters: {m1: 2.0, m2: 1.5, l1: 1.0, l2: 0.8, g: 9.81, tau: 0.0}
coordinates: {psi1: 0.4, psi2: 0.9}
definitions:
  xc1: l1/2*cos(psi1)
  yc1: l1/2*sin(psi1)
  xc2: l1*cos(psi1) + l2/2*cos(psi1 + psi2)
  yc2: l1*sin(psi1) + l2/2*sin(psi1 + psi2)
  vx1: -l1/2*sin(psi1)*psi1_dot
  vy1: l1/2*cos(psi1)*psi1_dot
  vx2: -l1*sin(psi1)*psi1_dot - l2/2*sin(psi1 + psi2)*(psi1_dot + psi2_dot)
  vy2: l1*cos(psi1)*psi1_dot + l2/2*cos(psi1 + psi2)*(psi1_dot + psi2_dot)
lagrangian:
  kinetic: >-
    m1/2*(vx1**2 + vy1**2) + m1*l1**2/24*psi1_dot**2
    + m2/2*(vx2**2 + vy2**2) + m2*l2**2/24*(psi1_dot + psi2_dot)**2
  potential: m1*g*yc1 + m2*g*yc2
forces: {psi1: tau}
simulate: {duration: 1.0, dt: 0.01}
"""


def test_manipulator_equations_equal_the_hand_written_energies(tmp_path):
    """M and f of M q̈ = f from bodies equal those from T and V written by hand (symbolically)."""
    path = tmp_path / "by_hand.yaml"
    path.write_text(MANIPULATOR_BY_HAND)
    bodies, by_hand = derive_model(load_model(MODELS / "planar_manipulator.yaml")), derive_model(load_model(path))
    for i in range(2):
        assert sympy.simplify(bodies.forcing[i]._sympy_() - by_hand.forcing[i]._sympy_()) == 0
        for j in range(2):
            assert sympy.simplify(bodies.mass_matrix[i][j]._sympy_() - by_hand.mass_matrix[i][j]._sympy_()) == 0
    assert sympy.simplify((bodies.energy - by_hand.energy)._sympy_()) == 0


def test_double_pendulum_from_bodies_follows_the_hand_written_one(compiled_models):
    """The shipped RK4 runs (h = 1e-3, 10 s) of double_pendulum and double_pendulum_bodies agree to 1e-10."""
    by_hand, bodies = compiled_models("double_pendulum").simulate(), compiled_models("double_pendulum_bodies").simulate()
    for name in ("theta1", "theta2", "theta1_dot", "theta2_dot"):
        np.testing.assert_allclose(bodies.column(name), by_hand.column(name), rtol=0, atol=1e-10)
    np.testing.assert_allclose(bodies.column("bob2_x"), by_hand.column("bob2_x"), rtol=0, atol=1e-10)
    np.testing.assert_allclose(bodies.column("E"), by_hand.column("E"), rtol=0, atol=1e-10)


def test_rigid_rod_small_oscillation_period(tmp_path):
    """T = 2π √(I_pivot/(m g d)) with I_pivot = m l²/3 (rod shape + eq. 3.42) and d = l/2."""
    text = (MODELS / "rigid_rod_pendulum.yaml").read_text()
    path = tmp_path / "rod.yaml"
    path.write_text(text.rstrip("\n") + "\n  stop_when:\n    - {name: one_period, expression: theta_dot, direction: falling}\n")
    compiled = compile_model(path)
    run = compiled.simulate(initial_state={"theta": 1e-3}, integrator=TIGHT, duration=5.0)
    assert run.outcome is Outcome.stop_condition
    v = run.parameters
    period = 2 * math.pi * math.sqrt((v["m"] * v["l"] ** 2 / 3) / (v["m"] * v["g"] * v["l"] / 2))
    assert run.outcome_time == pytest.approx(period, rel=1e-6)  # amplitude correction θ0²/16 = 6e-8


@pytest.mark.parametrize("name", BODY_MODELS)
def test_body_models_keep_energy_over_100_s(compiled_models, name):
    """dH/dt = 0 for conservative mechanisms (eq. 4.163), and the power residual of 4.161 vanishes."""
    run = compiled_models(name).simulate(duration=100.0, dt=0.05, integrator=Dopri5(rtol=1e-10, atol=1e-12))
    assert run.outcome is Outcome.finished
    E = run.column("E")
    assert np.max(np.abs(E - E[0])) <= ENERGY_BOUND_100S * max(1.0, abs(E[0]))
    assert np.max(np.abs(run.column("power_residual"))) < 1e-9


def test_shoulder_torque_supplies_power_tau_times_rate(compiled_models):
    """A torque τ z on link 1 maps to Q = (τ, 0) by virtual work (4.13): power = τ ψ̇₁ = dE/dt."""
    run = compiled_models("planar_manipulator").simulate(parameters={"tau": 2.0}, integrator=TIGHT, duration=2.0, dt=2e-4)
    np.testing.assert_allclose(run.column("power"), 2.0 * run.column("psi1_dot"), rtol=1e-13, atol=1e-13)
    E, t = run.column("E"), run.times
    rate = (E[2:] - E[:-2]) / (t[2:] - t[:-2])  # central differences: O(dt²) ~ 5e-6 relative here
    np.testing.assert_allclose(rate, run.column("power")[1:-1], atol=2e-5 * np.max(np.abs(run.column("power"))))
    assert np.max(np.abs(run.column("power_residual"))) < 1e-9


# --- the oracle: sympy.physics.mechanics, Kane's method -----------------------------------


def _kane_rates(n_link: int | None, values: dict):
    """ẋ(x) from KanesMethod: an n-link chain of point masses, or the manipulator (n_link None)."""
    from sympy.physics.mechanics import KanesMethod, Particle, Point, ReferenceFrame, RigidBody, dynamicsymbols, inertia

    n = 2 if n_link is None else n_link
    q, u = dynamicsymbols(f"q1:{n + 1}"), dynamicsymbols(f"u1:{n + 1}")
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    g = values["g"]
    parent, joint, bodies, loads = N, O, [], []
    for k in range(n):
        frame = parent.orientnew(f"F{k}", "Axis", (q[k], parent.z))
        frame.set_ang_vel(parent, u[k] * parent.z)
        m, l = values[f"m{k + 1}"], values[f"l{k + 1}"]
        if n_link is None:  # rods along x of length l, centre at l/2, inertia m l²/12 across
            centre = joint.locatenew(f"C{k}", l / 2 * frame.x)
            centre.v2pt_theory(joint, N, frame)
            bodies.append(RigidBody(f"B{k}", centre, frame, m, (inertia(frame, 0, m * l**2 / 12, m * l**2 / 12), centre)))
            loads.append((centre, -m * g * N.y))
            nxt = joint.locatenew(f"J{k}", l * frame.x)
        else:  # point masses at -l along y
            nxt = joint.locatenew(f"P{k}", -l * frame.y)
            nxt.v2pt_theory(joint, N, frame)
            bodies.append(Particle(f"B{k}", nxt, m))
            loads.append((nxt, -m * g * N.y))
        nxt.v2pt_theory(joint, N, frame)
        parent, joint = frame, nxt
    if n_link is None:  # the shoulder torque τ z on link 1
        loads.append((bodies[0].frame, values["tau"] * N.z))
    kane = KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=[qi.diff() - ui for qi, ui in zip(q, u)])
    kane.kanes_equations(bodies, loads)
    mass, forcing = (sympy.lambdify([q + u], e, "numpy") for e in (kane.mass_matrix_full, kane.forcing_full))
    return lambda x: np.linalg.solve(np.array(mass(list(x)), dtype=float), np.array(forcing(list(x)), dtype=float).ravel())


def test_manipulator_rhs_equals_kanes_method(compiled_models):
    compiled = compiled_models("planar_manipulator")
    p = compiled.parameters({"tau": 0.7})
    oracle = _kane_rates(None, dict(zip(compiled.parameter_names, p)))
    for x in _random_states(compiled, 10, seed=3):
        np.testing.assert_allclose(_rates(compiled, x, p), oracle(x), rtol=SAME_EQUATIONS, atol=SAME_EQUATIONS)


def test_three_link_pendulum_from_bodies_equals_kanes_method(tmp_path):
    path = tmp_path / "three.yaml"
    path.write_text(n_link_bodies_yaml(3))
    compiled = compile_model(path)
    p = compiled.parameters({"l2": 0.7, "m3": 2.5})
    oracle = _kane_rates(3, dict(zip(compiled.parameter_names, p)))
    for x in _random_states(compiled, 10, seed=5):
        np.testing.assert_allclose(_rates(compiled, x, p), oracle(x), rtol=SAME_EQUATIONS, atol=SAME_EQUATIONS)


def test_rrd_holds_one_pose_per_body_per_output_time(compiled_models, tmp_path):
    """Each body's Transform3D rows equal (r, R) of the kinematics at every stored time (quaternion → R)."""
    import pyarrow as pa
    from rerun.chunk import RrdReader

    from mechc.log import write_rrd
    from mechc.log.rerun_bodies import body_logger

    compiled = compiled_models("spherical_pendulum")
    run = compiled.simulate(duration=1.0, dt=0.05)
    path = write_rrd(run, tmp_path / "bodies.rrd", extra_logger=body_logger(compiled, run), spatial=True)
    poses = np.empty((len(run.times), 3, 12))
    compiled.module.body_poses(run.times, run.states, compiled.parameters(), poses)
    for b, name in enumerate(compiled.module.BODY_NAMES):
        chunks = RrdReader(path).stream().filter(content=f"/world/{name}", is_static=False).to_chunks()
        table = pa.concat_tables([pa.Table.from_batches([c.to_record_batch()]) for c in chunks],
                                 promote_options="permissive").sort_by("step")  # fmt: skip
        assert table.num_rows == len(run.times)
        translation = np.array(table["Transform3D:translation"].combine_chunks().to_pylist()).reshape(-1, 3)
        x, y, z, w = np.array(table["Transform3D:quaternion"].combine_chunks().to_pylist()).reshape(-1, 4).T
        R = poses[:, b, 3:].reshape(-1, 3, 3)
        np.testing.assert_allclose(translation, poses[:, b, :3], atol=1e-6)  # stored as float32
        np.testing.assert_allclose(1 - 2 * (y * y + z * z), R[:, 0, 0], atol=1e-6)
        np.testing.assert_allclose(2 * (x * z + y * w), R[:, 0, 2], atol=1e-6)
        # rows of R are orthonormal: R is a rotation at every row
        np.testing.assert_allclose(np.einsum("kij,kil->kjl", R, R), np.broadcast_to(np.eye(3), R.shape), atol=1e-12)


def test_inspect_prints_the_rod_centre_of_mass_and_pivot_inertia():
    """Rod at θ0: centre of mass (l/2)(sin θ0, −cos θ0, 0); principal moments about it 0, m l²/12, m l²/12."""
    from typer.testing import CliRunner

    from mechc.cli import app

    result = CliRunner().invoke(app, ["inspect", str(MODELS / "rigid_rod_pendulum.yaml")])
    assert result.exit_code == 0, result.output
    m, l, theta = 1.2, 0.9, 0.3
    centre = np.array([l / 2 * math.sin(theta), -l / 2 * math.cos(theta), 0.0])
    assert f"total mass = {m:.6g},  centre of mass = {np.array2string(centre, precision=4)}" in result.output
    assert np.array2string(np.array([0.0, m * l**2 / 12, m * l**2 / 12]), precision=6) in result.output
