"""Linearising bodies on quaternion joints in a minimal attitude error (mechc/linearize/attitude_error.py).

* A spherical pendulum: a rigid body on a spherical joint at the pivot, its centre of mass a distance d
  below it, principal moments (A1, A2, C) about the centre of mass. Hanging at rest, a small rotation δθ
  about the body's x or y axis obeys (A_i + m d²) δθ̈_i = −m g d δθ_i (the pivot's moment, parallel
  axes), so λ = ±i √(m g d / (A_i + m d²)) for i = 1, 2; a turn about the vertical moves no weight:
  λ = 0 twice (δθ_z and ω_z, a Jordan block).
* A torque-free body on a quaternion free joint spinning at ω0 about its intermediate principal axis:
  Euler's equations give the growth rate λ = ω0 √((I2 − I1)(I3 − I2)/(I1 I3)).
* In every case A, B and C agree with a central difference of the compiled right-hand side written in the
  error coordinates: q = q0 ⊗ (1, δθ/2)/|·|, δθ = 2 vec(q0(t)* ⊗ q) with q0(t) the reference attitude
  moving at q̇0 = f_q(x0), so d δθ/dt = 2 vec(q̇0* ⊗ q + q0* ⊗ f_q(x)).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechc.linearize import linearize
from mechc.pipeline import compile_model
from mechc.schema import validate
from mechc.source import load_source_text

from .conftest import MODELS

M, D, G, A1, A2, C = 2.0, 0.5, 9.81, 0.03, 0.04, 0.02

SPHERICAL_PENDULUM = f"""\
mechc: 1
name: spherical_pendulum_quaternion
parameters:
  m: {{value: {M}, unit: kg}}
  d: {{value: {D}, unit: m}}
  g: {{value: {G}, unit: m/s^2}}
  A1: {A1}
  A2: {A2}
  C: {C}
  k: 0.0
inputs:
  torque_z: 0.0
bodies:
  ball:
    joint: {{type: spherical, initial: {{zyx: [0.0, 0.0, 0.0]}}}}
    mass: m
    centre_of_mass: [0, 0, -d]
    inertia: {{about: centre_of_mass, moments: [A1, A2, C]}}
gravity: [0, 0, -g]
loads:
  drive: {{body: ball, torque: [0, 0, torque_z], frame: body}}
simulate: {{duration: 1.0, dt: 0.01}}
"""


@pytest.fixture(scope="module")
def pendulum():
    return compile_model(validate(load_source_text(SPHERICAL_PENDULUM, file="spherical_pendulum.yaml")))


def _quaternion_product(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])  # fmt: skip


def _conjugate(q):
    return np.array([q[0], -q[1], -q[2], -q[3]])


def _error_rhs(compiled, lin, x0, prefixes):
    """The right-hand side in the reduced coordinates: the error states (relative to the moving q0) and every other state."""
    names = list(compiled.state_names)
    reduced = list(lin.state_names)
    p = compiled.parameter_defaults
    blocks = [([names.index(f"{b}q{c}") for c in "wxyz"], [reduced.index(f"{b}attitude_error_{c}") for c in "xyz"])
              for b in prefixes]  # fmt: skip
    others = [(reduced.index(n), names.index(n)) for n in reduced if n in names]
    f0 = np.empty(len(names))
    assert compiled.kernels.rhs(0.0, x0, p, f0) == 0

    def state(z):
        x = x0.copy()
        for quaternion, errors in blocks:
            q = _quaternion_product(x0[quaternion], np.concatenate([[1.0], 0.5 * z[errors]]))
            x[quaternion] = q / np.linalg.norm(q)
        for j, i in others:
            x[i] = x0[i] + z[j]
        return x

    def rhs(z):
        x = state(z)
        f = np.empty(len(names))
        assert compiled.kernels.rhs(0.0, x, p, f) == 0
        out = np.empty(len(reduced))
        for quaternion, errors in blocks:
            rate = _quaternion_product(_conjugate(f0[quaternion]), x[quaternion])
            rate += _quaternion_product(_conjugate(x0[quaternion]), f[quaternion])
            out[errors] = 2.0 * rate[1:]
        for j, i in others:
            out[j] = f[i]
        return out

    return rhs


def _central_difference(function, n, h=1e-6):
    columns = []
    for j in range(n):
        step = np.zeros(n)
        step[j] = h
        columns.append((function(step) - function(-step)) / (2 * h))
    return np.column_stack(columns)


def test_spherical_pendulum_hangs_with_two_closed_form_pairs_and_a_zero_spin_mode(pendulum):
    lin = linearize(pendulum)
    assert lin.state_names == ("ball_attitude_error_x", "ball_attitude_error_y", "ball_attitude_error_z",
                               "ball_wx", "ball_wy", "ball_wz")  # fmt: skip
    assert lin.reduced_from == pendulum.state_names and lin.state_units == ("rad",) * 3 + ("rad/s",) * 3
    eigenvalues = np.linalg.eigvals(lin.A)
    frequencies = sorted(eigenvalues.imag[eigenvalues.imag > 0])
    expected = sorted(math.sqrt(M * G * D / (A + M * D**2)) for A in (A1, A2))
    np.testing.assert_allclose(frequencies, expected, rtol=1e-12)
    assert np.abs(eigenvalues.real).max() <= 1e-12
    assert np.sum(np.abs(eigenvalues) <= 1e-12) == 2  # the spin about the vertical
    np.testing.assert_allclose(lin.B[:, 0], [0, 0, 0, 0, 0, 1 / C], atol=1e-12)  # the torque spins it up


def test_spherical_pendulum_jacobian_agrees_with_a_central_difference_in_the_error_coordinates(pendulum):
    """Away from rest (tilted, turning): A = ∂ẋ_r/∂x_r with the moving reference attitude."""
    x0 = np.array(pendulum.initial_state)
    names = list(pendulum.state_names)
    q = np.array([0.9, 0.3, -0.2, 0.25])
    x0[[names.index(f"ball_q{c}") for c in "wxyz"]] = q / np.linalg.norm(q)
    x0[[names.index(f"ball_w{c}") for c in "xyz"]] = [0.7, -1.2, 2.0]
    lin = linearize(pendulum, x=x0)
    rhs = _error_rhs(pendulum, lin, x0, ["ball_"])
    fd = _central_difference(rhs, len(lin.state_names))
    np.testing.assert_allclose(lin.A, fd, atol=1e-7 * max(1.0, np.abs(fd).max()))


@pytest.fixture(scope="module")
def free_body():
    return compile_model(MODELS / "free_rigid_body_quaternion.yaml")


def _spinning(compiled, omega):
    names = list(compiled.state_names)
    x = np.array(compiled.initial_state, dtype=float)
    q = np.array([0.8, -0.1, 0.5, 0.3])  # away from the identity, so q0 enters the basis
    x[[names.index(f"body_q{c}") for c in "wxyz"]] = q / np.linalg.norm(q)
    x[[names.index(f"body_w{c}") for c in "xyz"]] = omega
    x[[names.index(n) for n in ("x_dot", "y_dot", "z_dot")]] = [0.4, -0.3, 1.0]
    return x


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_free_body_spin_is_unstable_only_about_the_intermediate_axis(free_body, axis):
    I1, I2, I3 = 10.0, 20.0, 26.0  # models/free_rigid_body_quaternion.yaml
    omega0 = 3.0
    lin = linearize(free_body, x=_spinning(free_body, omega0 * np.eye(3)[axis]))
    assert len(lin.state_names) == 12 and "body_attitude_error_y" in lin.state_names
    growth = np.linalg.eigvals(lin.A).real.max()
    if axis == 1:
        assert growth == pytest.approx(omega0 * math.sqrt((I2 - I1) * (I3 - I2) / (I1 * I3)), rel=1e-9)
    else:
        assert abs(growth) <= 1e-9


def test_free_body_jacobian_agrees_with_a_central_difference_in_the_error_coordinates(free_body):
    x0 = _spinning(free_body, [1.0, 15.0, 1.0])
    lin = linearize(free_body, x=x0)
    rhs = _error_rhs(free_body, lin, x0, ["body_"])
    fd = _central_difference(rhs, len(lin.state_names))
    np.testing.assert_allclose(lin.A, fd, atol=1e-7 * max(1.0, np.abs(fd).max()))


def test_heavy_top_is_linearised_in_its_attitude_error():
    from typer.testing import CliRunner

    from mechc.cli import app

    result = CliRunner().invoke(app, ["linearize", str(MODELS / "heavy_top.yaml")])
    assert result.exit_code == 0, result.output
    assert "quaternions as attitude errors: in the independent states top_attitude_error_x" in result.output
    compiled = compile_model(MODELS / "heavy_top.yaml")
    x0 = np.array(compiled.initial_state)
    lin = linearize(compiled, x=x0)
    assert len(lin.state_names) == 6 and lin.basis.shape == (7, 6)
    rhs = _error_rhs(compiled, lin, x0, ["top_"])
    fd = _central_difference(rhs, 6)
    np.testing.assert_allclose(lin.A, fd, atol=1e-7 * max(1.0, np.abs(fd).max()))
