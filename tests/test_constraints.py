"""Constrained models: closed forms of the notes, the manifold kept, forces λ with their sign.

Symbolic layer: the augmented system of eq. (4.87) solved by sympy on the constraint
manifold gives eqs. (1.18), (4.107)-(4.108) and (4.123)-(4.124). End to end: each shipped
constrained model reproduces its closed form, the dependent- and independent-coordinate
models agree, drift stays at round-off with projection and bounded without.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from mechc.errors import ModelError
from mechc.pipeline import compile_model, derive_model, load_model
from mechc.simulate import RK4, Dopri5, Outcome

from .conftest import MODELS

TIGHT = Dopri5(rtol=1e-12, atol=1e-14)
# Dormand–Prince at rtol 1e-12 over 10 s: both models of the pendulum agree far below 1e-8.
TRAJECTORY_AGREEMENT = 1e-8
# λ at rtol 1e-12 depends on the state only; relative 1e-8 is the state error times a few.
MULTIPLIER_RTOL = 1e-8
# Projection after every step leaves only the round-off of a few Gauss–Newton iterations.
PROJECTED_DRIFT_100S = 1e-9
# Without projection, Baumgarte's terms keep the drift at the integrator's tolerance.
UNPROJECTED_DRIFT_BOUND = 1e-6
ENERGY_RTOL_100S = 1e-7


def _kkt_solution(eom):
    """(q̈, λ) of the augmented system, solved symbolically by sympy (an independent solve)."""
    k = len(eom.solve.unknowns)
    A = sp.Matrix(k, k, lambda i, j: eom.solve.matrix[i][j]._sympy_())
    b = sp.Matrix([e._sympy_() for e in eom.solve.rhs])
    return A.LUsolve(b)


def _symbols(eom):
    return {str(s): s._sympy_() for s in (*eom.state, *eom.parameters, eom.time)}


def test_pendulum_multiplier_is_eq_1_18_on_the_manifold():
    """λ = −(m/l)(q̇₁² + q̇₂² + q₂ g) (1.18) and θ̈ = −(g/l) sin θ (1.20) where f = ḟ = 0."""
    eom = derive_model(load_model(MODELS / "pendulum_cartesian.yaml"))
    s = _symbols(eom)
    solution = _kkt_solution(eom)
    theta, omega = sp.symbols("theta omega", real=True)
    l, m, g = s["l"], s["m"], s["g"]
    on_circle = {s["x"]: l * sp.sin(theta), s["y"]: l * sp.cos(theta),
                 s["x_dot"]: l * sp.cos(theta) * omega, s["y_dot"]: -l * sp.sin(theta) * omega}  # fmt: skip
    lam = solution[2].subs(on_circle)
    expected = -(m / l) * (s["x_dot"] ** 2 + s["y_dot"] ** 2 + s["y"] * g)
    assert sp.simplify((lam - expected.subs(on_circle)).subs(l, sp.Symbol("L", positive=True))) == 0
    theta_ddot = -(g / l) * sp.sin(theta)
    x_ddot = l * (sp.cos(theta) * theta_ddot - sp.sin(theta) * omega**2)
    assert sp.simplify((solution[0].subs(on_circle) - x_ddot).subs(l, sp.Symbol("L", positive=True))) == 0


def test_cylinder_dependent_gives_eqs_4_107_and_4_108():
    """λ = −m g sin α / 2 (4.107) and q̈₂ = g sin α / (2r) (4.108) on f = q₁ − r q₂ = 0."""
    eom = derive_model(load_model(MODELS / "cylinder_on_slope_dependent.yaml"))
    s = _symbols(eom)
    solution = _kkt_solution(eom)
    on_line = {s["q1"]: s["r"] * s["q2"], s["q1_dot"]: s["r"] * s["q2_dot"]}
    m, g, r, alpha = s["m"], s["g"], s["r"], s["alpha"]
    assert sp.simplify(solution[2].subs(on_line) - (-m * g * sp.sin(alpha) / 2)) == 0
    assert sp.simplify(solution[1].subs(on_line) - g * sp.sin(alpha) / (2 * r)) == 0
    assert sp.simplify(solution[0].subs(on_line) - g * sp.sin(alpha) / 2) == 0


def test_rolling_disk_gives_eqs_4_123_and_4_124():
    """J_z q̈₃ = τ₃ and (J_y + m r²) q̈₄ = τ₄ where the no-slip constraints hold (4.125)-(4.126)."""
    eom = derive_model(load_model(MODELS / "rolling_disk.yaml"))
    s = _symbols(eom)
    solution = _kkt_solution(eom)
    rolling = {s["x_dot"]: s["r"] * s["theta_dot"] * sp.cos(s["psi"]),
               s["y_dot"]: s["r"] * s["theta_dot"] * sp.sin(s["psi"])}  # fmt: skip
    tau3 = s["tau3_0"]
    tau4 = s["tau4_0"] * sp.cos(s["omega"] * s["t"])
    assert sp.simplify(solution[2].subs(rolling) - tau3 / s["J_z"]) == 0
    assert sp.simplify(solution[3].subs(rolling) - tau4 / (s["J_y"] + s["m"] * s["r"] ** 2)) == 0
    # (4.115)-(4.116): the constraint forces are m q̈₁ and m q̈₂.
    assert sp.simplify(solution[4] - s["m"] * solution[0]) == 0
    assert sp.simplify(solution[5] - s["m"] * solution[1]) == 0


def test_pendulum_cartesian_matches_the_angle_model_and_eq_1_18(compiled_models):
    """Method 2 and Method 3 of Example 1 agree to 1e-8 over 10 s; λ equals (1.18) along the run."""
    cartesian = compiled_models("pendulum_cartesian").simulate(integrator=TIGHT)
    angle = compiled_models("pendulum").simulate(integrator=TIGHT)
    v = cartesian.parameters
    theta = angle.column("theta")
    assert np.max(np.abs(cartesian.column("x") - v["l"] * np.sin(theta))) < TRAJECTORY_AGREEMENT
    assert np.max(np.abs(cartesian.column("y") - v["l"] * np.cos(theta))) < TRAJECTORY_AGREEMENT
    x_dot, y_dot, y = cartesian.column("x_dot"), cartesian.column("y_dot"), cartesian.column("y")
    expected = -(v["m"] / v["l"]) * (x_dot**2 + y_dot**2 + y * v["g"])
    np.testing.assert_allclose(cartesian.column("rod"), expected, rtol=MULTIPLIER_RTOL)
    assert np.all(cartesian.column("rod") < 0)  # the rod pulls the bob towards the pivot


def test_cylinder_dependent_matches_solution_one_and_eq_4_107(compiled_models):
    dependent = compiled_models("cylinder_on_slope_dependent").simulate(integrator=TIGHT)
    independent = compiled_models("cylinder_on_slope").simulate(integrator=TIGHT)
    v = dependent.parameters
    assert dependent.outcome is Outcome.stop_condition
    assert dependent.outcome_time == pytest.approx(independent.outcome_time, rel=1e-10)
    rows = min(len(dependent.times), len(independent.times)) - 1  # the last rows are the stop
    np.testing.assert_allclose(dependent.column("q2")[:rows], independent.column("q")[:rows], rtol=1e-9, atol=1e-12)
    acceleration = v["g"] * math.sin(v["alpha"]) / (2 * v["r"])
    np.testing.assert_allclose(dependent.column("q2"), acceleration * dependent.times**2 / 2, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(dependent.column("no_slip"), -v["m"] * v["g"] * math.sin(v["alpha"]) / 2,
                               rtol=MULTIPLIER_RTOL)  # fmt: skip


def test_rolling_disk_follows_eqs_4_123_to_4_126(compiled_models):
    """ψ and θ are the quadratures of (4.123)-(4.124); the no-slip residuals stay at tolerance."""
    run = compiled_models("rolling_disk").simulate(integrator=TIGHT)
    v, t = run.parameters, run.times
    psi = 0.5 * t + v["tau3_0"] * t**2 / (2 * v["J_z"])
    inertia = v["J_y"] + v["m"] * v["r"] ** 2
    theta = 1.0 * t + v["tau4_0"] * (1 - np.cos(v["omega"] * t)) / (v["omega"] ** 2 * inertia)
    np.testing.assert_allclose(run.column("psi"), psi, atol=1e-9)
    np.testing.assert_allclose(run.column("theta"), theta, atol=1e-9)
    for name in ("roll_x", "roll_y"):
        assert np.max(np.abs(run.column(f"{name}_velocity_residual"))) < 1e-9
    # (4.119)-(4.120): λ₁ = m d/dt(r θ̇ cos ψ), λ₂ = m d/dt(r θ̇ sin ψ), with the closed forms.
    psi_dot = 0.5 + v["tau3_0"] * t / v["J_z"]
    theta_dot = 1.0 + v["tau4_0"] * np.sin(v["omega"] * t) / (v["omega"] * inertia)
    theta_ddot = v["tau4_0"] * np.cos(v["omega"] * t) / inertia
    lambda_1 = v["m"] * v["r"] * (theta_ddot * np.cos(psi) - theta_dot * psi_dot * np.sin(psi))
    lambda_2 = v["m"] * v["r"] * (theta_ddot * np.sin(psi) + theta_dot * psi_dot * np.cos(psi))
    np.testing.assert_allclose(run.column("roll_x"), lambda_1, atol=1e-9)
    np.testing.assert_allclose(run.column("roll_y"), lambda_2, atol=1e-9)
    # Ideal constraints do no work: dE/dt = τ₃ψ̇ + τ₄θ̇ exactly, the residual is Σ λ g ≈ 0.
    assert np.max(np.abs(run.column("power_residual"))) < 1e-9


def test_unicycle_cannot_move_sideways(compiled_models):
    """A force across the heading moves nothing: the constraint force cancels it (λ = −F_side)."""
    run = compiled_models("unicycle").simulate(parameters={"F_side": 5.0}, duration=1.0, integrator=TIGHT)
    assert np.max(np.abs(run.column("y"))) < 1e-12
    assert np.max(np.abs(run.column("x"))) < 1e-12
    np.testing.assert_allclose(run.column("no_side_slip"), -5.0, rtol=1e-12)


def test_unicycle_parks_sideways_by_manoeuvring(compiled_models):
    """Turn φ, forward d, turn −2φ, back d, turn φ: it ends at rest at (0, 2 d sin φ) heading 0."""
    run = compiled_models("unicycle").simulate()
    v = run.parameters
    final = dict(zip(run.state_names, run.states[-1]))
    assert final["y"] == pytest.approx(2 * v["d"] * math.sin(v["phi"]), abs=1e-6)
    for name in ("x", "psi", "x_dot", "y_dot", "psi_dot"):
        assert abs(final[name]) < 1e-6, name
    assert np.max(np.abs(run.column("no_side_slip_velocity_residual"))) < 1e-9
    # Midway (end of the first drive, t = 2T) it is at d (cos φ, sin φ): a straight drive at φ.
    row = int(np.argmin(np.abs(run.times - 2 * v["T"])))
    assert run.column("x")[row] == pytest.approx(v["d"] * math.cos(v["phi"]), abs=1e-6)
    assert run.column("y")[row] == pytest.approx(v["d"] * math.sin(v["phi"]), abs=1e-6)


def test_two_particles_keep_their_distance_and_energy_and_the_centre_falls_freely(compiled_models):
    run = compiled_models("two_particles_rigid").simulate(integrator=TIGHT)
    v, t = run.parameters, run.times
    np.testing.assert_allclose(run.column("distance"), v["a"], atol=1e-10)
    E = run.column("E")
    assert np.max(np.abs(E - E[0])) < 1e-9 * max(np.max(np.abs(run.column("T"))), 1.0)
    total = v["m1"] + v["m2"]
    z = (v["m1"] * run.column("z1") + v["m2"] * run.column("z2")) / total
    z_dot0 = (v["m1"] * 2.0 + v["m2"] * 3.0) / total
    np.testing.assert_allclose(z, z_dot0 * t - v["g"] * t**2 / 2, atol=1e-8)


@pytest.mark.parametrize("integrator", [Dopri5(rtol=1e-10, atol=1e-12), RK4(step=0.01)], ids=["dopri5", "rk4"])
def test_drift_over_100_s_with_and_without_projection(compiled_models, integrator):
    """Projection keeps |f| and |ḟ| below 1e-9 over 100 s; without it the drift is bounded."""
    compiled = compiled_models("pendulum_cartesian")
    free = compiled.simulate(duration=100.0, dt=0.05, integrator=integrator)
    projected = compiled.simulate(duration=100.0, dt=0.05, integrator=integrator, constraint_projection=True)
    for name in ("rod_position_residual", "rod_velocity_residual"):
        assert np.max(np.abs(projected.column(name))) < PROJECTED_DRIFT_100S
        assert np.max(np.abs(free.column(name))) < UNPROJECTED_DRIFT_BOUND
    signatures = _driver_signatures()
    compiled.simulate(duration=1.0, integrator=integrator, constraint_projection=False)
    assert _driver_signatures() == signatures


@pytest.mark.parametrize("name", ["pendulum_cartesian", "two_particles_rigid"])
def test_conservative_constrained_models_keep_energy_over_100_s(compiled_models, name):
    """Scleronomic ideal constraints do no work (sec. 4.3): E is conserved."""
    run = compiled_models(name).simulate(duration=100.0, dt=0.05, integrator=Dopri5(rtol=1e-10, atol=1e-12))
    assert run.outcome is Outcome.finished
    E = run.column("E")
    assert np.max(np.abs(E - E[0])) <= ENERGY_RTOL_100S * max(1.0, np.max(np.abs(run.column("T"))))
    assert np.max(np.abs(run.column("power_residual"))) < 1e-6


def test_violated_initial_state_is_an_error_or_projected(compiled_models):
    compiled = compiled_models("pendulum_cartesian")
    with pytest.raises(ModelError, match=r"violates the constraint `rod`: f = 0\.01"):
        compiled.simulate(initial_state={"x": 0.5})
    run = compiled.simulate(initial_state={"x": 0.5}, project_initial=True, duration=0.1)
    assert "x: 0.5 ->" in run.notes[0] and "y:" in run.notes[0]
    x, y = run.column("x")[0], run.column("y")[0]
    assert math.hypot(x, y) == pytest.approx(run.parameters["l"], abs=1e-14)
    assert y / x == pytest.approx(0.8775825618903728 / 0.5, rel=1e-12)  # minimum-norm: along the radius


def test_integrable_pfaffian_constraint_is_warned_about(tmp_path):
    """Example 11: q̇₁ − r q̇₂ = 0 passes (4.7), so it is holonomic and a coordinate could go."""
    text = (MODELS / "cylinder_on_slope_dependent.yaml").read_text().replace("holonomic: q1 - r*q2",
                                                                              "nonholonomic: q1_dot - r*q2_dot")
    path = tmp_path / "cylinder_pfaffian.yaml"
    path.write_text(text)
    compiled = compile_model(path)
    assert len(compiled.warnings) == 1
    assert "`no_slip` is integrable" in compiled.warnings[0] and "Example 11" in compiled.warnings[0]
    run = compiled.simulate(integrator=TIGHT)  # and it still gives Solution II
    v = run.parameters
    np.testing.assert_allclose(run.column("no_slip"), -v["m"] * v["g"] * math.sin(v["alpha"]) / 2, rtol=MULTIPLIER_RTOL)


@pytest.mark.parametrize("name", ["rolling_disk", "unicycle"])
def test_nonintegrable_constraints_are_not_warned_about(compiled_models, name):
    assert compiled_models(name).warnings == ()


def test_singular_constraints_during_a_run_end_it_with_the_partial_results(tmp_path):
    """G = (t − 1) vanishes at t = 1: the run ends there with the rows computed so far."""
    path = tmp_path / "vanishing_gradient.yaml"
    path.write_text(
        "mechc: 1\nname: vanishing_gradient\nparameters: {m: 1.0}\ncoordinates: {x: 0.0}\n"
        "lagrangian: {kinetic: 0.5*m*x_dot**2}\nforces: {x: 1.0}\n"
        "constraints:\n  - {name: pin, holonomic: (t - 1)*x}\n"
        "simulate: {duration: 2.0, dt: 0.25, integrator: rk4}\n"
    )
    run = compile_model(path).simulate()
    assert run.outcome is Outcome.singular_constraints
    assert run.outcome_time == pytest.approx(0.75)
    assert list(run.times) == [0.0, 0.25, 0.5, 0.75]
    # x stays 0, so 0 = F + (t − 1) λ: λ = F / (1 − t).
    np.testing.assert_allclose(run.column("pin"), 1.0 / (1.0 - run.times), rtol=1e-12)


def test_unconstrained_modules_project_nothing(compiled_models):
    compiled = compiled_models("pendulum")
    x = np.array([0.5, 0.1])
    assert compiled.kernels.project(0.0, x, compiled.parameter_defaults) == 0
    assert list(x) == [0.5, 0.1]


def test_cli_refuses_a_violated_initial_state_and_projects_it_on_request(tmp_path):
    from typer.testing import CliRunner

    from mechc.cli import app

    model = tmp_path / "offset.yaml"
    model.write_text((MODELS / "pendulum_cartesian.yaml").read_text().replace("0.479425538604203", "0.5"))
    runner = CliRunner()
    refused = runner.invoke(app, ["simulate", str(model), "--no-rrd", "--duration", "0.1"], catch_exceptions=False)
    assert refused.exit_code == 2
    assert "violates the constraint `rod`" in refused.output and "Traceback" not in refused.output
    csv = tmp_path / "run.csv"
    projected = runner.invoke(app, ["simulate", str(model), "--no-rrd", "--duration", "0.1", "--project-initial",
                                    "--project", "--csv", str(csv)], catch_exceptions=False)  # fmt: skip
    assert projected.exit_code == 0, projected.output
    assert "projected the initial state onto the constraints: x: 0.5 ->" in projected.output
    header, *rows = csv.read_text().splitlines()
    residual = header.split(",").index("rod_position_residual")
    assert max(abs(float(row.split(",")[residual])) for row in rows) < PROJECTED_DRIFT_100S


def _driver_signatures() -> int:
    """How many machine-code versions the drivers have in this process (one each: model-independent)."""
    from mechc.simulate.driver_module import compiled_versions

    return compiled_versions()
