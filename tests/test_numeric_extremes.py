"""Numeric extremes on the command line end in a clear message (exit 2) or a run outcome (exit 1).

None of them may reach a traceback: overflow inside the jitted loops, output times that
overflow, steps counts beyond int64, a fixed step longer than the output interval.
"""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from mechc.cli import app

from .conftest import MODELS

runner = CliRunner()


def _simulate(*args):
    result = runner.invoke(app, ["simulate", *[str(a) for a in args], "--no-rrd", "-q"], catch_exceptions=False)
    assert "Traceback" not in result.output
    return result


@pytest.mark.parametrize("integrator", ["dopri5", "rk4"])
def test_huge_gravity_is_a_run_outcome_not_a_division_error(integrator):
    # g = 1e200: the pendulum's period is ~1e-100 s; dopri5's starting-step estimate divided 0 by 0,
    # and rk4 "finished" with rates of 1e197 (finite, under the bounded force sin θ).
    result = _simulate(MODELS / "pendulum.yaml", "--set", "g=1e200", "--integrator", integrator)
    assert result.exit_code == 1, result.output
    assert "blew up" in result.output or "step size fell below" in result.output


def test_mass_near_the_largest_float_in_the_file_is_a_located_error(tmp_path):
    # m*g = 9.81e308 overflows at the default values written in the file: refused where it stands.
    heavy = tmp_path / "heavy.yaml"
    heavy.write_text((MODELS / "pendulum.yaml").read_text().replace(
        "m: {value: 1.0, unit: kg, description: mass of the bob}", "m: 1.0e308"))  # fmt: skip
    result = _simulate(heavy)
    assert result.exit_code == 2, result.output
    assert "`m*g` is not finite at the default parameter values" in result.output


def test_mass_near_the_largest_float_set_for_a_run_is_a_run_outcome():
    # The same mass given for one run (no validation at defaults) ends as an outcome, not a ZeroDivisionError.
    result = _simulate(MODELS / "pendulum.yaml", "--set", "m=1e308")
    assert result.exit_code == 1, result.output
    assert "The state became NaN or infinite" in result.output


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (["--dt", "1e-320"], "output intervals: too many to store or even count"),
        (["--duration", "1e300", "--dt", "1e-300"], "output intervals: too many to store or even count"),
        (["--max-steps", "1" + "0" * 30], "max_steps must be a whole number from 1 to 9223372036854775807"),
        (["--integrator", "rk4", "--step", "1"], "--step (1) must not exceed dt (0.01)"),
        (["--max-memory", "lots"], "--max-memory expects a size such as 4GB"),
    ],
)
def test_extreme_options_are_refused_with_exit_2(options, message):
    result = _simulate(MODELS / "pendulum.yaml", *options)
    assert result.exit_code == 2, result.output
    assert message in result.output


@pytest.mark.parametrize(("duration", "dt"), [("1e9", "1e-6"), ("1e4", "1e-4")])
def test_a_run_beyond_the_memory_budget_is_refused_before_it_allocates(duration, dt):
    # Before: 1e15 rows asked numpy for 7 PiB (a traceback); 1e8 rows died at 1.7 GB.
    result = _simulate(MODELS / "pendulum.yaml", "--duration", duration, "--dt", dt)
    assert result.exit_code == 2, result.output
    assert "more than the memory budget of 2 GiB" in result.output
    assert "a larger dt" in result.output and "--max-memory" in result.output


def test_max_memory_sets_the_budget(tmp_path):
    # 100001 rows of the pendulum's 11 columns: ~18 MB with the output copy.
    refused = _simulate(MODELS / "pendulum.yaml", "--dt", "1e-4", "--max-memory", "10MB")
    assert refused.exit_code == 2 and "more than the memory budget of 9.54 MiB" in refused.output
    csv = tmp_path / "long.csv"
    allowed = _simulate(MODELS / "pendulum.yaml", "--dt", "1e-4", "--max-memory", "64MB", "--csv", csv)
    assert allowed.exit_code == 0, allowed.output
    assert sum(1 for _ in csv.open()) == 100002  # header and every row
