"""``mechc simulate`` writes an .rrd whose series are the simulated trajectory (read back, strict mode)."""

from __future__ import annotations

import numpy as np
import pyarrow as pa
import pytest
import rerun as rr
from rerun.chunk import RrdReader
from typer.testing import CliRunner

from mechc.cli import app
from mechc.pipeline import compile_model

from .conftest import MODELS
from .test_log_rrd import read_entity


@pytest.fixture(autouse=True)
def strict(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    rr.set_strict_mode(True)
    yield
    rr.set_strict_mode(False)


def _series(reader, entity):
    table = read_entity(reader, entity, static=False).sort_by("sim_time")
    times = table["sim_time"].cast(pa.int64()).to_numpy() / 1e9
    values = table["Scalars:scalars"].combine_chunks().flatten().to_numpy()
    return times, values


def test_damped_pendulum_recording_holds_the_run(tmp_path):
    path = tmp_path / "damped.rrd"
    result = CliRunner().invoke(app, ["simulate", str(MODELS / "damped_pendulum.yaml"), "--duration", "3",
                                      "--set", "tau_amplitude=0.5", "--out", str(path), "-q"])
    assert result.exit_code == 0, result.output
    expected = compile_model(MODELS / "damped_pendulum.yaml").simulate(duration=3.0,
                                                                      parameters={"tau_amplitude": 0.5})
    reader = RrdReader(path)
    for entity, column in [("/coordinates/theta", "theta"), ("/rates/theta_dot", "theta_dot"),
                           ("/energy/E", "E"), ("/energy/power", "power"), ("/energy/residual", "power_residual"),
                           ("/inputs/tau", "tau"), ("/outputs/friction_torque", "friction_torque")]:
        times, values = _series(reader, entity)
        np.testing.assert_allclose(times, expected.times, atol=1e-9)
        np.testing.assert_array_equal(values, expected.column(column))
    # the recorded power balance closes: |dH/dt - q̇ᵀQ′| stays at rounding level
    _, residual = _series(reader, "/energy/residual")
    assert np.max(np.abs(residual)) < 1e-9
    assert reader.blueprints(), "the recording carries a default blueprint"
