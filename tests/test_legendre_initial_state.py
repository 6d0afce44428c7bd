"""Initial momenta p0 = M(q0) q̇0 of a Legendre-transformed model follow --set (notes eq. 4.142)."""

from __future__ import annotations

import csv

import numpy as np
import pytest
from typer.testing import CliRunner

from mechc.cli import app
from mechc.errors import SimulationError
from mechc.pipeline import compile_model
from mechc.simulate import Dopri5

from .conftest import MODELS

TIGHT = Dopri5(rtol=1e-12, atol=1e-14)
# Lagrange (q, q̇) and Legendre (q, p) integrated at rtol 1e-12 over 2 s (the same bound as the 1e-8).
SAME_ANGLES = 1e-8
# The CSV writes 17 significant digits; the runs differ by the integration error only.
CSV_DIGITS = 1e-8
OVERRIDE = {"m2": 2.0, "l1": 1.3}


@pytest.fixture(scope="module")
def moving_models(tmp_path_factory):
    """The double pendulum with θ̇1(0) = 0.4 in the file, as Lagrange and as Legendre (q, p)."""
    tmp = tmp_path_factory.mktemp("legendre")
    text = (MODELS / "double_pendulum.yaml").read_text().replace(
        "theta1: {initial: 1.5, rate: 0.0", "theta1: {initial: 1.5, rate: 0.4")
    assert "rate: 0.4" in text
    lagrange, legendre = tmp / "dp_moving.yaml", tmp / "dp_moving_legendre.yaml"
    lagrange.write_text(text.replace("name: double_pendulum", "name: dp_moving"))
    legendre.write_text(text.replace("name: double_pendulum", "name: dp_moving_legendre") + "formulation: hamiltonian\n")
    return compile_model(lagrange), compile_model(legendre), legendre


def _mass_matrix(v, theta2):
    c = np.cos(theta2)
    M11 = (v["m1"] + v["m2"]) * v["l1"] ** 2 + v["m2"] * v["l2"] ** 2 + 2 * v["m2"] * v["l1"] * v["l2"] * c
    M12 = v["m2"] * v["l2"] ** 2 + v["m2"] * v["l1"] * v["l2"] * c
    return np.array([[M11, M12], [M12, v["m2"] * v["l2"] ** 2]])


@pytest.mark.parametrize("initial", [{}, {"theta2": -0.3, "theta2_dot": 0.9}])
def test_momenta_use_the_overridden_parameters_and_rates(moving_models, initial):
    lagrange, legendre, _ = moving_models
    a = legendre.simulate(parameters=OVERRIDE, initial_state=initial, integrator=TIGHT, duration=2.0, dt=0.01)
    b = lagrange.simulate(parameters=OVERRIDE, initial_state=initial, integrator=TIGHT, duration=2.0, dt=0.01)
    qdot0 = np.array([b.column("theta1_dot")[0], b.column("theta2_dot")[0]])
    p0 = _mass_matrix(a.parameters, b.column("theta2")[0]) @ qdot0
    np.testing.assert_allclose(a.states[0, 2:], p0, rtol=1e-14)
    for name in ("theta1", "theta2", "theta1_dot", "theta2_dot"):
        np.testing.assert_allclose(a.column(name), b.column(name), atol=SAME_ANGLES)
    np.testing.assert_allclose(a.column("H"), b.column("E"), rtol=1e-9)


def test_explicit_momentum_and_its_rate_together_are_refused(moving_models):
    _, legendre, _ = moving_models
    with pytest.raises(SimulationError, match="give `theta1_dot` or the momentum `p_theta1`, not both"):
        legendre.simulate(initial_state={"theta1_dot": 0.1, "p_theta1": 0.2}, duration=0.1, dt=0.1)
    run = legendre.simulate(initial_state={"p_theta1": 0.2}, duration=0.1, dt=0.1)
    assert run.states[0, 2] == 0.2


def test_cli_set_parameter_gives_consistent_initial_momenta(moving_models, tmp_path):
    lagrange, _, path = moving_models
    out = tmp_path / "run.csv"
    result = CliRunner().invoke(app, ["simulate", str(path), "--set", "m2=2", "--set", "l1=1.3", "--set",
                                      "theta2_dot=0.9", "--integrator", "dopri5", "--rtol", "1e-12", "--atol",
                                      "1e-14", "--duration", "2", "--dt", "0.01", "--no-rrd", "--csv", str(out), "-q"])  # fmt: skip
    assert result.exit_code == 0, result.output
    with out.open() as f:
        rows = list(csv.DictReader(f))
    theta1 = np.array([float(r["theta1"]) for r in rows])
    b = lagrange.simulate(parameters=OVERRIDE, initial_state={"theta2_dot": 0.9}, integrator=TIGHT, duration=2.0, dt=0.01)
    np.testing.assert_allclose(theta1, b.column("theta1"), atol=CSV_DIGITS)
