"""The aircraft of Example 7 (models/aircraft_navion.yaml): trim in level flight, phugoid and short period.

Lanchester's phugoid: at constant angle of attack and energy, V² + 2 g h = const and the lift
L = W V²/V0² give ḧ = −2 g² h / V0², so ω_p = √2 g / V0, T = √2 π V0 / g. It holds when the
pitching motion does not couple in (no pitch damping, Cm_q = CL_q = 0); the Navion's full model
is compared with R. C. Nelson's published eigenvalues for the same data (Flight Stability and
Automatic Control, 2nd ed.: phugoid −0.017 ± 0.213i, short period −2.51 ± 2.59i with Cm_alpha_dot).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechc.linearize import linearize, trim
from mechc.simulate import Outcome

LONGITUDINAL = ("u", "w", "q", "theta")


@pytest.fixture(scope="module")
def aircraft(compiled_models):
    return compiled_models("aircraft_navion")


def _point(compiled, parameters=None):
    point = trim(compiled, parameters=parameters)
    values = dict(zip(compiled.parameter_names, point.p))
    return point, values, linearize(compiled, x=point.x, parameters=values)


def _longitudinal_eigenvalues(lin):
    """Eigenvalues of the (u, w, q, theta) block; the rest of A does not feed it at wings level."""
    rows = [lin.state_names.index(s) for s in LONGITUDINAL]
    others = [i for i in range(len(lin.state_names)) if i not in rows]
    assert np.all(lin.A[np.ix_(rows, others)] == 0.0)  # decoupled: x, y, z, the lateral states do not enter
    eigenvalues = np.linalg.eigvals(lin.A[np.ix_(rows, rows)])
    oscillatory = sorted((e for e in eigenvalues if e.imag > 0), key=abs)
    assert len(oscillatory) == 2
    return oscillatory  # phugoid, short period


def _airspeed(compiled, point):
    names = list(compiled.state_names)
    return math.hypot(point.x[names.index("u")], point.x[names.index("w")])


def test_trim_finds_level_flight_with_lift_equal_to_weight(aircraft):
    point, p, _ = _point(aircraft, parameters={"delta_e": 0.02, "X_T": 1000.0})  # start away from the trim
    assert point.largest_residual <= 1e-10
    assert set(point.free) == {"theta", "w", "delta_e", "X_T"}
    names = list(aircraft.state_names)
    u, w, theta = (point.x[names.index(n)] for n in ("u", "w", "theta"))
    alpha = math.atan2(w, u)
    assert theta == pytest.approx(alpha, abs=1e-12)  # level: flight path angle theta - alpha = 0
    qbar = 0.5 * p["rho"] * (u * u + w * w)
    c_lift = np.interp(alpha, [0.034907, 0.069813], [0.343, 0.498])  # the CL table's segment: 0.41 + 4.44 (a - 0.05)
    lift = qbar * p["S"] * (c_lift + p["CL_de"] * p["delta_e"])
    drag = qbar * p["S"] * np.interp(alpha, [0.034907, 0.069813], [0.04546, 0.05727])  # the CD table's segment
    # level flight: lift and drag are vertical and horizontal, the thrust is along the body axis at theta
    assert lift + p["X_T"] * math.sin(theta) == pytest.approx(p["m"] * p["g"], rel=1e-9)
    assert p["X_T"] * math.cos(theta) == pytest.approx(drag, rel=1e-9)
    assert lift / drag > 8  # a light aircraft's lift-to-drag ratio
    assert abs(p["delta_e"]) < math.radians(2)


def test_phugoid_without_pitch_damping_is_lanchesters(aircraft):
    point, _, lin = _point(aircraft, parameters={"Cm_q": 0.0, "CL_q": 0.0})
    phugoid, short_period = _longitudinal_eigenvalues(lin)
    lanchester = math.sqrt(2) * math.pi * _airspeed(aircraft, point) / 9.81
    assert 2 * math.pi / phugoid.imag == pytest.approx(lanchester, rel=0.10)  # measured: 24.37 s vs 24.29 s


def test_navion_phugoid_and_short_period_modes(aircraft):
    point, _, lin = _point(aircraft)
    phugoid, short_period = _longitudinal_eigenvalues(lin)
    lanchester = math.sqrt(2) * math.pi * _airspeed(aircraft, point) / 9.81
    period = 2 * math.pi / phugoid.imag
    assert period == pytest.approx(2 * math.pi / 0.213, rel=0.10)  # Nelson's full model; measured 29.44 s
    assert lanchester < period < 1.3 * lanchester  # pitch damping lengthens it (measured by 21 %)
    zeta_p = -phugoid.real / abs(phugoid)
    zeta_sp = -short_period.real / abs(short_period)
    assert 0 < zeta_p < 0.2  # lightly damped
    assert zeta_sp > 0.4  # well damped (measured 0.58)
    assert abs(short_period) > 10 * abs(phugoid)  # and much faster (3.57 vs 0.214 rad/s)
    assert short_period.imag == pytest.approx(2.59, rel=0.15)  # Nelson's, who adds Cm_alpha_dot damping


def test_a_run_started_at_the_trim_stays_there(aircraft):
    run = aircraft.simulate()
    assert run.outcome is Outcome.finished
    altitude, airspeed = run.column("altitude"), run.column("airspeed")
    assert np.max(np.abs(altitude - 1000.0)) < 1e-5  # 120 s: four phugoid periods
    assert np.max(np.abs(airspeed - airspeed[0])) < 1e-6
    assert airspeed[0] == pytest.approx(53.645, rel=1e-3)  # 176 ft/s


def test_a_vehicle_table_with_outside_error_stops_the_run_where_alpha_leaves_its_grid(tmp_path):
    """Full nose-up elevator pitches the aircraft past the CL table's 20 deg: the run stops there."""
    from mechc.pipeline import compile_model

    from .conftest import MODELS

    text = (MODELS / "aircraft_navion.yaml").read_text()
    text = text.replace("outside: clamp", "outside: error", 1)  # the CL table
    text = text.replace("value: 0.001111904613", "value: -0.3")  # delta_e: trailing edge up
    path = tmp_path / "aircraft_navion.yaml"
    path.write_text(text)
    run = compile_model(path).simulate(duration=20.0)
    assert run.outcome is Outcome.stop_condition and run.outcome_detail.endswith("`CL_alpha_table_outside`")
    assert run.column("angle_of_attack")[-1] == pytest.approx(20.0, abs=0.05)
