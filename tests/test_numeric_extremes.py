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


def test_mass_near_the_largest_float_is_a_run_outcome(tmp_path):
    heavy = tmp_path / "heavy.yaml"
    heavy.write_text((MODELS / "pendulum.yaml").read_text().replace(
        "m: {value: 1.0, unit: kg, description: mass of the bob}", "m: 1.0e308"))  # fmt: skip
    result = _simulate(heavy)
    assert result.exit_code == 1, result.output
    assert "The state became NaN or infinite" in result.output
