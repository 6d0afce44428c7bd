"""The naval vessel's linear sway–roll–yaw model at 7 m/s (issue #14 item 5), derived by hand.

models/naval_vessel_4dof.yaml with the autopilot off (K_heading = 0), trimmed by the surge
force at u0 = 7 m/s (X_uau u0 |u0| + X = 0), linearised at v = p = r = phi = 0. By hand
(Fossen's rigid-body equations at r_G = (x_G, 0, z_G), eq. 3.80, linearised about (u0, 0, 0, 0)):

    (M_RB + M_A) [v̇ ṗ ṙ]ᵀ = N [v p r]ᵀ + G φ,   φ̇ = p,   ψ̇ = r,

    M_RB = [[m, −m z_G, m x_G], [−m z_G, I_xx, 0], [m x_G, 0, I_zz]],  M_A = −[[Y_v̇ Y_ṗ Y_ṙ] ...],
    N   = [[Y_auv u0, 0, Y_ur u0 − m u0], [K_auv u0, K_aup u0 + K_p, K_ur u0 + m z_G u0],
           [N_auv u0, 0, N_aur u0 − m x_G u0]],
    G   = [Y_buu u0², K_buu u0² − ρ g GM ∇, N_buau u0²]

(the quadratic terms |v| v, v |r|, φ |u v| ... have zero slope there). The classical sway–yaw
model is its (v, r) block with roll held: M_vr⁻¹ N_vr.
"""

from __future__ import annotations

import numpy as np
import pytest

from mechc.linearize import linearize, trim

U0 = 7.0
LATERAL = ("v", "p", "r", "phi")


@pytest.fixture(scope="module")
def vessel(compiled_models):
    compiled = compiled_models("naval_vessel_4dof")
    names = list(compiled.state_names)
    x = np.array(compiled.initial_state, dtype=float)
    x[names.index("u")] = U0
    point = trim(compiled, zero=["u"], free=["X_thrust"], x=x, parameters={"K_heading": 0.0})
    parameters = dict(zip(compiled.parameter_names, point.p))
    return compiled, point, parameters, linearize(compiled, x=point.x, parameters=parameters)


def _by_hand(p):
    m = p["rho"] * p["nabla"]
    x_g, z_g = p["x_G"], -(p["VCG"] - p["draught"])
    M = np.array([[m, -m * z_g, m * x_g], [-m * z_g, p["I_xx"], 0.0], [m * x_g, 0.0, p["I_zz"]]])
    M -= np.array([[p["Y_vdot"], p["Y_pdot"], p["Y_rdot"]], [p["K_vdot"], p["K_pdot"], p["K_rdot"]],
                   [p["N_vdot"], p["N_pdot"], p["N_rdot"]]])  # fmt: skip
    N = np.array([
        [p["Y_auv"] * U0, 0.0, p["Y_ur"] * U0 - m * U0],
        [p["K_auv"] * U0, p["K_aup"] * U0 + p["K_p_lin"], p["K_ur"] * U0 + m * z_g * U0],
        [p["N_auv"] * U0, 0.0, p["N_aur"] * U0 - m * x_g * U0],
    ])  # fmt: skip
    G = np.array([p["Y_buu"] * U0**2, p["K_buu"] * U0**2 - p["rho"] * p["g"] * p["GM"] * p["nabla"],
                  p["N_buau"] * U0**2])  # fmt: skip
    A = np.zeros((4, 4))
    A[:3, :3] = np.linalg.solve(M, N)
    A[:3, 3] = np.linalg.solve(M, G)
    A[3, 1] = 1.0  # phi_dot = p
    return A, M, N


def test_trim_holds_7_m_s_with_the_surge_force_balancing_the_resistance(vessel):
    compiled, point, p, _ = vessel
    assert point.largest_residual <= 1e-10
    assert point.free["X_thrust"] == pytest.approx(-p["X_uau"] * U0 * U0, rel=1e-10)  # 1960 * 49 N


def test_sway_roll_yaw_matrix_equals_the_hand_derived_linear_model(vessel):
    compiled, point, p, lin = vessel
    rows = [lin.state_names.index(s) for s in LATERAL]
    A_hand, M, N = _by_hand(p)
    A = lin.A[np.ix_(rows, rows)]
    np.testing.assert_allclose(A, A_hand, rtol=1e-9, atol=1e-12 * np.abs(A_hand).max())
    surge = lin.state_names.index("u")
    assert np.all(lin.A[np.ix_(rows, [surge])] == 0.0)  # straight ahead, surge does not drive the lateral motion
    assert np.all(lin.A[np.ix_([surge], rows)] == 0.0)
    psi = lin.state_names.index("psi")
    assert lin.A[psi, lin.state_names.index("r")] == pytest.approx(1.0)  # psi_dot = r cos(phi)
    # the classical sway-yaw model (roll held, phi = p = 0): M_vr^-1 N_vr; its slow yaw pole is near the
    # slow pole of the full sway-roll-yaw block (roll coupling moves it a little)
    vr = [0, 2]
    sway_yaw = np.linalg.solve(M[np.ix_(vr, vr)], N[np.ix_(vr, vr)])
    eig_vr = np.linalg.eigvals(sway_yaw)
    assert np.all(eig_vr.real < 0)  # this vessel is straight-line stable at 7 m/s
    eig_full = np.linalg.eigvals(A)
    slow_full = min(eig_full, key=lambda e: abs(e))
    slow_vr = min(eig_vr, key=lambda e: abs(e))
    assert slow_full.real == pytest.approx(slow_vr.real, rel=0.10)  # measured -0.0366 vs -0.0377 1/s
