"""Rotations (notes §2.8–2.12), Euler-angle rates (2.84–2.87) and inertia (3.42–3.44), symbolically."""

from __future__ import annotations

import numpy as np
import pytest
import symengine as se
import sympy

from mechc.kinematics.euler_rates import (body_rate_inverse, body_rate_matrix, reference_rate_inverse,
                                          reference_rate_matrix)  # fmt: skip
from mechc.kinematics.inertia import centre_of_mass_inertia, inertia_matrix, parallel_axis, principal_axes, shape_inertia
from mechc.kinematics.rotation import axis_angle, quaternion_from_matrix, rotation_x, rotation_y, rotation_z, skew, zyx

phi, theta, psi, mu = (se.Symbol(n) for n in ("phi", "theta", "psi", "mu"))


def _sympy(matrix):
    return sympy.Matrix([[sympy.sympify(e._sympy_() if isinstance(e, se.Basic) else e) for e in row] for row in matrix])


def _zero(matrix) -> bool:
    return sympy.simplify(matrix) == sympy.zeros(*matrix.shape)


@pytest.mark.parametrize("rotation", [rotation_x(mu), rotation_y(mu), rotation_z(mu), zyx(phi, theta, psi)])
def test_rotations_are_orthogonal_with_determinant_one(rotation):
    R = _sympy(rotation)
    assert _zero(R * R.T - sympy.eye(3))
    assert sympy.simplify(R.det() - 1) == 0


@pytest.mark.parametrize("axis, single", [((1, 0, 0), rotation_x), ((0, 1, 0), rotation_y), ((0, 0, 1), rotation_z)])
def test_rotation_formula_equals_single_axis_matrices(axis, single):
    """R(n, μ) of eq. 2.56 with n a coordinate axis is (2.57)–(2.59)."""
    assert _zero(_sympy(axis_angle(axis, mu)) - _sympy(single(mu)))


def test_rotation_formula_rotates_about_a_general_axis():
    """R(n, μ) n = n, and R(n, μ) u = (1 − cos μ)(u·n) n + u cos μ + n × u sin μ (eq. 2.52)."""
    n = np.array([1.0, 2.0, -2.0]) / 3.0
    R = np.array(_sympy(axis_angle(tuple(sympy.Rational(int(3 * c), 3) for c in n), sympy.Rational(7, 10)))).astype(float)
    u = np.array([0.3, -1.1, 0.4])
    expected = (1 - np.cos(0.7)) * u.dot(n) * n + u * np.cos(0.7) + np.cross(n, u) * np.sin(0.7)
    np.testing.assert_allclose(R @ n, n, atol=1e-15)
    np.testing.assert_allclose(R @ u, expected, atol=1e-15)


def test_zyx_composition_equals_eq_2_64():
    s, c = sympy.sin, sympy.cos
    f, t, p = sympy.symbols("phi theta psi")
    expected = sympy.Matrix([
        [c(p) * c(t), -s(p) * c(f) + c(p) * s(t) * s(f), s(p) * s(f) + c(p) * c(f) * s(t)],
        [s(p) * c(t), c(p) * c(f) + s(f) * s(t) * s(p), -c(p) * s(f) + s(p) * c(f) * s(t)],
        [-s(t), c(t) * s(f), c(t) * c(f)],
    ])  # fmt: skip
    assert _zero(_sympy(zyx(phi, theta, psi)) - expected)


def test_skew_is_the_cross_product():
    u, v = np.array([0.2, -1.0, 3.0]), np.array([1.5, 0.5, -0.7])
    S = np.array(_sympy(skew(tuple(sympy.nsimplify(x) for x in u)))).astype(float)
    np.testing.assert_allclose(S @ v, np.cross(u, v), atol=1e-15)


def test_euler_rate_maps_invert_each_other_away_from_the_singularity():
    """E_a E_a⁻¹ = E_d E_d⁻¹ = 𝟙 (eqs. 2.84–2.87) wherever cos θ ≠ 0, and det E = cos θ."""
    Ea, Ed = _sympy(reference_rate_matrix(phi, theta, psi)), _sympy(body_rate_matrix(phi, theta, psi))
    assert _zero(Ea * _sympy(reference_rate_inverse(phi, theta, psi)) - sympy.eye(3))
    assert _zero(Ed * _sympy(body_rate_inverse(phi, theta, psi)) - sympy.eye(3))
    t = sympy.Symbol("theta")
    assert sympy.simplify(Ed.det() - sympy.cos(t)) == 0
    assert sympy.simplify(Ea.det() - sympy.cos(t)) == 0


def test_body_rates_are_the_angular_velocity_of_the_zyx_matrix():
    """S(ω^b) = Rᵀ Ṙ (eq. 2.77) with ω^b = E_d Θ̇ (2.85), for Θ(t) arbitrary functions."""
    tt = sympy.Symbol("t")
    f, t_, p = (sympy.Function(n)(tt) for n in ("phi", "theta", "psi"))
    symbols = {se.Symbol("phi"): f, se.Symbol("theta"): t_, se.Symbol("psi"): p}
    R = _sympy(zyx(phi, theta, psi)).subs(symbols)
    S = sympy.simplify(R.T * R.diff(tt))
    omega = _sympy(body_rate_matrix(phi, theta, psi)).subs(symbols) * sympy.Matrix([f.diff(tt), t_.diff(tt), p.diff(tt)])
    assert _zero(sympy.Matrix([S[2, 1], S[0, 2], S[1, 0]]) - omega)


def test_parallel_axis_theorem_hand_computed():
    """A point mass m at r = (1, 2, 0) about the origin: I = m (rᵀr 𝟙 − r rᵀ) = m [[4, −2, 0], [−2, 1, 0], [0, 0, 5]]."""
    m = sympy.Rational(3)
    I = _sympy(parallel_axis(inertia_matrix((0, 0, 0)), se.Integer(3), (se.Integer(1), se.Integer(2), se.Integer(0))))
    assert I == m * sympy.Matrix([[4, -2, 0], [-2, 1, 0], [0, 0, 5]])
    # A rod of length l about its end: m l²/12 + m (l/2)² = m l²/3 across it.
    ms, l = se.Symbol("m"), se.Symbol("l")
    end = _sympy(parallel_axis(shape_inertia("rod", ms, {"length": l}), ms, (l / 2, 0, 0)))
    assert sympy.simplify(end[1, 1] - end[2, 2]) == 0 and sympy.simplify(end[1, 1] - sympy.Symbol("m") * sympy.Symbol("l") ** 2 / 3) == 0
    assert end[0, 0] == 0
    back = _sympy(centre_of_mass_inertia(parallel_axis(shape_inertia("box", ms, {"size": (1, 2, 3)}), ms, (l, 1, 0)), ms, (l, 1, 0)))
    assert _zero(back - _sympy(shape_inertia("box", ms, {"size": (1, 2, 3)})))


def test_principal_axes_of_a_hand_computed_matrix():
    """[[2, −1, 0], [−1, 2, 0], [0, 0, 3]]: moments 1, 3, 3 with the first axis (1, 1, 0)/√2 (eqs. 3.43–3.44)."""
    I = np.array([[2.0, -1.0, 0.0], [-1.0, 2.0, 0.0], [0.0, 0.0, 3.0]])
    moments, axes = principal_axes(I)
    np.testing.assert_allclose(moments, [1.0, 3.0, 3.0], atol=1e-14)
    assert abs(abs(axes[:, 0] @ np.array([1.0, 1.0, 0.0]) / np.sqrt(2)) - 1) < 1e-14
    np.testing.assert_allclose(axes @ np.diag(moments) @ axes.T, I, atol=1e-14)
    assert np.linalg.det(axes) == pytest.approx(1.0)


def test_quaternions_reproduce_the_rotation_matrices():
    rng = np.random.default_rng(4)
    angles = rng.uniform(-3, 3, size=(50, 3))
    R = np.array([np.array(_sympy(zyx(*map(sympy.Float, a)))).astype(float) for a in angles])
    x, y, z, w = quaternion_from_matrix(R).T
    back = np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], axis=1)  # fmt: skip
    np.testing.assert_allclose(back, R, atol=1e-13)


def test_quaternions_of_half_turns_and_identity_raise_no_floating_point_warning():
    """Each Shepperd branch divides only its own rows: a batch of the identity and half turns about x, y and z
    (each picks another branch, and zeroes the others' divisors) gives exact quaternions and no RuntimeWarning."""
    R = np.array([np.eye(3), np.diag([1.0, -1, -1]), np.diag([-1.0, 1, -1]), np.diag([-1.0, -1, 1])])
    with np.errstate(all="raise"):
        q = quaternion_from_matrix(R)
    np.testing.assert_array_equal(np.abs(q), [[0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
