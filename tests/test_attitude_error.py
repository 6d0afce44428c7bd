"""Linearising a quaternion vehicle in a minimal attitude error (mechc/linearize/attitude_error.py).

Torque-free spin ω0 about principal axis k of I = diag(I1, I2, I3) (models/free_rigid_body_vehicle.yaml:
10, 20, 26 kg m²). Euler's equations I_i ω̇_i = (I_j − I_k) ω_j ω_k, linearised at ω = ω0 e_k for the two
other axes i, j: I_i δω̇_i = (I_j − I_k) ω0 δω_j, I_j δω̇_j = (I_k − I_i) ω0 δω_i, so

    λ² = ω0² (I_j − I_k)(I_k − I_i) / (I_i I_j):

negative (pure imaginary λ) about the minor and the major axis, positive about the intermediate one,
λ = ω0 √((I2 − I1)(I3 − I2)/(I1 I3)). The attitude error δθ (R = R0 (I + S(δθ))) obeys
δθ̇ = δω − ω0 × δθ, and the NED position ṗ = R ν_lin gives δṗ = R0 δν_lin − R0 S(ν_lin,0) δθ.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechc.kinematics import quaternion
from mechc.linearize import linearize
from mechc.linearize.attitude_error import ERROR_NAMES

INERTIA = (10.0, 20.0, 26.0)
OMEGA0 = 3.0
ATTITUDE = (0.3, -0.4, 1.1)  # phi, theta, psi: away from the identity, so q0 enters T
LINEAR = (1.0, -0.5, 2.0)  # u, v, w


def _skew(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def _linearise(compiled, axis: int):
    names = list(compiled.state_names)
    x = np.zeros(len(names))
    for name, value in zip(("qw", "qx", "qy", "qz"), quaternion.from_zyx(*ATTITUDE)):
        x[names.index(name)] = value
    for name, value in zip(("u", "v", "w"), LINEAR):
        x[names.index(name)] = value
    x[names.index(("p", "q", "r")[axis])] = OMEGA0
    return linearize(compiled, x=x), x


@pytest.fixture(scope="module")
def body(compiled_models):
    return compiled_models("free_rigid_body_vehicle")


def test_quaternion_is_replaced_by_three_attitude_errors_with_their_kinematics(body):
    lin, x = _linearise(body, axis=1)
    assert len(lin.state_names) == 12 and set(ERROR_NAMES) <= set(lin.state_names)
    assert not {"qw", "qx", "qy", "qz"} & set(lin.state_names)
    s = list(lin.state_names)
    err = [s.index(e) for e in ERROR_NAMES]
    rates = [s.index(n) for n in ("p", "q", "r")]
    position = [s.index(n) for n in ("x", "y", "z")]
    linear = [s.index(n) for n in ("u", "v", "w")]
    omega0 = np.array([0.0, OMEGA0, 0.0])
    np.testing.assert_allclose(lin.A[np.ix_(err, err)], -_skew(omega0), atol=1e-12)
    np.testing.assert_allclose(lin.A[np.ix_(err, rates)], np.eye(3), atol=1e-12)
    R0 = np.array(quaternion.rotation(quaternion.from_zyx(*ATTITUDE)), dtype=float)
    np.testing.assert_allclose(lin.A[np.ix_(position, linear)], R0, atol=1e-12)
    np.testing.assert_allclose(lin.A[np.ix_(position, err)], -R0 @ _skew(LINEAR), atol=1e-12)
    assert lin.basis.shape == (13, 12)


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_spin_is_stable_about_the_major_and_minor_axes_and_unstable_about_the_intermediate(body, axis):
    lin, _ = _linearise(body, axis)
    k = axis
    i, j = [a for a in range(3) if a != k]
    Ii, Ij, Ik = INERTIA[i], INERTIA[j], INERTIA[k]
    lam2 = OMEGA0**2 * (Ij - Ik) * (Ik - Ii) / (Ii * Ij)
    eigenvalues = np.linalg.eigvals(lin.A)
    if axis == 1:  # intermediate
        growth = OMEGA0 * math.sqrt((INERTIA[1] - INERTIA[0]) * (INERTIA[2] - INERTIA[1]) / (INERTIA[0] * INERTIA[2]))
        assert lam2 > 0 and math.sqrt(lam2) == pytest.approx(growth, rel=1e-12)
        assert eigenvalues.real.max() == pytest.approx(growth, rel=1e-9)
    else:
        assert lam2 < 0
        assert np.abs(eigenvalues.real).max() < 1e-9  # every mode on the imaginary axis
        assert np.abs(eigenvalues.imag).max() >= math.sqrt(-lam2) - 1e-9
        assert min(abs(e - 1j * math.sqrt(-lam2)) for e in eigenvalues) < 1e-9  # the nutation frequency
