"""CSV and Parquet round trips: same names, bit-identical values, run metadata."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pyarrow.parquet as pq
import pytest
from .test_log_trajectory import harmonic_trajectory

from mechc.errors import OutputError
from mechc.log import write_csv, write_parquet


@pytest.fixture(scope="module")
def run():
    return harmonic_trajectory()


def _same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))


def test_csv_round_trip_is_bit_identical(tmp_path, run):
    path = write_csv(run, tmp_path / "run.csv")
    assert path == tmp_path / "run.csv"
    with open(path, encoding="utf-8") as file:
        header = file.readline().rstrip("\n").split(",")
    assert tuple(header) == run.names
    values = np.loadtxt(path, delimiter=",", skiprows=1, dtype=np.float64)
    assert values.shape == (len(run.times), len(run.names))
    assert _same_bits(values, run.table())


def test_csv_keeps_awkward_floats_exact(tmp_path):
    run = harmonic_trajectory(rows=6)
    awkward = np.array([0.1, 1 / 3, -0.0, 5e-324, 1.7976931348623157e308, np.nextafter(1.0, 2.0)])
    states = run.states.copy()
    states[:, 0] = awkward
    odd = dataclasses.replace(run, states=states)
    values = np.loadtxt(write_csv(odd, tmp_path / "odd.csv"), delimiter=",", skiprows=1)
    assert _same_bits(values[:, 1], awkward)


def test_csv_one_row_per_time(tmp_path, run):
    text = write_csv(run, tmp_path / "run.csv").read_text(encoding="utf-8")
    lines = text.splitlines()
    assert len(lines) == 1 + len(run.times)
    assert lines[1].split(",")[0] == "0"
    assert "\r" not in text


def test_parquet_round_trip_is_bit_identical(tmp_path, run):
    path = write_parquet(run, tmp_path / "run.parquet")
    table = pq.read_table(path)
    assert tuple(table.column_names) == run.names
    for name in run.names:
        column = table[name]
        assert str(column.type) == "double", name
        assert _same_bits(column.to_numpy(), run.column(name)), name


def test_parquet_metadata_records_the_run(tmp_path, run):
    metadata = pq.read_schema(write_parquet(run, tmp_path / "run.parquet")).metadata
    meta = {key.decode(): value.decode() for key, value in metadata.items()}
    assert meta["mechc.model"] == "oscillator"
    assert meta["mechc.outcome"] == "finished"
    assert meta["mechc.integrator"] == "rk4"
    assert meta["mechc.version"] == "0.1.0"
    assert json.loads(meta["mechc.parameters"]) == {"m": 2.0, "k": 8.0}
    assert json.loads(meta["mechc.units"]) == {"x": "m", "m": "kg", "k": "N/m"}
    summary = json.loads(meta["mechc.run"])
    assert summary["steps"] == run.steps and summary["outcome_message"] == run.message


def test_writers_replace_an_existing_file_and_leave_no_temporary(tmp_path, run):
    for writer, name in [(write_csv, "run.csv"), (write_parquet, "run.parquet")]:
        target = tmp_path / name
        target.write_bytes(b"stale")
        writer(run, target)
        assert target.read_bytes() != b"stale"
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


@pytest.mark.parametrize("writer", [write_csv, write_parquet])
def test_missing_directory_is_an_output_error(tmp_path, run, writer):
    target = tmp_path / "missing" / "run.out"
    with pytest.raises(OutputError, match="missing"):
        writer(run, target)
