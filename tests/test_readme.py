"""The README's examples are true: its model runs with the physics it claims, its commands are CI's."""

from __future__ import annotations

import re

import numpy as np

from mechc.simulate import Outcome

from .conftest import ROOT

README = (ROOT / "README.md").read_text()


def _block_after(marker: str, language: str) -> str:
    match = re.search(rf"<!-- {marker} -->\s*```{language}\n(.*?)```", README, re.S)
    assert match, f"README has no ```{language} block after <!-- {marker} -->"
    return match.group(1)


def test_readme_has_exactly_two_setup_commands():
    run = _block_after("run-command", "bash").strip().splitlines()
    test = _block_after("test-command", "bash").strip().splitlines()
    assert len(run) == 1 and len(test) == 1
    assert "mechc simulate models/double_pendulum.yaml" in run[0]
    assert "'.[test]'" in test[0] and "pytest" in test[0]


def test_ci_runs_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text()
    assert "<!-- test-command -->" in ci  # .ci/run extracts and runs that very block


def test_readme_model_runs_and_balances_energy(tmp_path):
    """The documented model: the energy balance dH/dt = q̇ᵀQ′ (eq. 4.162) holds along the run."""
    from mechc.pipeline import compile_model

    path = tmp_path / "driven_pendulum.yaml"
    path.write_text(_block_after("readme-model", "yaml"))
    run = compile_model(path).simulate()
    assert run.outcome in (Outcome.finished, Outcome.stop_condition)
    H, power, t = run.column("H"), run.column("power"), run.times
    rate = (H[2:] - H[:-2]) / (t[2:] - t[:-2])
    np.testing.assert_allclose(rate, power[1:-1], atol=1e-3 * np.max(np.abs(power)))
    np.testing.assert_allclose(run.column("bob_y"), -np.cos(run.column("theta")), rtol=1e-12)
    np.testing.assert_allclose(run.column("tau"), 0.5 * np.sin(2 * t), rtol=1e-12, atol=1e-15)
