"""``mechc sweep``: the table it writes, its located errors, trajectories, Ctrl-C and Dask."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from typer.testing import CliRunner

from mechc.cli import app

from .conftest import MODELS, ROOT, default_sigint

IGNORED_SIGNAL_BOUND = 30.0  # seconds after Ctrl-C; a sweep that ignored it would run for hours

SWEPT_PENDULUM = (MODELS / "pendulum.yaml").read_text(encoding="utf-8") + """\
sweep:
  seed: 5
  product:
    l: {linspace: [0.5, 2.0, 4]}
    random: {runs: 3, theta: {uniform: [0.1, 0.5]}}
  summaries:
    - {name: E_drift, quantity: E, reduction: drift}
    - {name: theta_max, quantity: theta, reduction: max}
"""


def _table(path):
    import pyarrow.parquet as pq

    return pq.read_table(path)


def test_the_models_sweep_writes_one_table_equal_to_the_apis(tmp_path, compiled_models):
    model_file = tmp_path / "swept.yaml"
    model_file.write_text(SWEPT_PENDULUM, encoding="utf-8")
    out = tmp_path / "rows.parquet"
    result = CliRunner().invoke(app, ["sweep", str(model_file), "--out", str(out), "--duration", "1", "-q"])
    assert result.exit_code == 0, result.output
    table = _table(out)
    assert table.num_rows == 12 and table.column_names[:3] == ["run", "l", "theta"]
    from mechc.pipeline import compile_model

    api = compile_model(model_file).sweep(duration=1.0)
    assert table.drop_columns(["wall_time"]).equals(api.drop_columns(["wall_time"]))
    assert table.schema.metadata[b"model"] == b"pendulum"
    first = compiled_models("pendulum").simulate(parameters={"l": 0.5}, initial_state={"theta": table.column("theta")[0].as_py()},
                                                 duration=1.0)  # fmt: skip
    assert table.column("theta_max")[0].as_py() == float(np.max(first.column("theta")))


def test_a_bad_sweep_file_is_a_located_error_and_nothing_runs(tmp_path):
    sweep_file = tmp_path / "bad_sweep.yaml"
    sweep_file.write_text("seed: 1\nproduct:\n  l: [1.0]\n  g: {normal: [9.81, 0.1]}\n", encoding="utf-8")
    out = tmp_path / "rows.parquet"
    result = CliRunner().invoke(app, ["sweep", str(MODELS / "pendulum.yaml"), str(sweep_file), "--out", str(out)])
    assert result.exit_code == 2
    assert f"{sweep_file}:4:6: error: `g` needs a list of values" in result.output
    assert "random draws go in a `random:`" in result.output and "Traceback" not in result.output
    assert not out.exists()


def test_grid_and_draw_options_and_the_trajectories_dataset(tmp_path, compiled_models):
    import pyarrow.dataset as ds

    out, folder = tmp_path / "rows.parquet", tmp_path / "runs"
    result = CliRunner().invoke(app, ["sweep", str(MODELS / "pendulum.yaml"), "--grid", "l=values:0.5,1.5",
                                      "--draw", "g=uniform:9.7,9.9", "--runs", "3", "--latin-hypercube", "--seed", "4",
                                      "--duration", "0.5", "--out", str(out), "--trajectories", str(folder), "-q"])  # fmt: skip
    assert result.exit_code == 0, result.output
    table = _table(out)
    assert table.num_rows == 6 and table.column("l").to_pylist() == [0.5] * 3 + [1.5] * 3
    runs = ds.dataset(folder, partitioning="hive").to_table().sort_by([("run", "ascending"), ("t", "ascending")])
    assert sorted(set(runs.column("run").to_pylist())) == list(range(6))
    k = 4
    alone = compiled_models("pendulum").simulate(parameters={"l": 1.5, "g": table.column("g")[k].as_py()}, duration=0.5)
    mine = runs.filter(runs.column("run").to_numpy() == k)
    np.testing.assert_array_equal(mine.column("theta").to_numpy(), alone.column("theta"))
    np.testing.assert_array_equal(mine.column("t").to_numpy(), alone.times)


def test_trajectories_beyond_their_max_size_are_refused_before_anything_runs(tmp_path):
    sweep_file = tmp_path / "big.yaml"
    sweep_file.write_text("product:\n  l: {linspace: [0.5, 2.0, 1000]}\ntrajectories: {max_size: 10MB}\n", encoding="utf-8")
    out = tmp_path / "rows.parquet"
    result = CliRunner().invoke(app, ["sweep", str(MODELS / "pendulum.yaml"), str(sweep_file), "--out", str(out),
                                      "--trajectories", str(tmp_path / "runs")])  # fmt: skip
    assert result.exit_code == 2
    assert "kept trajectories" in result.output and "more than max_size" in result.output
    assert not out.exists()


def test_out_rrd_writes_a_recording(tmp_path):
    rrd = tmp_path / "sweep.rrd"
    result = CliRunner().invoke(app, ["sweep", str(MODELS / "pendulum.yaml"), "--grid", "l=linspace:0.5,2,5",
                                      "--duration", "0.5", "--summary", "E_max=max:E", "--out",
                                      str(tmp_path / "rows.parquet"), "--out-rrd", str(rrd), "-q"])  # fmt: skip
    assert result.exit_code == 0, result.output
    assert rrd.stat().st_size > 1000 and rrd.read_bytes()[:4] == b"RRF2"


def test_ctrl_c_writes_every_finished_row_and_exits_130(tmp_path):
    out = tmp_path / "rows.parquet"
    command = [sys.executable, "-m", "mechc", "sweep", str(MODELS / "pendulum.yaml"), "--grid",
               "l=linspace:0.5,2.0,100000", "--integrator", "rk4", "--step", "1e-4", "--dt", "0.01", "--duration", "20",
               "--threads", "2", "--out", str(out)]  # fmt: skip
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=tmp_path,
                               env={**os.environ, "PYTHONPATH": str(ROOT)}, preexec_fn=default_sigint)  # fmt: skip
    started = time.monotonic()
    for line in process.stdout:
        if "✓ compile" in line:
            break
        if time.monotonic() - started > 600:
            process.kill()
            pytest.fail("the sweep never started")
    time.sleep(2.0)
    process.send_signal(signal.SIGINT)
    try:
        output, _ = process.communicate(timeout=IGNORED_SIGNAL_BOUND)
    except subprocess.TimeoutExpired:
        process.kill()
        pytest.fail("the sweep ignored Ctrl-C")
    assert process.returncode == 130, output
    assert "Traceback" not in output and "(interrupted)" in output
    table = _table(out)
    assert 0 < table.num_rows < 100000
    assert set(table.column("outcome").to_pylist()) == {"finished"}
    assert table.column("steps").to_pylist() == [200000] * table.num_rows
    runs = table.column("run").to_pylist()
    assert runs == sorted(set(runs))
    assert not [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_a_dask_cluster_of_two_processes_gives_the_local_table(compiled_models):
    pytest.importorskip("distributed")
    from distributed import Client, LocalCluster

    from mechc.sweep.distributed import run_on_dask
    from mechc.sweep.plan import plan_sweep
    from mechc.sweep.summaries import from_items

    model = compiled_models("double_pendulum")
    plan = plan_sweep({"seed": 9, "latin_hypercube": {"runs": 40, "l2": {"uniform": [0.5, 2.0]},
                                                      "theta1": {"normal": [1.0, 0.2]}}})  # fmt: skip
    summaries = from_items([{"name": "E_drift", "quantity": "E", "reduction": "drift"},
                            {"name": "theta2_end", "quantity": "theta2", "reduction": "final"}])  # fmt: skip
    options = {"duration": 1.0, "integrator": "rk4"}
    local = model.sweep(description={"seed": 9, "latin_hypercube": {"runs": 40, "l2": {"uniform": [0.5, 2.0]},
                                                                    "theta1": {"normal": [1.0, 0.2]}}},
                        summaries=[{"name": "E_drift", "quantity": "E", "reduction": "drift"},
                                   {"name": "theta2_end", "quantity": "theta2", "reduction": "final"}], **options)  # fmt: skip
    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cluster, \
            Client(cluster) as client:  # fmt: skip
        remote, interrupted = run_on_dask(client, model, plan, summaries=summaries, options=options, chunk_runs=7)
        assert not interrupted
        workers = client.run(os.getpid)
    assert len(set(workers.values())) == 2 and os.getpid() not in workers.values()
    assert remote.drop_columns(["wall_time"]).equals(local.drop_columns(["wall_time"]))


def test_dask_keeps_the_trajectories_and_the_recording_of_a_local_sweep(tmp_path):
    """--trajectories and --out-rrd with --dask local: the runs come back from the workers with their chunk and the
    client writes the dataset and the recording; the kept runs are the local sweep's, number for number."""
    pytest.importorskip("distributed")
    import pyarrow.dataset as ds

    def sweep(name, *extra):
        out, folder, rrd = tmp_path / f"{name}.parquet", tmp_path / f"{name}_runs", tmp_path / f"{name}.rrd"
        result = CliRunner().invoke(app, ["sweep", str(MODELS / "pendulum.yaml"), "--grid", "l=linspace:0.5,2,6",
                                          "--draw", "theta=uniform:0.1,0.5", "--runs", "2", "--seed", "3",
                                          "--duration", "0.5", "--out", str(out), "--trajectories", str(folder),
                                          "--out-rrd", str(rrd), "--rrd-runs", "1,4,11", "-q", *extra])  # fmt: skip
        assert result.exit_code == 0, result.output
        runs = ds.dataset(folder, partitioning="hive").to_table().sort_by([("run", "ascending"), ("t", "ascending")])
        assert rrd.stat().st_size > 0
        return _table(out), runs

    local_table, local_runs = sweep("local")
    dask_table, dask_runs = sweep("dask", "--dask", "local")
    assert dask_table.num_rows == 12 and sorted(set(dask_runs.column("run").to_pylist())) == list(range(12))
    assert dask_table.drop_columns(["wall_time"]).equals(local_table.drop_columns(["wall_time"]))
    assert dask_runs.equals(local_runs)
    assert not [p for p in tmp_path.rglob("*") if p.name.endswith(".tmp")]


def test_bad_options_are_refused_with_exit_2_before_anything_runs(tmp_path):
    out = tmp_path / "rows.parquet"
    for options, message in ((["--grid", "l=linspace:0.5,2"], "`linspace` takes [start, stop, n]"),
                             (["--grid", "lenght=values:1,2"], "`lenght` is not a parameter"),
                             (["--draw", "g=normal:9.81,0.1"], "--draw needs --runs"),
                             (["--draw", "g=normal:9.81,-0.1", "--runs", "3"], "needs a positive std"),
                             (["--grid", "l=values:1", "--seed", "-1"], "--seed must be a whole number >= 0"),
                             (["--grid", "l=values:1", "--summary", "s=maxx:theta"], "unknown reduction `maxx`")):  # fmt: skip
        result = CliRunner().invoke(app, ["sweep", str(MODELS / "pendulum.yaml"), *options, "--out", str(out)])
        assert result.exit_code == 2, (options, result.output)
        assert message in result.output and "Traceback" not in result.output, (options, result.output)
        assert not out.exists()
