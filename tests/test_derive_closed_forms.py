"""Derived equations equal the closed forms of the lecture notes, symbolically.

Each test converts mechc's symengine result to sympy and checks that the
difference from the notes' expression simplifies to zero.
"""

from __future__ import annotations

import pytest
import sympy as sp

from mechc.pipeline import derive_model, load_model

from .conftest import MODELS


def _equations(name):
    return derive_model(load_model(MODELS / f"{name}.yaml"))


def _sym(expr):
    return expr._sympy_()


def _accelerations(eom):
    """q̈ = M⁻¹ f solved in sympy (small systems only: this is the test's oracle)."""
    n = len(eom.coordinate_names)
    M = sp.Matrix(n, n, lambda i, j: _sym(eom.mass_matrix[i][j]))
    f = sp.Matrix([_sym(e) for e in eom.forcing])
    return M.LUsolve(f)


def test_pendulum_matches_eq_1_20():
    """θ̈ = −(g/l) sin θ (notes eq. 1.20) from L of eq. 1.19."""
    (theta_ddot,) = _accelerations(_equations("pendulum"))
    g, l, theta = sp.symbols("g l theta")
    assert sp.simplify(theta_ddot - (-(g / l) * sp.sin(theta))) == 0


def test_pendulum_hamiltonian_is_total_energy_eq_4_140():
    """H = pᵀq̇ − L (4.141) equals T + V (4.140) for the pendulum (Method 4's H)."""
    eom = _equations("pendulum")
    m, g, l, theta, theta_dot = sp.symbols("m g l theta theta_dot")
    p = m * l**2 * theta_dot
    expected = p**2 / (2 * m * l**2) + m * g * l * (1 - sp.cos(theta))
    assert sp.simplify(_sym(eom.hamiltonian) - expected) == 0
    assert sp.simplify(_sym(eom.hamiltonian) - _sym(eom.energy)) == 0


def test_cylinder_on_slope_matches_eq_4_99():
    """q̈ = g sin α / (2 r) (notes eq. 4.99) for the rolling cylinder, Solution I."""
    (q_ddot,) = _accelerations(_equations("cylinder_on_slope"))
    g, alpha, r = sp.symbols("g alpha r")
    assert sp.simplify(q_ddot - g * sp.sin(alpha) / (2 * r)) == 0


def test_mass_spring_matches_example_17():
    """M = diag(m1, m2) and f = (K(q2−q1−ℓ0) + F1, −K(q2−q1−ℓ0) + F2) (eqs. 4.150, 4.154–4.155)."""
    eom = _equations("mass_spring_2dof")
    m1, m2, K, l0, F1, F2, q1, q2 = sp.symbols("m1 m2 K l0 F1 F2 q1 q2")
    M = [[_sym(e) for e in row] for row in eom.mass_matrix]
    assert M == [[m1, 0], [0, m2]]
    stretch = q2 - q1 - l0
    assert sp.simplify(_sym(eom.forcing[0]) - (K * stretch + F1)) == 0
    assert sp.simplify(_sym(eom.forcing[1]) - (-K * stretch + F2)) == 0


def test_damped_pendulum_power_is_rate_times_generalised_force():
    """The supplied power q̇ᵀQ′ (eq. 4.162) for Q′ = −c θ̇ + τ."""
    eom = _equations("damped_pendulum")
    c, theta_dot, A, w, t = sp.symbols("c theta_dot tau_amplitude omega t")
    expected = theta_dot * (-c * theta_dot + A * sp.sin(w * t))
    assert sp.simplify(_sym(eom.energy_balance.supplied) - expected) == 0


@pytest.mark.parametrize("name", ["pendulum", "double_pendulum", "mass_spring_2dof", "cylinder_on_slope"])
def test_natural_systems_hamiltonian_equals_energy(name):
    """For T quadratic in q̇ and V(q), the Legendre transform (4.141) gives H = T + V (4.140)."""
    eom = _equations(name)
    difference = sp.expand(sp.expand_trig(_sym(eom.hamiltonian) - _sym(eom.energy)))
    assert sp.simplify(difference) == 0


def test_double_pendulum_agrees_with_sympy_lagranges_method():
    """An independent derivation: sympy.physics.mechanics.LagrangesMethod on the same T and V."""
    from sympy.physics.mechanics import LagrangesMethod, dynamicsymbols

    eom = _equations("double_pendulum")
    m1, m2, l1, l2, g = sp.symbols("m1 m2 l1 l2 g")
    th1, th2 = dynamicsymbols("theta1 theta2")
    t = dynamicsymbols._t
    x1, y1 = l1 * sp.sin(th1), -l1 * sp.cos(th1)
    x2, y2 = x1 + l2 * sp.sin(th1 + th2), y1 - l2 * sp.cos(th1 + th2)
    T = m1 * (x1.diff(t) ** 2 + y1.diff(t) ** 2) / 2 + m2 * (x2.diff(t) ** 2 + y2.diff(t) ** 2) / 2
    V = m1 * g * y1 + m2 * g * y2
    method = LagrangesMethod(T - V, [th1, th2])
    method.form_lagranges_equations()
    plain = {th1.diff(t): sp.Symbol("theta1_dot"), th2.diff(t): sp.Symbol("theta2_dot")}
    plain_q = {th1: sp.Symbol("theta1"), th2: sp.Symbol("theta2")}

    def flat(expr):
        return expr.subs(plain).subs(plain_q)

    M_ref = method.mass_matrix.applyfunc(flat)
    f_ref = method.forcing.applyfunc(flat)
    for i in range(2):
        assert sp.simplify(_sym(eom.forcing[i]) - f_ref[i]) == 0
        for j in range(2):
            assert sp.simplify(_sym(eom.mass_matrix[i][j]) - M_ref[i, j]) == 0
