"""The planar joint on ``models/puck_on_incline.yaml``: a puck on a tilted plane with a spring.

The planar joint gives (x, y) in the joint frame's xy plane and the angle θ about its
z axis; the joint frame is tilted by α about the world x axis (axis-angle, eq. 2.56), so
T = ½ m (ẋ² + ẏ²) + ½ (m r²/2) θ̇² (4.48–4.49) and V = k/2 (x² + y²) + m g y sin α (4.55):
x and y are harmonic with ω = √(k/m) about (0, −m g sin α / k), and θ̇ is constant.
"""

from __future__ import annotations

import math

import numpy as np
import sympy

from mechc.pipeline import derive_model, load_model
from mechc.simulate import Dopri5, Outcome

from .conftest import MODELS

TIGHT = Dopri5(rtol=1e-12, atol=1e-14)
# The closed form against DOPRI5 at rtol 1e-12 over 5 s (about 4 periods; amplitudes ~0.2 m):
# measured 5e-13 m on x, y and 1.5e-12 J on E (E ~ 0.2 J); the bound leaves a factor of ~100.
CLOSED_FORM_ABS = 1e-10


def test_planar_energies_are_the_closed_form():
    """M = diag(m, m, m r²/2) and V = k/2 (x² + y²) + m g sin α · y, symbolically."""
    eom = derive_model(load_model(MODELS / "puck_on_incline.yaml"))
    m, r, k, alpha, g, x, y = sympy.symbols("m r k alpha g x y")
    expected = [[m, 0, 0], [0, m, 0], [0, 0, m * r**2 / 2]]
    symbols = {s.name: s for s in eom.potential._sympy_().free_symbols | eom.kinetic._sympy_().free_symbols}
    rename = {symbols[s.name]: s for s in (m, r, k, alpha, g, x, y) if s.name in symbols}
    for i in range(3):
        for j in range(3):
            got = eom.mass_matrix[i][j]._sympy_().xreplace(rename)
            assert sympy.simplify(got - expected[i][j]) == 0, (i, j, got)
    V = eom.potential._sympy_().xreplace(rename)
    assert sympy.simplify(V - (k / 2 * (x**2 + y**2) + m * g * sympy.sin(alpha) * y)) == 0


def test_puck_oscillates_about_the_shifted_equilibrium_and_spins_steadily(compiled_models):
    run = compiled_models("puck_on_incline").simulate(integrator=TIGHT)
    assert run.outcome is Outcome.finished
    v, t = run.parameters, run.times
    w = math.sqrt(v["k"] / v["m"])
    y_eq = -v["m"] * v["g"] * math.sin(v["alpha"]) / v["k"]
    x0, y0, th0 = (run.column(n)[0] for n in ("x", "y", "theta"))
    vx0, vy0, w0 = (run.column(n + "_dot")[0] for n in ("x", "y", "theta"))
    x = x0 * np.cos(w * t) + vx0 / w * np.sin(w * t)
    y = y_eq + (y0 - y_eq) * np.cos(w * t) + vy0 / w * np.sin(w * t)
    np.testing.assert_allclose(run.column("x"), x, rtol=0, atol=CLOSED_FORM_ABS)
    np.testing.assert_allclose(run.column("y"), y, rtol=0, atol=CLOSED_FORM_ABS)
    np.testing.assert_allclose(run.column("theta"), th0 + w0 * t, rtol=0, atol=CLOSED_FORM_ABS)
    E = run.column("E")
    assert np.max(np.abs(E - E[0])) <= CLOSED_FORM_ABS * max(1.0, abs(E[0]))


def test_points_move_in_the_tilted_plane(compiled_models):
    """centre = R_o (x, y, 0); rim = centre + R_o R_z(θ) (r, 0, 0); v_rim = v_centre + θ̇ n × (rim − centre) (2.106)."""
    compiled = compiled_models("puck_on_incline")
    p = compiled.parameters()
    v = dict(zip(compiled.parameter_names, p))
    ca, sa = math.cos(v["alpha"]), math.sin(v["alpha"])
    R_o = np.array([[1.0, 0, 0], [0, ca, -sa], [0, sa, ca]])
    normal = R_o @ [0.0, 0.0, 1.0]
    rng = np.random.default_rng(7)
    for x, y, th, vx, vy, w in rng.uniform(-2, 2, size=(10, 6)):
        out = np.empty(len(compiled.observed_names))
        compiled.kernels.observe(0.0, np.array([x, y, th, vx, vy, w]), p, out)
        seen = dict(zip(compiled.observed_names, out))
        centre, centre_v = R_o @ [x, y, 0.0], R_o @ [vx, vy, 0.0]
        arm = R_o @ [v["r"] * math.cos(th), v["r"] * math.sin(th), 0.0]
        np.testing.assert_allclose([seen[f"centre_{c}"] for c in "xyz"], centre, atol=1e-14)
        np.testing.assert_allclose([seen[f"centre_v{c}"] for c in "xyz"], centre_v, atol=1e-14)
        np.testing.assert_allclose([seen[f"rim_{c}"] for c in "xyz"], centre + arm, atol=1e-14)
        np.testing.assert_allclose([seen[f"rim_v{c}"] for c in "xyz"], centre_v + np.cross(w * normal, arm), atol=1e-13)
