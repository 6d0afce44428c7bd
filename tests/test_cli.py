"""Every command and exit code of the ``mechc`` CLI, through typer's CliRunner."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from typer.testing import CliRunner

from mechc.cli import app

from .conftest import MODELS, ROOT

runner = CliRunner()
BAD_MODEL = ROOT / "tests" / "bad_models" / "03_unknown_name.yaml"


def _invoke(*args):
    return runner.invoke(app, [str(a) for a in args], catch_exceptions=False)


def test_version():
    import mechc

    result = _invoke("--version")
    assert result.exit_code == 0
    assert result.output.strip() == f"mechc {mechc.__version__}"


def test_help_lists_every_command():
    result = _invoke("--help")
    assert result.exit_code == 0
    for command in ("validate", "simulate", "check", "equations", "schema"):
        assert command in result.output


def test_validate_valid_models_exit_0():
    result = _invoke("validate", *sorted(MODELS.glob("*.yaml")))
    assert result.exit_code == 0
    assert result.output.count(": valid") == len(list(MODELS.glob("*.yaml")))


def test_validate_bad_model_exit_2_without_traceback():
    result = _invoke("validate", MODELS / "pendulum.yaml", BAD_MODEL)
    assert result.exit_code == 2
    assert "Traceback" not in result.output
    assert f"{BAD_MODEL}:" in result.output
    assert "1 of 2 model file(s) invalid" in result.output


def test_validate_missing_file_exit_2():
    result = _invoke("validate", ROOT / "no_such_model.yaml")
    assert result.exit_code == 2
    assert "no_such_model.yaml" in result.output


def test_simulate_writes_rrd_csv_and_parquet(tmp_path):
    rrd, csv, parquet = tmp_path / "p.rrd", tmp_path / "p.csv", tmp_path / "p.parquet"
    result = _invoke("simulate", MODELS / "pendulum.yaml", "--duration", "2", "--out", rrd, "--csv", csv,
                     "--parquet", parquet, "--set", "l=2", "--set", "theta=0.2")
    assert result.exit_code == 0, result.output
    assert "Reached the end time" in result.output
    for stage in ("load", "derive", "compile", "simulate", "write"):
        assert f"✓ {stage}" in result.output
    assert rrd.stat().st_size > 0 and parquet.stat().st_size > 0
    table = np.genfromtxt(csv, delimiter=",", names=True)
    assert table["t"][-1] == pytest.approx(2.0)
    assert table["theta"][0] == pytest.approx(0.2)
    # --set l=2 reached the kernels: the bob hangs 2 m from the pivot throughout.
    np.testing.assert_allclose(np.hypot(table["bob_x"], table["bob_y"]), 2.0, rtol=1e-12)


def test_simulate_default_output_is_named_after_the_model(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = _invoke("simulate", MODELS / "cylinder_on_slope.yaml", "-q")
    assert result.exit_code == 0, result.output
    assert "stop condition `end_of_slope`" in result.output
    assert (tmp_path / "cylinder_on_slope.rrd").exists()


def test_simulate_unknown_override_exit_2(tmp_path):
    result = _invoke("simulate", MODELS / "pendulum.yaml", "--set", "thetta=0.2", "--no-rrd")
    assert result.exit_code == 2
    assert "Did you mean `theta`?" in result.output
    result = _invoke("simulate", MODELS / "pendulum.yaml", "--set", "l=abc", "--no-rrd")
    assert result.exit_code == 2
    assert "not a finite number" in result.output


def test_simulate_unknown_integrator_exit_2():
    result = _invoke("simulate", MODELS / "pendulum.yaml", "--integrator", "rk5", "--no-rrd")
    assert result.exit_code == 2
    assert "rk4" in result.output


def test_simulate_invalid_model_exit_2():
    result = _invoke("simulate", BAD_MODEL, "--no-rrd")
    assert result.exit_code == 2
    assert "Traceback" not in result.output


def test_simulate_run_that_ends_early_exit_1_and_keeps_results(tmp_path):
    csv = tmp_path / "partial.csv"
    result = _invoke("simulate", MODELS / "pendulum.yaml", "--max-steps", "50", "--integrator", "rk4", "--no-rrd",
                     "--csv", csv)
    assert result.exit_code == 1
    assert "max_steps" in result.output
    table = np.genfromtxt(csv, delimiter=",", names=True)
    assert 0 < len(table) < 1001
    assert table["t"][-1] == pytest.approx(50 * 0.01)


def test_equations_plain_and_latex():
    result = _invoke("equations", MODELS / "pendulum.yaml")
    assert result.exit_code == 0
    assert "M[theta, theta] = l**2*m" in result.output
    assert "f[theta] = -g*l*m*sin(theta)" in result.output
    latex = _invoke("equations", MODELS / "pendulum.yaml", "--latex")
    assert latex.exit_code == 0
    assert r"\sin{\left(\theta \right)}" in latex.output


def test_equations_invalid_model_exit_2():
    assert _invoke("equations", BAD_MODEL).exit_code == 2


def test_schema_writes_the_committed_schema(tmp_path):
    result = _invoke("schema", "--out-dir", tmp_path)
    assert result.exit_code == 0
    written = json.loads((tmp_path / "mechc-model-v1.json").read_text())
    committed = json.loads((ROOT / "schemas" / "mechc-model-v1.json").read_text())
    assert written == committed


def test_check_good_models_exit_0():
    result = _invoke("check", MODELS / "pendulum.yaml", MODELS / "cylinder_on_slope.yaml")
    assert result.exit_code == 0, result.output
    assert result.output.count(": outcome: ok:") == 2 and ": FAILED" not in result.output


def test_check_exit_codes_for_invalid_and_failing(tmp_path):
    failing = tmp_path / "few_steps.yaml"
    from .test_regression_checks import without_checks

    failing.write_text(without_checks((MODELS / "pendulum.yaml").read_text()) + "  max_steps: 3\n")
    result = _invoke("check", failing)
    assert result.exit_code == 1
    assert ": outcome: FAILED: Reached max_steps" in result.output and "raise --max-steps" in result.output
    assert _invoke("check", BAD_MODEL).exit_code == 2


LIGHT_VALIDATE_MODELS = [
    "double_pendulum",  # Lagrangian
    "pendulum_hamiltonian",  # hamiltonian:
    "mass_spring_2dof_phs",  # port_hamiltonian:
    "energy_shaping_full",  # controller: ida_pbc
    "double_pendulum_ida_pbc",  # controller on a Lagrangian plant
    "pendulum_cartesian",  # constraints
    "planar_manipulator",  # bodies
    "aircraft_navion",  # vehicle: with a trim: section, whose names validation checks
]


@pytest.mark.parametrize(
    "argv", [["--help"]] + [["validate", str(MODELS / f"{name}.yaml")] for name in LIGHT_VALIDATE_MODELS]
)
def test_help_and_validate_import_no_heavy_library(argv):
    """``mechc --help`` and ``mechc validate`` stay fast: no numba, sympy, symengine or rerun."""
    code = (
        "import sys\n"
        "from mechc.cli import app\n"
        f"try:\n    app({argv!r})\nexcept SystemExit:\n    pass\n"
        "heavy = [m for m in ('numba', 'llvmlite', 'sympy', 'symengine', 'rerun', 'scipy') if m in sys.modules]\n"
        "print('HEAVY', heavy)\n"
    )
    output = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    assert "HEAVY []" in output
    if argv[0] == "validate":
        assert ": valid" in output  # the sections were read, not skipped by an early error


def test_simulate_step_reaches_structure_preserving_integrators(tmp_path):
    """--step sets the step of every fixed-step integrator; an option it does not take is refused."""
    csv = tmp_path / "h.csv"
    result = _invoke("simulate", MODELS / "pendulum_hamiltonian.yaml", "--integrator", "implicit_midpoint",
                     "--step", "0.05", "--dt", "0.1", "--duration", "1", "--no-rrd", "--csv", csv, "-q")
    assert result.exit_code == 0, result.output
    assert "20 steps" in result.output  # 1 s at the step given (output every 0.1 s), not the model's 0.001
    refused = _invoke("simulate", MODELS / "pendulum.yaml", "--integrator", "rk4", "--rtol", "1e-6", "--no-rrd")
    assert refused.exit_code == 2
    assert "--rtol does not apply to the integrator `rk4`" in refused.output


def test_simulate_summary_reports_the_power_balance_for_dissipative_models():
    """Energy drift only where H is conserved; the power-balance residual where forces or R do work (4.163, 4.174)."""
    import re

    conservative = _invoke("simulate", MODELS / "pendulum.yaml", "--duration", "2", "--no-rrd", "-q")
    assert conservative.exit_code == 0, conservative.output
    assert "energy H drift" in conservative.output and "residual" not in conservative.output
    for name, column in (("damped_pendulum", "power_residual"), ("mass_spring_2dof_phs", "power_balance_residual")):
        result = _invoke("simulate", MODELS / f"{name}.yaml", "--duration", "2", "--no-rrd", "-q")
        assert result.exit_code == 0, result.output
        assert "drift" not in result.output
        worst = float(re.search(rf"max \|{column}\| (\S+)", result.output)[1])
        assert worst <= 1e-9  # the balance closes to round-off and solver tolerance while H itself falls
