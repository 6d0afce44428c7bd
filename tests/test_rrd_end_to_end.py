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


def _view_names(reader):
    [blueprint] = reader.blueprints()
    names = []
    for chunk in reader.stream(store=blueprint).to_chunks():
        table = pa.Table.from_batches([chunk.to_record_batch()])
        if "ViewBlueprint:display_name" in table.column_names:
            names += [n for row in table["ViewBlueprint:display_name"].to_pylist() for n in row]
    return names


def test_cartesian_pendulum_recording_groups_the_constraint_force(tmp_path):
    """`mechc simulate` puts λ under /constraints/lambda_rod (not a bare /outputs/rod), with its residuals, and the
    power-balance residual in a panel of its own; λ = −(m/l)(ẋ² + ẏ² + g y) (notes eq. 1.18)."""
    path = tmp_path / "cartesian.rrd"
    result = CliRunner().invoke(app, ["simulate", str(MODELS / "pendulum_cartesian.yaml"), "--duration", "2",
                                      "--out", str(path), "-q"])
    assert result.exit_code == 0, result.output
    reader = RrdReader(path)
    _, force = _series(reader, "/constraints/lambda_rod")
    expected = compile_model(MODELS / "pendulum_cartesian.yaml").simulate(duration=2.0)
    x_dot, y_dot, y = (expected.column(n) for n in ("x_dot", "y_dot", "y"))
    np.testing.assert_allclose(force, -(1.0 / 1.0) * (x_dot**2 + y_dot**2 + 9.81 * y), rtol=1e-7)
    assert read_entity(reader, "/constraints/lambda_rod", static=True)["SeriesLines:names"].to_pylist() == [["lambda_rod"]]
    for absent in ("/outputs/rod", "/outputs/rod_position_residual"):
        assert not reader.stream().filter(content=absent).to_chunks(), absent
    names = _view_names(reader)
    assert {"Coordinates (m)", "Rates (m/s)", "Constraint forces λ", "Constraint residuals", "Power balance residual",
            "Angles (rad)"} <= set(names)
    assert "Bodies" not in names  # no bodies, no 3D view


def test_bodies_recording_has_the_3d_view_beside_the_panels(tmp_path):
    path = tmp_path / "arm.rrd"
    result = CliRunner().invoke(app, ["simulate", str(MODELS / "planar_manipulator.yaml"), "--duration", "1",
                                      "--out", str(path), "-q"])
    assert result.exit_code == 0, result.output
    names = _view_names(RrdReader(path))
    assert names.count("Bodies") == 1
    assert {"Coordinates (rad)", "Rates (rad/s)", "Energy", "Positions · tool_z ≡ 0", "Velocities · tool_vz ≡ 0",
            "Accelerations · tool_az ≡ 0", "Model", "Outcome"} <= set(names)


def test_declared_output_unit_places_the_angle_and_is_recorded(tmp_path):
    """pendulum_cartesian declares `theta: {expression: atan2(x, y), unit: rad}`: an `Angles (rad)` panel, and the
    unit among the recording's and the Parquet file's units."""
    import json

    import pyarrow.parquet as pq

    path, table = tmp_path / "c.rrd", tmp_path / "c.parquet"
    result = CliRunner().invoke(app, ["simulate", str(MODELS / "pendulum_cartesian.yaml"), "--duration", "1",
                                      "--out", str(path), "--parquet", str(table), "-q"])
    assert result.exit_code == 0, result.output
    reader = RrdReader(path)
    assert "Angles (rad)" in _view_names(reader) and "Outputs" not in _view_names(reader)
    assert read_entity(reader, "/__properties/units").to_pylist()[0]["theta"] == ["rad"]
    units = json.loads(pq.read_schema(table).metadata[b"mechc.units"])
    assert units["theta"] == "rad" and units["x"] == "m"
