"""Body poses and angular velocities in the CSV/Parquet tables, against closed forms and finite differences."""

from __future__ import annotations

import math

import numpy as np
import pyarrow.parquet as pq
import pytest

from mechc.log import write_csv, write_parquet
from mechc.log import body_columns as body_columns_module
from mechc.log.body_columns import body_column_names
from mechc.pipeline import compile_model

ROUNDING = 1e-12  # closed forms vs the kernels: a few operations on numbers of order 1
FINITE_DIFFERENCE = 2e-6  # central differences of R over h = 1e-5 s: error ~ h^2 |d3R/dt3| plus 1e-16 / h

PRESCRIBED = """
mechc: 1
name: turntable
parameters: {m: 1.0, l: 0.7, g: 9.81, w: 1.3}
coordinates: {q: 0.3}
bodies:
  table:
    joint: {type: revolute, axis: [0, 1, 0], coordinate: w*t + 0.2*sin(3*t)}
    mass: m
    centre_of_mass: [l, 0, 0]
  arm:
    parent: table
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    offset: [l, 0, 0]
    mass: m
    centre_of_mass: [l, 0, 0]
gravity: [0, -g, 0]
simulate: {duration: 1.0, dt: 0.01}
"""


def _read_csv(path):
    with open(path, encoding="utf-8") as file:
        header = file.readline().strip().split(",")
    values = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: values[:, k] for k, name in enumerate(header)}


def _wrap(angle):
    return np.angle(np.exp(1j * angle))


def test_planar_manipulator_columns_equal_the_forward_kinematics(compiled_models, tmp_path):
    """Link 2 of the manipulator: origin at the elbow (l1 cos ψ1, l1 sin ψ1, 0) (notes eq. 2.102), rotated about z
    by ψ1 + ψ2: quaternion ±(cos, sin)((ψ1 + ψ2)/2) on w and z, Euler ψ = ψ1 + ψ2, ω = (0, 0, ψ̇1 + ψ̇2)."""
    compiled = compiled_models("planar_manipulator")
    run = compiled.simulate(duration=2.0)
    table = _read_csv(write_csv(run, tmp_path / "arm.csv", model=compiled))
    psi1, psi2, rate1, rate2 = (run.column(n) for n in ("psi1", "psi2", "psi1_dot", "psi2_dot"))
    l1 = run.parameters["l1"]
    np.testing.assert_allclose(table["link2.x"], l1 * np.cos(psi1), atol=ROUNDING)
    np.testing.assert_allclose(table["link2.y"], l1 * np.sin(psi1), atol=ROUNDING)
    np.testing.assert_array_equal(table["link2.z"], 0.0)
    half = (psi1 + psi2) / 2
    sign = np.sign(table["link2.qw"] * np.cos(half) + table["link2.qz"] * np.sin(half))
    np.testing.assert_allclose(table["link2.qw"], sign * np.cos(half), atol=ROUNDING)
    np.testing.assert_allclose(table["link2.qz"], sign * np.sin(half), atol=ROUNDING)
    np.testing.assert_allclose(_wrap(table["link2.psi"] - (psi1 + psi2)), 0.0, atol=ROUNDING)
    np.testing.assert_allclose(table["link2.phi"], 0.0, atol=ROUNDING)
    np.testing.assert_allclose(table["link2.wz"], rate1 + rate2, rtol=ROUNDING, atol=ROUNDING)
    np.testing.assert_allclose(table["link1.wz"], rate1, rtol=ROUNDING, atol=ROUNDING)
    np.testing.assert_array_equal(table["link2.wx"], 0.0)
    # The quaternion's sign never jumps between rows (q and −q are one rotation).
    q = np.stack([table[f"link2.q{c}"] for c in "wxyz"], axis=1)
    assert np.all(np.einsum("ij,ij->i", q[1:], q[:-1]) > 0)


def test_double_pendulum_bob_positions(compiled_models, tmp_path):
    """double_pendulum_bodies: rod 2's frame sits at bob 1, (l1 sin θ1, −l1 cos θ1, 0) (notes eq. 2.102)."""
    compiled = compiled_models("double_pendulum_bodies")
    run = compiled.simulate(duration=1.0)
    table = _read_csv(write_csv(run, tmp_path / "dp.csv", model=compiled))
    theta1, l1 = run.column("theta1"), run.parameters["l1"]
    np.testing.assert_allclose(table["rod2.x"], l1 * np.sin(theta1), atol=ROUNDING)
    np.testing.assert_allclose(table["rod2.y"], -l1 * np.cos(theta1), atol=ROUNDING)
    np.testing.assert_allclose(table["rod1.x"], 0.0, atol=0)
    np.testing.assert_allclose(table["rod2.wz"], run.column("theta1_dot") + run.column("theta2_dot"), atol=ROUNDING)


def _omega_by_finite_differences(compiled, run, h=1e-5):
    """vee(Ṙ Rᵀ) with Ṙ the central difference of R(t, q) along (1, q̇): R depends on t and q only, so moving
    the coordinates by ± h q̇ (rates left alone) is the directional derivative Ṙ = ∂R/∂t + Σ ∂R/∂q_i q̇_i."""
    p = np.array([run.parameters[n] for n in compiled.parameter_names])
    n = len(compiled.coordinate_names)
    rates = np.zeros_like(run.states)
    rates[:, :n] = run.states[:, n:]
    bodies = len(compiled.module.BODY_NAMES)

    def rotations(sign):
        out = np.empty((len(run.times), bodies, 12))
        compiled.module.body_poses(run.times + sign * h, run.states + sign * h * rates, p, out)
        return out[:, :, 3:].reshape(len(run.times), bodies, 3, 3)

    ahead, behind = rotations(+1), rotations(-1)
    R = (ahead + behind) / 2
    W = np.einsum("kbij,kblj->kbil", (ahead - behind) / (2 * h), R)
    return np.stack([W[..., 2, 1], W[..., 0, 2], W[..., 1, 0]], axis=-1)


@pytest.mark.parametrize("name", ["spherical_pendulum", "free_rigid_body"])
def test_spatial_angular_velocities_equal_the_rate_of_the_rotation(compiled_models, tmp_path, name):
    """[ω]× = Ṙ Rᵀ (notes eq. 2.73) for every body of a 3-joint chain and of a free body (ZYX angles, eq. 2.85)."""
    compiled = compiled_models(name)
    run = compiled.simulate(duration=0.5, dt=0.05)
    table = _read_csv(write_csv(run, tmp_path / "spatial.csv", model=compiled))
    expected = _omega_by_finite_differences(compiled, run)
    for b, body in enumerate(compiled.module.BODY_NAMES):
        got = np.stack([table[f"{body}.w{c}"] for c in "xyz"], axis=1)
        scale = max(1.0, float(np.max(np.abs(expected[:, b]))))
        np.testing.assert_allclose(got, expected[:, b], atol=FINITE_DIFFERENCE * scale, err_msg=body)


def test_free_body_euler_columns_are_its_coordinates(compiled_models, tmp_path):
    """The free joint's ZYX angles (φ, θ, ψ) are read back from R (|θ| < π/2 on this run)."""
    compiled = compiled_models("free_rigid_body")
    run = compiled.simulate(duration=0.5, dt=0.05)
    table = _read_csv(write_csv(run, tmp_path / "box.csv", model=compiled))
    for angle in ("phi", "theta", "psi"):
        np.testing.assert_allclose(_wrap(table[f"box.{angle}"] - run.column(angle)), 0.0, atol=1e-9)


def test_prescribed_joint_rate_is_differentiated(tmp_path):
    """A turntable driven by θ(t) = w t + 0.2 sin 3t about y: ω_table = (0, w + 0.6 cos 3t, 0); the arm on it
    adds q̇ about its own z axis, R_arm e_z."""
    path = tmp_path / "turntable.yaml"
    path.write_text(PRESCRIBED, encoding="utf-8")
    compiled = compile_model(path)
    run = compiled.simulate()
    table = _read_csv(write_csv(run, tmp_path / "turntable.csv", model=compiled))
    w, t = run.parameters["w"], run.times
    np.testing.assert_allclose(table["table.wy"], w + 0.6 * np.cos(3 * t), rtol=ROUNDING, atol=ROUNDING)
    np.testing.assert_allclose(table["table.wx"], 0.0, atol=ROUNDING)
    theta = w * t + 0.2 * np.sin(3 * t)
    arm_z = np.stack([np.sin(theta), np.zeros_like(t), np.cos(theta)], axis=1)  # R_y(θ) e_z
    expected = np.stack([np.zeros_like(t), w + 0.6 * np.cos(3 * t), np.zeros_like(t)], axis=1)
    expected += arm_z * run.column("q_dot")[:, None]
    got = np.stack([table[f"arm.w{c}"] for c in "xyz"], axis=1)
    np.testing.assert_allclose(got, expected, atol=1e-11)


def test_parquet_has_the_same_columns_and_constraint_forces_are_named(compiled_models, tmp_path):
    compiled = compiled_models("planar_manipulator")
    run = compiled.simulate(duration=0.5)
    csv = _read_csv(write_csv(run, tmp_path / "arm.csv", model=compiled))
    parquet = pq.read_table(write_parquet(run, tmp_path / "arm.parquet", model=compiled))
    assert parquet.column_names == list(csv)
    assert parquet.column_names[: len(run.names)] == list(run.names)
    assert parquet.column_names[len(run.names):] == [c for b in ("link1", "link2") for c in body_column_names(b)]
    for name in ("link2.qw", "link2.wz", "tool_x"):
        np.testing.assert_array_equal(parquet[name].to_numpy(), csv[name])

    cartesian = compiled_models("pendulum_cartesian")
    swing = cartesian.simulate(duration=0.5)
    columns = pq.read_table(write_parquet(swing, tmp_path / "swing.parquet", model=cartesian))
    assert "rod" not in columns.column_names
    np.testing.assert_array_equal(columns["lambda_rod"].to_numpy(), swing.column("rod"))
    assert "rod_position_residual" in columns.column_names
    # Without the model the writer finds λ by its residual; with neither a model nor bodies: no body columns.
    assert "lambda_rod" in _read_csv(write_csv(swing, tmp_path / "swing.csv"))


def test_body_columns_on_request(compiled_models, tmp_path, monkeypatch):
    """Off with body_columns=False; over the default limit of bodies only with body_columns=True."""
    compiled = compiled_models("planar_manipulator")
    run = compiled.simulate(duration=0.2)
    assert "link1.x" not in _read_csv(write_csv(run, tmp_path / "off.csv", model=compiled, body_columns=False))
    monkeypatch.setattr(body_columns_module, "DEFAULT_BODY_LIMIT", 1)
    monkeypatch.setattr("mechc.log.table.DEFAULT_BODY_LIMIT", 1)
    assert "link1.x" not in _read_csv(write_csv(run, tmp_path / "many.csv", model=compiled))
    assert "link1.x" in _read_csv(write_csv(run, tmp_path / "asked.csv", model=compiled, body_columns=True))
    assert math.isfinite(_read_csv(write_csv(run, tmp_path / "asked.csv", model=compiled, body_columns=True))["link2.wz"][-1])
