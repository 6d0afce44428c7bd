"""The double pendulum as an explicit Hamiltonian H = ½ pᵀM(q)⁻¹p + V(q) (notes Example 5, eqs. 4.141, 4.191).

Checked against the Lagrangian model ``double_pendulum.yaml`` (an independent derivation:
there M is built from T by differentiation and solved numerically in the kernel, here
M⁻¹ is written by hand as adj(M)/det(M)), and for the energy behaviour of the
average-vector-field discrete gradient on a non-polynomial H.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy

from mechc.pipeline import compile_model, derive_model, load_model
from mechc.simulate import DiscreteGradient, Dopri5

from .conftest import MODELS

TIGHT = Dopri5(rtol=1e-12, atol=1e-14)
# Two formulations integrated at rtol 1e-12 over 3 s of chaotic-looking motion (the issue asks ~1e-8).
SAME_ANGLES = 1e-8
# Hamilton's equations of the two derivations at one state: both are a few flops from exact (M is O(1)).
SAME_RATES = 1e-12
# AVF with 3-point Gauss–Legendre: ḡ is exact for H polynomial of degree <= 6 along the step. This H
# (cos θ2 and 1/det M) is not, so ḡ carries an O(h⁶) quadrature error and H(x') − H(x) = O(h⁷) per step.
# Measured slope 6.6 over h = 0.04 … 0.01; we require at least this.
MIN_LOCAL_ENERGY_ORDER = 6.0
# At h = 1e-3 the O(h⁷) term (~1e-19) is below round-off: the step is then limited by the Newton
# stop (relative update <= 1e-13 of |x| ~ 5) times |∇H| (up to ~40 from the m g l terms), i.e. a
# few 1e-12 at worst, and by ulps of the terms of H (~40). Measured: 1.2e-13.
ROUND_OFF_PER_STEP = 1e-12


def _mass_matrix(v, theta2):
    m1, m2, l1, l2 = v["m1"], v["m2"], v["l1"], v["l2"]
    c = np.cos(theta2)
    M11 = (m1 + m2) * l1**2 + m2 * l2**2 + 2 * m2 * l1 * l2 * c
    M12 = m2 * l2**2 + m2 * l1 * l2 * c
    return np.array([[M11, M12], [M12, m2 * l2**2]])


def _legendre_model(tmp_path):
    text = (MODELS / "double_pendulum.yaml").read_text().replace("name: double_pendulum", "name: dp_legendre_b")
    path = tmp_path / "dp_legendre_b.yaml"
    path.write_text(text + "formulation: hamiltonian\n")
    return compile_model(path)


def test_velocities_are_the_mass_matrix_of_the_lagrangian_times_p():
    """q̇ = ∂H/∂p = M⁻¹p, with M = ∂²T/∂q̇² of the Lagrangian model (eq. 4.142, p₀ = 0)."""
    lagrangian = derive_model(load_model(MODELS / "double_pendulum.yaml"))
    hamiltonian = derive_model(load_model(MODELS / "double_pendulum_hamiltonian.yaml"))
    T = lagrangian.kinetic._sympy_()
    rates = [sympy.Symbol("theta1_dot"), sympy.Symbol("theta2_dot")]
    M = sympy.Matrix(2, 2, lambda i, j: sympy.diff(T, rates[i], rates[j]))
    by_name = {n: r._sympy_() for n, r in zip(hamiltonian.state_names, hamiltonian.rates)}
    qdot = sympy.Matrix([by_name["theta1"], by_name["theta2"]])
    p = sympy.Matrix([sympy.Symbol("p_theta1"), sympy.Symbol("p_theta2")])
    assert sympy.simplify(M * qdot - p) == sympy.zeros(2, 1)


def test_hamilton_equations_equal_the_legendre_transform_at_random_states(tmp_path, compiled_models):
    explicit = compiled_models("double_pendulum_hamiltonian")
    legendre = _legendre_model(tmp_path)
    assert explicit.state_names == legendre.state_names == ("theta1", "theta2", "p_theta1", "p_theta2")
    assert explicit.parameter_names == legendre.parameter_names
    rng = np.random.default_rng(5)
    for _ in range(50):
        x = rng.uniform([-np.pi, -np.pi, -5.0, -5.0], [np.pi, np.pi, 5.0, 5.0])
        p = rng.uniform(0.5, 2.0, size=len(explicit.parameter_names))
        a, b = np.zeros(4), np.zeros(4)
        assert explicit.kernels.rhs(0.0, x, p, a) == 0 and legendre.kernels.rhs(0.0, x, p, b) == 0
        np.testing.assert_allclose(a, b, rtol=SAME_RATES, atol=SAME_RATES)


def test_same_motion_as_the_lagrangian_model(compiled_models):
    """θ(t) of both models from the same (q0, q̇0), with p0 = M(q0) q̇0, and p(t) = M(q) q̇ along the motion."""
    q0, qdot0 = {"theta1": 1.2, "theta2": -0.4}, np.array([0.3, -0.7])
    lag = compiled_models("double_pendulum").simulate(
        integrator=TIGHT, duration=3.0, dt=0.01,
        initial_state={**q0, "theta1_dot": qdot0[0], "theta2_dot": qdot0[1]})  # fmt: skip
    v = lag.parameters
    p0 = _mass_matrix(v, q0["theta2"]) @ qdot0
    ham = compiled_models("double_pendulum_hamiltonian").simulate(
        integrator=TIGHT, duration=3.0, dt=0.01, initial_state={**q0, "p_theta1": p0[0], "p_theta2": p0[1]})
    for name in ("theta1", "theta2"):
        np.testing.assert_allclose(ham.column(name), lag.column(name), atol=SAME_ANGLES)
    momenta = np.einsum("kij,kj->ki", np.array([_mass_matrix(v, th) for th in lag.column("theta2")]),
                        np.column_stack([lag.column("theta1_dot"), lag.column("theta2_dot")]))  # fmt: skip
    np.testing.assert_allclose(ham.column("p_theta1"), momenta[:, 0], atol=10 * SAME_ANGLES)
    np.testing.assert_allclose(ham.column("H"), lag.column("E"), rtol=1e-9)


def test_discrete_gradient_energy_error_is_the_quadrature_error(compiled_models):
    """Per step |H(x') − H(x)| = O(h⁷) (Gauss–Legendre error on a non-polynomial H), round-off at h = 1e-3."""
    compiled = compiled_models("double_pendulum_hamiltonian")

    def per_step(h):
        run = compiled.simulate(integrator=DiscreteGradient(step=h), duration=4.0, dt=h)
        assert run.outcome.ok and run.steps == round(4.0 / h)
        return float(np.max(np.abs(np.diff(run.column("H")))))

    steps = [0.04, 0.02, 0.01]
    order = np.polyfit(np.log(steps), np.log([per_step(h) for h in steps]), 1)[0]
    assert order >= MIN_LOCAL_ENERGY_ORDER
    assert per_step(1e-3) <= ROUND_OFF_PER_STEP
