"""The .rrd round trip: every series, time and property read back headless with RrdReader."""

from __future__ import annotations

import dataclasses
import time
import uuid

import numpy as np
import pyarrow as pa
import pytest
from .test_log_trajectory import OBSERVED, SOURCE, harmonic_trajectory

from mechc.errors import OutputError
from mechc.log import write_rrd

rr = pytest.importorskip("rerun")
from rerun.chunk import RrdReader  # noqa: E402

GROUPS = {"drive": "inputs"}
ENTITIES = {
    "x": "/coordinates/x",
    "x_dot": "/rates/x_dot",
    "T": "/energy/T",
    "V": "/energy/V",
    "E": "/energy/E",
    "H": "/energy/H",
    "power": "/energy/power",
    "power_residual": "/energy/residual",
    "drive": "/inputs/drive",
    "spring_force": "/outputs/spring_force",
}
TIME_TOLERANCE = 1e-9  # seconds; times are stored as integer nanoseconds


@pytest.fixture(autouse=True)
def strict(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    monkeypatch.delenv("RERUN", raising=False)
    rr.set_strict_mode(True)  # bad log calls raise instead of being dropped with a warning
    yield
    rr.set_strict_mode(False)


@pytest.fixture(scope="module")
def run():
    return harmonic_trajectory()


@pytest.fixture
def written(tmp_path, run):
    path = write_rrd(run, tmp_path / "run.rrd", recording_id="test-run", groups=GROUPS)
    return path, RrdReader(path)


def read_entity(reader, entity, *, static=None, store=None):
    """All chunks logged at exactly ``entity`` -> one pyarrow Table."""
    chunks = reader.stream(store=store).filter(content=entity, is_static=static).to_chunks()
    assert chunks, f"nothing logged at {entity}"
    tables = [pa.Table.from_batches([c.to_record_batch()]) for c in chunks]
    return pa.concat_tables(tables, promote_options="permissive")


def test_returns_the_path_and_leaves_no_temporary(tmp_path, written):
    path, _ = written
    assert path == tmp_path / "run.rrd" and path.stat().st_size > 0
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


def test_recording_identity(written):
    _, reader = written
    [recording] = reader.recordings()
    assert recording.application_id == "mechc"
    assert recording.recording_id == "test-run"


def test_every_series_round_trips(written, run):
    _, reader = written
    rows = len(run.times)
    for name, entity in ENTITIES.items():
        table = read_entity(reader, entity, static=False).sort_by("step")
        assert table.num_rows == rows, entity
        values = table["Scalars:scalars"].combine_chunks().flatten()
        assert values.type == pa.float64(), entity
        np.testing.assert_array_equal(values.to_numpy(), run.column(name), err_msg=entity)
        seconds = table["sim_time"].cast(pa.int64()).to_numpy() / 1e9
        np.testing.assert_allclose(seconds, run.times, rtol=0, atol=TIME_TOLERANCE, err_msg=entity)
        np.testing.assert_array_equal(table["step"].to_numpy(), np.arange(rows))
        styling = read_entity(reader, entity, static=True)
        assert styling["SeriesLines:names"].to_pylist() == [[name]], entity


def test_only_simulation_timelines(written):
    _, reader = written
    summary = reader.store().summary()
    assert "log_time" not in summary
    assert "/coordinates/x rows=10000 static=False timelines=['sim_time', 'step']" in summary


def test_properties(written, run):
    _, reader = written
    model = read_entity(reader, "/__properties/model").to_pylist()[0]
    assert model["name"] == ["oscillator"]
    assert model["integrator"] == ["rk4"]
    assert model["outcome"] == ["finished"]
    assert model["mechc_version"] == ["0.1.0"]
    assert model["steps"] == [run.steps]
    assert model["outcome_time"] == [run.outcome_time]
    parameters = read_entity(reader, "/__properties/parameters").to_pylist()[0]
    assert parameters["m"] == [2.0] and parameters["k"] == [8.0]
    units = read_entity(reader, "/__properties/units").to_pylist()[0]
    assert units["k"] == ["N/m"]
    info = read_entity(reader, "/__properties")
    assert ["oscillator (rk4)"] in info["RecordingInfo:name"].to_pylist()


def test_model_text_and_outcome(written, run):
    _, reader = written
    document = read_entity(reader, "/model/source", static=True).to_pylist()[0]
    assert document["TextDocument:text"] == [SOURCE]
    [log] = read_entity(reader, "/outcome").to_pylist()
    assert log["TextLog:text"] == [run.message]
    assert log["step"] == len(run.times) - 1


def test_blueprint_has_the_views(written):
    _, reader = written
    [blueprint] = reader.blueprints()
    assert blueprint.application_id == "mechc"
    names = set()
    for chunk in reader.stream(store=blueprint).to_chunks():
        table = pa.Table.from_batches([chunk.to_record_batch()])
        if "ViewBlueprint:display_name" in table.column_names:
            names.update(n for row in table["ViewBlueprint:display_name"].to_pylist() for n in row)
    assert names == {"Coordinates (m)", "Rates (m/s)", "Energy", "Power", "Power balance residual", "Inputs",
                     "Forces", "Model", "Outcome"}


def test_default_groups_and_fresh_recording_ids(tmp_path, run):
    first = RrdReader(write_rrd(run, tmp_path / "a.rrd", application_id="other"))
    second = RrdReader(write_rrd(run, tmp_path / "b.rrd", application_id="other"))
    assert first.recordings()[0].application_id == "other"
    ids = {first.recordings()[0].recording_id, second.recordings()[0].recording_id}
    assert len(ids) == 2 and all(uuid.UUID(i) for i in ids)
    assert read_entity(first, "/outputs/drive", static=False).num_rows == len(run.times)


def test_extra_logger_runs_before_the_file_closes(tmp_path, run):
    def log_geometry(rec):
        rec.log("world/pivot", rr.Points3D([[0.0, 0.0, 0.0]]), static=True)

    reader = RrdReader(write_rrd(run, tmp_path / "g.rrd", extra_logger=log_geometry))
    assert read_entity(reader, "/world/pivot", static=True).num_rows == 1


def test_failure_keeps_the_old_file(tmp_path, run):
    target = tmp_path / "run.rrd"
    target.write_bytes(b"previous recording")

    def broken(rec):
        raise RuntimeError("3D logging failed")

    with pytest.raises(RuntimeError, match="3D logging failed"):
        write_rrd(run, target, extra_logger=broken)
    assert target.read_bytes() == b"previous recording"
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


def test_bad_groups_are_rejected(tmp_path, run):
    with pytest.raises(ValueError, match="must be one of"):
        write_rrd(run, tmp_path / "x.rrd", groups={"drive": "forces"})
    with pytest.raises(ValueError, match="not observed"):
        write_rrd(run, tmp_path / "x.rrd", groups={"nothing": "inputs"})


def test_missing_directory_is_an_output_error(tmp_path, run):
    with pytest.raises(OutputError, match="nowhere"):
        write_rrd(run, tmp_path / "nowhere" / "run.rrd")


def test_rerun_disabled_is_an_output_error(tmp_path, run, monkeypatch):
    monkeypatch.setenv("RERUN", "off")
    with pytest.raises(OutputError, match="RERUN=off"):
        write_rrd(run, tmp_path / "off.rrd")
    assert not (tmp_path / "off.rrd").exists()


def test_write_time_for_100k_rows(tmp_path, capsys):
    big = harmonic_trajectory(rows=100_000)
    series = len(big.state_names) + len(OBSERVED)
    start = time.perf_counter()
    path = write_rrd(big, tmp_path / "big.rrd")
    elapsed = time.perf_counter() - start
    with capsys.disabled():
        size = path.stat().st_size / 1e6
        print(f"\nwrite_rrd: {len(big.times)} rows x {series} series in {elapsed:.3f} s ({size:.1f} MB)")


def test_property_names_that_clash_with_rerun_or_change_type(tmp_path, run):
    """rr.AnyValues caches a field's type per process by name; typed arrays avoid the clash."""
    awkward = dataclasses.replace(
        run, parameters={"name": 1.0, "drop_untyped_nones": 2.0, "steps": 0.5}, units={"name": "kg"}
    )
    reader = RrdReader(write_rrd(awkward, tmp_path / "awkward.rrd"))
    parameters = read_entity(reader, "/__properties/parameters").to_pylist()[0]
    assert parameters["name"] == [1.0] and parameters["drop_untyped_nones"] == [2.0]
    assert parameters["steps"] == [0.5]
    assert read_entity(reader, "/__properties/units").to_pylist()[0]["name"] == ["kg"]


def test_empty_trajectory(tmp_path, run):
    empty = dataclasses.replace(run, times=run.times[:0], states=run.states[:0], observed=run.observed[:0])
    reader = RrdReader(write_rrd(empty, tmp_path / "empty.rrd"))
    assert read_entity(reader, "/coordinates/x", static=False).num_rows == 0
    assert read_entity(reader, "/outcome")["TextLog:text"].to_pylist() == [[run.message]]
