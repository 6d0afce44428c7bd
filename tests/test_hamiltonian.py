"""Hamiltonian and port-Hamiltonian models, structure-preserving integrators and IDA-PBC (notes 4.10–4.14)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy

from mechc.pipeline import derive_model, load_model
from mechc.simulate import RK4, DiscreteGradient, Dopri5, ImplicitMidpoint, StormerVerlet

from .conftest import MODELS

TIGHT = Dopri5(rtol=1e-12, atol=1e-14)
# Agreement of two formulations integrated at rtol 1e-12 over 10 s (the issue asks 1e-9).
SAME_TRAJECTORY = 1e-9
# Newton tolerance 1e-13 and a quadratic H (exact 3-point quadrature): the discrete power
# balance closes to a few ulps of H ~ 10 per step.
DISCRETE_BALANCE = 1e-12
# A symplectic method's energy error at h = 0.1 on the pendulum is O(h²) and does not grow:
# its maximum over the second half of 10⁶ steps is no larger than over the first half.
NO_DRIFT_FACTOR = 1.05
# 10⁶ AVF steps: per-step quadrature error ~1e-17 and round-off ~1e-16 relative, summed at random.
ROUNDOFF_ENERGY = 1e-10


def _sym(expression, names):
    return expression._sympy_().subs({sympy.Symbol(n): sympy.Symbol(n) for n in names})


def _rates(name):
    eom = derive_model(load_model(MODELS / f"{name}.yaml"))
    return eom, {n: r._sympy_() for n, r in zip(eom.state_names, eom.rates)}


def S(name):
    return sympy.Symbol(name)


def test_pendulum_method_4_equations_1_22():
    eom, rates = _rates("pendulum_hamiltonian")
    m, l, g, theta, p = S("m"), S("l"), S("g"), S("theta"), S("p_theta")
    assert sympy.simplify(rates["theta"] - p / (m * l**2)) == 0
    assert sympy.simplify(rates["p_theta"] + m * g * l * sympy.sin(theta)) == 0


def test_example_17_equations_4_154_to_4_157():
    _, rates = _rates("mass_spring_2dof_hamiltonian")
    m1, m2, K, l0, F1, F2 = map(S, ("m1", "m2", "K", "l0", "F1", "F2"))
    q1, q2, p1, p2 = map(S, ("q1", "q2", "p_q1", "p_q2"))
    stretch = q2 - q1 - l0
    assert sympy.simplify(rates["p_q1"] - (K * stretch + F1)) == 0
    assert sympy.simplify(rates["p_q2"] - (-K * stretch + F2)) == 0
    assert sympy.simplify(rates["q1"] - p1 / m1) == 0
    assert sympy.simplify(rates["q2"] - p2 / m2) == 0


def test_example_17_same_trajectory_as_the_lagrangian_model(compiled_models):
    x0 = {"q1": 0.1, "q2": 1.6}
    lag = compiled_models("mass_spring_2dof").simulate(
        integrator=TIGHT, duration=10.0, dt=0.01, initial_state={**x0, "q1_dot": 0.3, "q2_dot": -0.2})
    ham = compiled_models("mass_spring_2dof_hamiltonian").simulate(
        integrator=TIGHT, duration=10.0, dt=0.01, initial_state={**x0, "p_q1": 0.3 * 1.0, "p_q2": -0.2 * 2.0})
    np.testing.assert_allclose(ham.column("q1"), lag.column("q1"), atol=SAME_TRAJECTORY)
    np.testing.assert_allclose(ham.column("q2"), lag.column("q2"), atol=SAME_TRAJECTORY)
    np.testing.assert_allclose(ham.column("p_q2"), 2.0 * lag.column("q2_dot"), atol=SAME_TRAJECTORY)


def test_legendre_transform_matches_lagrange_on_the_double_pendulum(tmp_path, compiled_models):
    """formulation: hamiltonian solves M(q) q̇ = p in the kernel (4.149); same motion as Lagrange."""
    from mechc.pipeline import compile_model

    text = (MODELS / "double_pendulum.yaml").read_text().replace("name: double_pendulum", "name: dp_legendre")
    path = tmp_path / "dp_legendre.yaml"
    path.write_text(text + "formulation: hamiltonian\n")
    legendre = compile_model(path)
    assert legendre.state_names == ("theta1", "theta2", "p_theta1", "p_theta2")
    a = legendre.simulate(integrator=TIGHT, duration=3.0, dt=0.01)
    b = compiled_models("double_pendulum").simulate(integrator=TIGHT, duration=3.0, dt=0.01)
    np.testing.assert_allclose(a.column("theta1"), b.column("theta1"), atol=1e-8)
    np.testing.assert_allclose(a.column("theta2_dot"), b.column("theta2_dot"), atol=1e-7)
    np.testing.assert_allclose(a.column("H"), b.column("E"), rtol=1e-9)


def test_example_18_equations_4_180_to_4_183():
    _, rates = _rates("mass_spring_2dof_phs")
    m1, m2, K, l0, d1, d2, d12 = map(S, ("m1", "m2", "K", "l0", "d1", "d2", "d12"))
    p1, p2, q1, q2 = map(S, ("p1", "p2", "q1", "q2"))
    stretch = q2 - q1 - l0
    assert sympy.simplify(rates["p1"] - (K * stretch - (d1 + d12) / m1 * p1 + d12 / m2 * p2)) == 0
    assert sympy.simplify(rates["p2"] - (-K * stretch + d12 / m1 * p1 - (d2 + d12) / m2 * p2)) == 0
    assert sympy.simplify(rates["q1"] - p1 / m1) == 0
    assert sympy.simplify(rates["q2"] - p2 / m2) == 0


def test_example_18_energy_falls_and_the_discrete_power_balance_closes(compiled_models):
    """AVF with a quadratic H: H(x') − H(x) = −h ∇H(x̄)ᵀ R ∇H(x̄) exactly (x̄ the midpoint)."""
    compiled = compiled_models("mass_spring_2dof_phs")
    h = 0.01
    run = compiled.simulate(integrator=DiscreteGradient(step=h), duration=20.0, dt=h,
                            initial_state={"p1": 1.0, "p2": -0.5, "q1": 0.2, "q2": 1.1})
    H = run.column("H")
    assert np.all(np.diff(H) <= 1e-14 * H[0]), "energy must not increase with no input (4.175)"
    v = run.parameters
    R = np.array([[v["d1"] + v["d12"], -v["d12"]], [-v["d12"], v["d2"] + v["d12"]]])
    mid = 0.5 * (run.states[1:] + run.states[:-1])
    velocities = mid[:, :2] / np.array([v["m1"], v["m2"]])  # ∂H/∂p at the midpoint
    dissipated = np.einsum("ki,ij,kj->k", velocities, R, velocities)
    residual = np.diff(H) + h * dissipated
    assert np.max(np.abs(residual)) <= DISCRETE_BALANCE * H[0]
    assert np.max(np.abs(run.column("power_balance_residual"))) <= 1e-12
    np.testing.assert_allclose(run.column("y_F1"), run.column("p1") / v["m1"], rtol=1e-14)


def test_example_19_forces_equal_4_203():
    eom = derive_model(load_model(MODELS / "energy_shaping_full.yaml"))
    m1, m2, K, l0, K1, K2, q1s, q2s = map(S, ("m1", "m2", "K", "l0", "K1", "K2", "q1s", "q2s"))
    d1, d2, d12, d1d, d2d = map(S, ("d1", "d2", "d12", "d1d", "d2d"))
    q1, q2, p1, p2 = map(S, ("q1", "q2", "p_q1", "p_q2"))
    stretch = q2 - q1 - l0
    D = sympy.Matrix([[d1 + d12, -d12], [-d12, d2 + d12]])
    Dd = sympy.diag(d1d, d2d)
    velocity = sympy.Matrix([p1 / m1, p2 / m2])
    expected = sympy.Matrix([-K * stretch, K * stretch]) - sympy.Matrix([K1 * (q1 - q1s), K2 * (q2 - q2s)]) + (D - Dd) * velocity
    for k, name in enumerate(("F1", "F2")):
        assert sympy.simplify(eom.observed_extra[name]._sympy_() - expected[k]) == 0


def test_example_19_converges_with_h_d_non_increasing(compiled_models):
    run = compiled_models("energy_shaping_full").simulate()
    v = run.parameters
    np.testing.assert_allclose(run.states[-1], [v["q1s"], v["q2s"], 0.0, 0.0], atol=1e-6)
    assert np.all(np.diff(run.column("H_d")) <= 1e-12)


def test_example_20_derives_f1_and_converges(compiled_models):
    eom = derive_model(load_model(MODELS / "energy_shaping_underactuated.yaml"))
    assert sympy.simplify(eom.observed_extra["F1"]._sympy_() + S("K1") * (S("q1") - S("q1s"))) == 0
    run = compiled_models("energy_shaping_underactuated").simulate(duration=400.0, dt=0.5)  # slowest mode decays at ~0.054/s
    v = run.parameters
    np.testing.assert_allclose(run.states[-1][:2], [v["q1s"], v["q1s"] + v["l0"]], atol=1e-6)
    assert np.all(np.diff(run.column("H_d")) <= 1e-12)


def test_double_pendulum_ida_pbc_reaches_the_target_on_a_nonlinear_mass_matrix(compiled_models):
    """Potential shaping + damping injection (4.196): H_d = T + V_d decreases, q → q*."""
    run = compiled_models("double_pendulum_ida_pbc").simulate(duration=40.0, integrator=TIGHT)
    v = run.parameters
    np.testing.assert_allclose(run.states[-1][:2], [v["a1"], v["a2"]], atol=1e-6)
    H_d = run.column("H_d")
    assert np.all(np.diff(H_d) <= 1e-9 * np.max(np.abs(H_d)))


@pytest.mark.parametrize("integrator", [ImplicitMidpoint, StormerVerlet, DiscreteGradient])
def test_structure_preserving_methods_are_second_order(compiled_models, integrator):
    compiled = compiled_models("pendulum_hamiltonian")
    reference = compiled.simulate(integrator=TIGHT, duration=2.0, dt=2.0).states[-1]
    steps = np.array([0.02, 0.01, 0.005, 0.0025])
    errors = [np.max(np.abs(compiled.simulate(integrator=integrator(step=h), duration=2.0, dt=2.0).states[-1] - reference))
              for h in steps]
    order = np.polyfit(np.log(steps), np.log(errors), 1)[0]
    assert order == pytest.approx(2.0, abs=0.1)


@pytest.mark.parametrize("integrator", [StormerVerlet(step=0.1), ImplicitMidpoint(step=0.1), DiscreteGradient(step=0.1)])
def test_energy_error_is_bounded_over_a_million_steps_where_rk4_drifts(compiled_models, integrator):
    compiled = compiled_models("pendulum_hamiltonian")

    def energy_error(method):
        run = compiled.simulate(integrator=method, duration=1e5, dt=100.0, max_steps=2_000_000)
        assert run.steps == 1_000_000
        H = run.column("H")
        return np.abs(H - H[0]) / H[0]

    error = energy_error(integrator)
    half = error.shape[0] // 2
    # The discrete gradient conserves H itself up to quadrature (cos is not a polynomial) and
    # round-off, which accumulates as a random walk: it is bounded by ROUNDOFF_ENERGY instead.
    assert np.max(error[half:]) <= NO_DRIFT_FACTOR * np.max(error[:half]) or np.max(error) <= ROUNDOFF_ENERGY
    assert np.max(error) < 0.05  # O(h²) at h = 0.1
    rk4 = energy_error(RK4(step=0.1))
    assert rk4[-1] > 0.5 and rk4[-1] > 10 * np.max(error)  # RK4 loses most of the energy: drift
