"""Newton–Euler vehicles (notes §2.17, §3.7–3.8): symbolic equations, conservation, the shipped vessels.

Layers: the derived M ν̇ − b equals the notes' six expanded equations after (3.80) symbolically;
M_RB is symmetric positive definite and C(ν) skew-symmetric; the free body keeps T and |L|
through its flips; a vehicle and the same body on a `bodies:` free joint move alike; the
quaternion and Euler attitudes agree; the naval vessel reproduces its reference figures.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import symengine as se

from mechc.kinematics.vehicle_matrices import (
    added_mass_coriolis, is_skew_symmetric, rigid_body_coriolis, rigid_body_mass,
)  # fmt: skip
from mechc.pipeline import compile_model, derive_model
from mechc.schema import validate
from mechc.simulate import RK4, Dopri5, Outcome
from mechc.source import load_source_text

from .conftest import MODELS

TIGHT = Dopri5(rtol=1e-12, atol=1e-12)
# T and |L| of the free body: the bound over 100 s (dopri5 at rtol 1e-12 reaches ~3e-11).
CONSERVATION_BOUND = 1e-9
# dE/dt − νᵀτ_nc at every stored row of every vehicle model (W; round-off of terms up to ~1e6 W).
POWER_RESIDUAL_BOUND = 1e-9


def _vehicle(text: str):
    return compile_model(validate(load_source_text(text, file="vehicle.yaml")))


def _symbolic_vehicle_text() -> str:
    """A 6-DOF vehicle with every mass property and force a parameter (products of inertia as in Fossen)."""
    values = {"m": 2.0, "xC": 0.1, "yC": 0.05, "zC": -0.1, "Ix": 10.0, "Iy": 20.0, "Iz": 25.0, "Ixy": 0.1,
              "Ixz": 0.2, "Iyz": 0.3, **{f"tau{k}": float(k) for k in range(1, 7)}}
    parameters = "\n".join(f"  {n}: {value}" for n, value in values.items())
    return f"""mechc: 1
name: symbolic_vehicle
parameters:
{parameters}
vehicle:
  attitude: euler
  mass: m
  centre_of_mass: [xC, yC, zC]
  inertia: [[Ix, -Ixy, -Ixz], [-Ixy, Iy, -Iyz], [-Ixz, -Iyz, Iz]]
  forces: {{X: tau1, Y: tau2, Z: tau3, K: tau4, M: tau5, N: tau6}}
simulate: {{duration: 1.0, dt: 0.1}}
"""


def test_derived_equations_equal_the_six_expanded_equations_after_3_80():
    model = validate(load_source_text(_symbolic_vehicle_text(), file="symbolic.yaml"))
    eom = derive_model(model)
    s = {str(x): x for x in eom.state + eom.parameters}
    u, v, w, p, q, r = (s[n] for n in "uvwpqr")
    m, xC, yC, zC = s["m"], s["xC"], s["yC"], s["zC"]
    Ix, Iy, Iz, Ixy, Ixz, Iyz = (s[n] for n in ("Ix", "Iy", "Iz", "Ixy", "Ixz", "Iyz"))
    Izx, Iyx, Izy = Ixz, Ixy, Iyz
    ud, vd, wd, pd, qd, rd = eom.solve.unknowns
    tau = [s[f"tau{k}"] for k in range(1, 7)]
    notes = [
        m * (ud - v * r + w * q - xC * (q**2 + r**2) + yC * (p * q - rd) + zC * (p * r + qd)),
        m * (vd - w * p + u * r - yC * (r**2 + p**2) + zC * (q * r - pd) + xC * (q * p + rd)),
        m * (wd - u * q + v * p - zC * (p**2 + q**2) + xC * (r * p - qd) + yC * (r * q + pd)),
        Ix * pd + (Iz - Iy) * q * r - (rd + p * q) * Ixz + (r**2 - q**2) * Iyz + (p * r - qd) * Ixy
        + m * (yC * (wd - u * q + v * p) - zC * (vd - w * p + u * r)),
        Iy * qd + (Ix - Iz) * r * p - (pd + q * r) * Ixy + (p**2 - r**2) * Izx + (q * p - rd) * Iyz
        + m * (zC * (ud - v * r + w * q) - xC * (wd - u * q + v * p)),
        Iz * rd + (Iy - Ix) * p * q - (qd + r * p) * Iyz + (q**2 - p**2) * Ixy + (r * q - pd) * Izx
        + m * (xC * (vd - w * p + u * r) - yC * (ud - v * r + w * q)),
    ]  # fmt: skip
    M, b = eom.solve.matrix, eom.solve.rhs
    for i in range(6):
        mechc = sum((M[i][j] * eom.solve.unknowns[j] for j in range(6)), se.Integer(0)) - b[i]
        assert se.expand(mechc - (notes[i] - tau[i])) == 0, f"equation {i + 1} after (3.80) differs"


def test_rigid_body_mass_is_symmetric_positive_definite_and_coriolis_skew():
    m, x, y, z = se.symbols("m x y z")
    I = [[se.Symbol(f"I{i}{j}") if i <= j else se.Symbol(f"I{j}{i}") for j in range(3)] for i in range(3)]
    nu = se.symbols("u v w p q r")
    M = rigid_body_mass(m, (x, y, z), I)
    assert all(se.expand(M[i][j] - M[j][i]) == 0 for i in range(6) for j in range(6))
    assert is_skew_symmetric(rigid_body_coriolis(m, (x, y, z), I, nu))
    A = [[se.Symbol(f"A{min(i, j)}{max(i, j)}") for j in range(6)] for i in range(6)]
    assert is_skew_symmetric(added_mass_coriolis(A, nu))
    rng = np.random.default_rng(3)
    for _ in range(20):  # physical bodies: point masses about C, then moved to B by (3.42)
        points, masses = rng.normal(size=(5, 3)), rng.uniform(0.1, 2.0, size=5)
        mass = masses.sum()
        centre = (masses[:, None] * points).sum(0) / mass
        I_B = sum(mi * (pi @ pi * np.eye(3) - np.outer(pi, pi)) for mi, pi in zip(masses, points))
        values = {m: mass, x: centre[0], y: centre[1], z: centre[2]}
        values.update({I[i][j]: I_B[i][j] for i in range(3) for j in range(3)})
        numeric = np.array([[float(se.sympify(e).xreplace(values)) for e in row] for row in M])
        assert np.linalg.eigvalsh(numeric).min() > 0


def test_free_rigid_body_keeps_energy_and_angular_momentum_through_its_flips(compiled_models):
    compiled = compiled_models("free_rigid_body_vehicle")
    run = compiled.simulate(integrator=TIGHT)
    assert run.outcome is Outcome.finished and run.times[-1] == pytest.approx(100.0)
    T, L = run.column("T"), run.column("L_norm")
    assert T[0] == pytest.approx(2268.0, rel=1e-15)
    assert L[0] == pytest.approx(301.2906, abs=5e-5)
    assert np.max(np.abs(T / 2268.0 - 1)) <= CONSERVATION_BOUND
    assert np.max(np.abs(L / L[0] - 1)) <= CONSERVATION_BOUND
    assert np.max(np.abs(run.column("quaternion_norm") - 1)) < 1e-9
    # Through the pole: the pitch passes within 1.5 deg of +-90 deg on both sides, without a stop.
    theta = run.column("theta")
    assert theta.max() > math.radians(88.5) and theta.min() < -math.radians(88.5)


def test_dzhanibekov_flip_the_intermediate_axis_spin_reverses(compiled_models):
    """Spun about the intermediate axis y (Iyy = 20 between 10 and 26), q changes sign again and again,
    while the body turns over: its y axis (R_22 column) points alternately forward and back."""
    run = compiled_models("free_rigid_body_vehicle").simulate(integrator=TIGHT, duration=20.0)
    q = run.column("q")
    assert np.sum(np.diff(np.sign(q)) != 0) >= 4
    assert q.min() < -14.0 and q.max() > 14.0  # a full reversal, |q| near its initial 15 rad/s


def test_quaternion_and_euler_attitudes_agree_away_from_the_singularity():
    text = (MODELS / "free_rigid_body_vehicle.yaml").read_text()
    text = text.replace("initial: {p: 1.0, q: 15.0, r: 1.0}", "initial: {p: 0.3, q: 0.2, r: 0.5, u: 1.0, w: -0.5}")
    euler = _vehicle(text.replace("  mass: m\n", "  attitude: euler\n  mass: m\n", 1))
    quaternion = _vehicle(text)
    a = quaternion.simulate(integrator=TIGHT, duration=5.0)
    b = euler.simulate(integrator=TIGHT, duration=5.0)
    assert np.max(np.abs(np.cos(b.column("theta")))) > 0.5
    for name in ("phi", "theta", "psi", "x", "y", "z", "p", "q", "r"):
        assert np.max(np.abs(a.column(name) - b.column(name))) < 1e-8, name


@pytest.mark.parametrize("theta0, reaches", [(0.0, math.pi / 2), (-3.0, -math.pi / 2)])
def test_euler_attitude_stops_at_the_singularity_from_either_side(theta0, reaches):
    """Pure pitch q = 1 rad/s: θ = θ0 + t reaches +90 deg from below (cos θ > 0) or −90 deg from below
    (cos θ < 0); the run stops where |cos θ| = 1e-3, the quaternion attitude runs on."""
    text = (MODELS / "free_rigid_body_vehicle.yaml").read_text()
    text = text.replace("initial: {p: 1.0, q: 15.0, r: 1.0}", f"initial: {{q: 1.0, theta: {theta0}}}")
    euler = _vehicle(text.replace("  mass: m\n", "  attitude: euler\n  mass: m\n", 1))
    run = euler.simulate(integrator=TIGHT, duration=5.0)
    assert run.outcome is Outcome.stop_condition
    assert run.outcome_time == pytest.approx(abs(reaches - theta0) - math.asin(1e-3), abs=1e-6)
    assert _vehicle(text).simulate(integrator=TIGHT, duration=5.0).outcome is Outcome.finished


BODIES_FREE_JOINT = """mechc: 1
name: box_free_joint
parameters: {m: 2.0, g: 9.81}
coordinates:
  x: {initial: 0.0, rate: 1.0}
  y: {initial: 0.0, rate: 0.0}
  z: {initial: 0.0, rate: -2.0}
  phi: {initial: 0.0, rate: 0.4}
  theta: {initial: 0.0, rate: 0.3}
  psi: {initial: 0.0, rate: 0.8}
bodies:
  box:
    joint: {type: free, coordinates: [x, y, z, phi, theta, psi]}
    mass: m
    inertia: {about: centre_of_mass, moments: [2.0, 2.5, 3.5], products: [0.1, -0.2, 0.05]}
gravity: [0, 0, g]
simulate: {duration: 3.0, dt: 0.01}
"""
VEHICLE_OF_THE_SAME_BODY = """mechc: 1
name: box_vehicle
parameters: {m: 2.0, g: 9.81}
vehicle:
  attitude: euler
  mass: m
  inertia: [[2.0, -0.1, 0.2], [-0.1, 2.5, -0.05], [0.2, -0.05, 3.5]]  # products [0.1, -0.2, 0.05] (3.36)
  restoring: {gravity: g}
  initial: {u: 1.0, w: -2.0, p: 0.4, q: 0.3, r: 0.8}
simulate: {duration: 3.0, dt: 0.01}
"""


def test_a_vehicle_and_the_same_body_on_a_free_joint_follow_the_same_trajectory():
    """World z along gravity (NED down) for both; at Θ = 0 the Euler rates equal ω^b and ẋ = v^b."""
    bodies = compile_model(validate(load_source_text(BODIES_FREE_JOINT, file="bodies.yaml")))
    a = bodies.simulate(integrator=TIGHT)
    b = _vehicle(VEHICLE_OF_THE_SAME_BODY).simulate(integrator=TIGHT)
    for name in ("x", "y", "z", "phi", "theta", "psi"):
        assert np.max(np.abs(a.column(name) - b.column(name))) < 1e-8, name
    assert b.column("z")[-1] == pytest.approx(-2.0 * 3.0 + 9.81 * 9.0 / 2, rel=1e-10)


def test_naval_vessel_reproduces_the_reference_scenario(compiled_models):
    """Reference (naval-vessel-4dof.md, accurate column): 7.1429 m/s, 20.010 deg, 0.455 deg, 3.49e5 N m."""
    compiled = compiled_models("naval_vessel_4dof")
    for integrator in (RK4(step=0.05), Dopri5(rtol=1e-10, atol=1e-12, max_step=0.05)):
        run = compiled.simulate(integrator=integrator)
        assert run.outcome is Outcome.finished
        assert run.column("u")[-1] == pytest.approx(math.sqrt(1e5 / 1960), abs=1e-3)
        assert run.column("heading").max() == pytest.approx(20.010, rel=0.01)
        assert np.abs(run.column("roll")).max() == pytest.approx(0.455, rel=0.01)
        assert np.abs(run.column("N_autopilot")).max() == pytest.approx(3.49e5, rel=0.01)


VEHICLE_MODELS = sorted(p.stem for p in MODELS.glob("*.yaml") if "\nvehicle:" in p.read_text())


@pytest.mark.parametrize("name", VEHICLE_MODELS)
def test_power_residual_is_zero_on_every_vehicle_model(compiled_models, name):
    run = compiled_models(name).simulate(duration=min(20.0, compiled_models(name).settings.duration))
    assert run.outcome in (Outcome.finished, Outcome.stop_condition)
    assert np.max(np.abs(run.column("power_residual"))) <= POWER_RESIDUAL_BOUND


def test_example_8_force_blocks_move_the_vessel_exactly_as_the_hand_written_forces(compiled_models):
    """`naval_vessel_4dof_blocks` writes the same hydrodynamics as M_A, D_L, D_Q (|ν| ∘ ν) and D(ν) blocks."""
    a = compiled_models("naval_vessel_4dof").simulate()
    b = compiled_models("naval_vessel_4dof_blocks").simulate()
    for name in ("x", "y", "phi", "psi", "u", "v", "p", "r"):
        scale = np.max(np.abs(a.column(name)))
        assert np.max(np.abs(a.column(name) - b.column(name))) <= 1e-10 * scale, name


def test_underwater_vehicle_reaches_the_speed_where_drag_balances_thrust(compiled_models):
    """d_u u + d_uu u² = X_T: u = (−d_u + √(d_u² + 4 d_uu X_T)) / (2 d_uu); the heel dies out (W = B)."""
    run = compiled_models("underwater_vehicle_6dof").simulate(duration=200.0)
    d_u, d_uu, X_T = (run.parameters[n] for n in ("d_u", "d_uu", "X_T"))
    assert run.column("u")[-1] == pytest.approx((-d_u + math.sqrt(d_u**2 + 4 * d_uu * X_T)) / (2 * d_uu), rel=1e-9)
    assert abs(run.column("phi")[-1]) < 1e-8
    assert np.max(np.abs(run.column("quaternion_norm") - 1)) < 1e-9


def test_underwater_vehicle_rolls_with_the_metacentric_period(compiled_models):
    """Without roll damping and thrust: (I_xx + A_p) φ̈ = −m g BG sin φ, period 2π √((I_xx + A_p)/(m g BG))
    (amplitude 0.01 rad: the finite-amplitude correction φ0²/16 is 6e-6)."""
    compiled = compiled_models("underwater_vehicle_6dof")
    run = compiled.simulate(parameters={"X_T": 0.0, "d_p": 0.0, "d_pp": 0.0}, initial_state={"phi": 0.01},
                            duration=20.0, integrator=TIGHT)  # fmt: skip
    phi, t = run.column("phi"), run.times
    down = np.flatnonzero(np.diff(np.sign(phi)) < 0)
    crossings = t[down] - phi[down] * (t[down + 1] - t[down]) / (phi[down + 1] - phi[down])
    P = run.parameters
    period = 2 * math.pi * math.sqrt((P["I_xx"] + P["A_p"]) / (P["m"] * P["g"] * P["BG"]))
    assert np.diff(crossings) == pytest.approx(period, rel=1e-5)


def test_quadrotor_hovers_in_equilibrium(compiled_models):
    run = compiled_models("quadrotor").simulate(parameters={"z_step": 0.0, "psi_step": 0.0})
    assert np.max(np.abs(run.column("z") - run.parameters["z_hover"])) < 1e-12
    assert max(np.max(np.abs(run.column(n))) for n in "uvwpqr") < 1e-12
    thrusts = [run.column(f"T_{k}") for k in range(1, 5)]
    assert np.allclose(thrusts, run.parameters["m"] * run.parameters["g"] / 4, rtol=1e-14, atol=0)


def test_quadrotor_steps_in_yaw_and_altitude(compiled_models):
    """Heading to 30 deg after t = 1 s, altitude from 1 m to 2 m after t = 5 s; both settle (PD, ζ = 0.7)."""
    run = compiled_models("quadrotor").simulate()
    t, heading, altitude = run.times, run.column("heading"), run.column("altitude")
    assert np.max(np.abs(heading[t < 1.0])) < 1e-12 and np.max(np.abs(altitude[t < 5.0] - 1.0)) < 1e-9
    assert heading[-1] == pytest.approx(30.0, abs=1e-3) and altitude[-1] == pytest.approx(2.0, abs=1e-3)
    assert heading.max() < 30.0 * 1.1 and altitude.max() < 2.0 + 0.1  # overshoot of ζ = 0.7: 4.6 %
    # The turn and the climb do not tilt a symmetric quadrotor: roll and pitch stay at round-off.
    assert np.max(np.abs(run.column("phi"))) < 1e-9 and np.max(np.abs(run.column("theta"))) < 1e-9


def test_a_quaternion_vehicle_starts_from_zyx_angles_given_by_name(compiled_models):
    """initial_state={"theta": ...} (and `--set theta=...`) sets q of R_z(ψ) R_y(θ) R_x(φ) (eq. 2.64)."""
    compiled = compiled_models("free_rigid_body_vehicle")
    run = compiled.simulate(initial_state={"phi": 0.3, "theta": -0.4, "psi": 2.0}, duration=0.01)
    assert [run.column(n)[0] for n in ("phi", "theta", "psi")] == pytest.approx([0.3, -0.4, 2.0], abs=1e-14)
    assert run.column("quaternion_norm")[0] == pytest.approx(1.0, abs=1e-15)


BOAT_WITH_ACTUATOR = """mechc: 1
name: boat_with_a_thruster
parameters: {m: 100.0, d: 50.0, T: 0.5, F: 200.0}
vehicle:
  dof: [u, v, r]
  mass: m
  inertia: [1.0, 1.0, 10.0]
  damping: {linear: [[d, 0, 0], [0, d, 0], [0, 0, d]]}
  actuators:
    thrust: {command: CMD, time_constant: T, initial: 0.0LIMITS}
  forces: {X: F*thrust}
simulate: {duration: 4.0, dt: 0.01}
"""


@pytest.mark.parametrize("command, limits, expected", [
    ("1.0", "", lambda t: 1 - np.exp(-t / 0.5)),                                   # first-order lag
    ("1.0", ", limits: [-0.6, 0.6]", lambda t: 0.6 * (1 - np.exp(-t / 0.5))),      # saturated command
    ("1.0", ", rate_limit: 0.25", lambda t: np.minimum(0.25 * t, 1 - np.exp(-t / 0.5))),  # slew, then the lag
])  # fmt: skip
def test_actuator_state_lags_saturates_and_slews(command, limits, expected):
    """δ̇ = clip((clip(u, limits) − δ)/T, ±rate): with the rate limit δ = 0.25 t until the lag is slower
    (the lag's rate (1 − δ)/T equals 0.25 at δ = 0.875, t = 3.5 s; up to then δ = 0.25 t < 1 − e^(−t/T))."""
    text = BOAT_WITH_ACTUATOR.replace("CMD", command).replace("LIMITS", limits)
    run = _vehicle(text).simulate(integrator=TIGHT)
    t = run.times[run.times <= 3.5]
    assert run.column("thrust")[: len(t)] == pytest.approx(expected(t), abs=1e-8)


BOAT_IN_A_CURRENT = """mechc: 1
name: boat_in_a_current
parameters: {m: 100.0, d: 50.0, rho: 1025.0, V_c: 0.8}
vehicle:
  dof: [u, v, r]
  mass: m
  inertia: [1.0, 1.0, 10.0]
  damping: {linear: [[d, 0, 0], [0, d, 0], [0, 0, d]]}
  flow: {density: rho, velocity: [0, V_c, 0]}
  initial: {psi: 0.5}
outputs:
  speed_through_water: V_T
  drift_angle: beta
  pressure: qbar
simulate: {duration: 30.0, dt: 0.1}
"""


def test_a_boat_drifts_with_the_current_its_damping_acts_on_the_relative_velocity():
    """Only the damping −d ν_r acts: ν_r → 0, so the boat moves with the current (east at V_c):
    ẋ → 0 and ẏ → V_c; at the start (ν = 0) ν_r = −Rᵀ v_c, V_T = V_c and β = asin(v_r/V_T)."""
    run = _vehicle(BOAT_IN_A_CURRENT).simulate(integrator=TIGHT)
    V_c, psi0 = 0.8, 0.5
    assert run.column("speed_through_water")[0] == pytest.approx(V_c, rel=1e-14)
    v_r0 = -V_c * math.cos(psi0)  # −(Rᵀ (0, V_c, 0))_y at ψ0
    assert run.column("drift_angle")[0] == pytest.approx(math.asin(v_r0 / V_c), abs=1e-14)  # β = asin(v_r/V_T)
    assert run.column("pressure")[0] == pytest.approx(1025.0 * V_c**2 / 2, rel=1e-14)
    y = run.column("y")
    assert (y[-1] - y[-2]) / 0.1 == pytest.approx(V_c, rel=1e-6)
    assert run.column("speed_through_water")[-1] < 1e-6
    assert np.max(np.abs(run.column("power_residual"))) <= POWER_RESIDUAL_BOUND


def test_a_run_with_impossible_mass_properties_is_refused_at_the_field(compiled_models):
    from mechc.errors import ModelError

    compiled = compiled_models("free_rigid_body_vehicle")
    with pytest.raises(ModelError) as raised:
        compiled.simulate(parameters={"Izz": 40.0}, duration=0.1)
    message = raised.value.format()
    assert "breaks the triangle inequality" in message and "with this run's Izz = 40" in message
    assert raised.value.diagnostics[0].span.line == compiled.model.location(("vehicle", "inertia")).line


def test_quaternion_projection_keeps_the_norm_at_round_off(compiled_models):
    """The layout's unit-norm row |q|² − 1 (state_layout.unit_norm) drives the generated projection."""
    run = compiled_models("free_rigid_body_vehicle").simulate(
        integrator=RK4(step=1e-2), duration=20.0, constraint_projection=True)  # fmt: skip
    assert np.max(np.abs(run.column("quaternion_norm") - 1)) < 1e-15


def test_an_accelerometer_in_free_fall_reads_zero_and_at_rest_reads_minus_g(compiled_models):
    """Specific force f = v̇ + ω × v − Rᵀ (0, 0, g) at B: 0 for a tumbling body in free fall (B = C), and
    −g along the body's down axis for a neutrally buoyant vehicle at rest (NED: f_z = −g)."""
    falling = _vehicle(VEHICLE_OF_THE_SAME_BODY).simulate(integrator=TIGHT)
    for axis in "xyz":
        assert np.max(np.abs(falling.column(f"specific_force_{axis}"))) < 1e-9
    resting = compiled_models("underwater_vehicle_6dof").simulate(
        parameters={"X_T": 0.0}, initial_state={"phi": 0.0}, duration=1.0)  # fmt: skip
    assert resting.column("specific_force_z") == pytest.approx(-resting.parameters["g"], rel=1e-14)
    assert np.max(np.abs(resting.column("specific_force_x"))) < 1e-14


def test_the_unrolled_lu_of_a_non_symmetric_mass_matrix_equals_a_pivoted_solve(compiled_models):
    """The vessel's M (sym(M) > 0, not symmetric) is solved by LU without pivoting in the rhs kernel:
    ν̇ equals numpy's pivoted solve of M ν̇ = b at random states."""
    from mechc.pipeline import load_model

    compiled = compiled_models("naval_vessel_4dof")
    eom = derive_model(load_model(MODELS / "naval_vessel_4dof.yaml"))
    assert eom.solve.positive_real and not eom.solve.positive_definite
    p = compiled.parameter_defaults
    rng = np.random.default_rng(12)
    for _ in range(5):
        x = np.concatenate([rng.normal(size=4) * [100, 100, 0.1, 1], rng.normal(size=4) * [5, 1, 0.05, 0.05]])
        values = {**dict(zip(eom.state, x)), **dict(zip(eom.parameters, p)), eom.time: 0.0}
        M = np.array([[float(se.sympify(e).xreplace(values)) for e in row] for row in eom.solve.matrix])
        b = np.array([float(se.sympify(e).xreplace(values)) for e in eom.solve.rhs])
        dx = np.zeros(compiled.module.N_RATES)
        assert compiled.kernels.rhs(0.0, x, np.asarray(p), dx) == 0
        assert dx[4:8] == pytest.approx(np.linalg.solve(M, b), rel=1e-11, abs=1e-14)
