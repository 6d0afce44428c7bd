"""Sweeps: pendulum-seconds per wall-second on 1 and 2 cores against MuJoCo's ``rollout``, Dask's overhead, memory.

    python benchmarks/sweep.py                       # everything (about 10 min on 2 idle cores)
    python benchmarks/sweep.py --runs 2000 --skip-memory --skip-dask

The double pendulum (models/double_pendulum.yaml), 10 s at RK4 1 ms (10,000 steps a run,
every step a row, as ``rollout`` returns every step's state), ``--runs`` runs (default
10,000) with theta1(0) drawn uniformly in [0.5, 2.0], through ``model.sweep`` with 1 and
2 threads, with one summary per run: ``max_abs(theta2)`` (the state only, as rollout
gives: the runs skip the observed quantities) and, as a second figure, ``drift(E)`` (the
energy, computed at every row). MuJoCo: the
same chain as two hinges with unit point-like masses (spheres of radius 1 cm) at 1 m,
RK4 at 1 ms, through ``mujoco.rollout.Rollout(nthread=1|2)`` in batches of
``--mujoco-batch`` runs (a rollout returns every step's state: 10,000 runs at once would
be 4 GB), ``--mujoco-runs`` runs (default 400; its rate does not depend on the count).

Dask: the same ``--runs`` on a 2-worker LocalCluster of processes (one thread each),
the cluster started and the model loaded on both workers before the clock starts,
against the local 2-thread run; the tables are compared column by column (all but
wall_time must be equal). Memory: a child process runs a summary-only sweep of
``--memory-runs`` runs (default 1,000,000; 0.01 s each, the size of a run does not
change what a sweep keeps) and reports its peak resident memory (``ru_maxrss``).

The machine is shared: each figure is the best of ``--repeat`` (default 2) and the CPU
time of the process is shown beside the wall time (a 2-thread run whose CPU time is far
below twice its wall time did not get two cores). Prints one JSON object on stdout.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
MODEL = ROOT / "models" / "double_pendulum.yaml"
DURATION = 10.0
STEP = 1e-3
MJCF = """<mujoco><option timestep="0.001" integrator="RK4"/><worldbody>
  <body><joint type="hinge" axis="0 1 0"/><geom type="sphere" pos="0 0 -1" size="0.01" mass="1"/>
    <body pos="0 0 -1"><joint type="hinge" axis="0 1 0"/><geom type="sphere" pos="0 0 -1" size="0.01" mass="1"/></body>
  </body></worldbody></mujoco>"""


def _timed(function):
    c0, t0 = os.times(), time.perf_counter()
    result = function()
    wall, c1 = time.perf_counter() - t0, os.times()
    return result, wall, (c1.user + c1.system) - (c0.user + c0.system)


def _best(function, repeat: int):
    runs = [_timed(function) for _ in range(repeat)]
    return min(runs, key=lambda r: r[1])


STATE_SUMMARY = [{"name": "theta2_max", "quantity": "theta2", "reduction": "max_abs"}]
ENERGY_SUMMARY = [{"name": "E_drift", "quantity": "E", "reduction": "drift"}]


def mechc_sweep(model, runs: int, threads: int, repeat: int, summaries=STATE_SUMMARY) -> dict:
    theta1 = np.random.default_rng(1).uniform(0.5, 2.0, runs)
    table, wall, cpu = _best(lambda: model.sweep(initial_state={"theta1": theta1}, summaries=summaries,
                                                 threads=threads, duration=DURATION, dt=STEP, integrator="rk4"), repeat)  # fmt: skip
    assert table.num_rows == runs and set(table.column("outcome").to_pylist()) == {"finished"}
    return {"threads": threads, "runs": runs, "wall_s": wall, "cpu_s": cpu,
            "pendulum_seconds_per_second": runs * DURATION / wall, "table": table}  # fmt: skip


def mujoco_rollout(runs: int, batch: int, threads: int, repeat: int) -> dict:
    import mujoco
    from mujoco import rollout

    model = mujoco.MjModel.from_xml_string(MJCF)
    data = [mujoco.MjData(model) for _ in range(threads)]
    size = mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    theta1 = np.random.default_rng(1).uniform(0.5, 2.0, runs)
    nstep = int(round(DURATION / STEP))

    def run_all():
        with rollout.Rollout(nthread=threads) as roller:
            for start in range(0, runs, batch):
                chunk = theta1[start:start + batch]
                initial = np.zeros((len(chunk), size))
                for k, value in enumerate(chunk):
                    d = data[0]
                    mujoco.mj_resetData(model, d)
                    d.qpos[:] = [value, 0.5]
                    mujoco.mj_getState(model, d, initial[k], mujoco.mjtState.mjSTATE_FULLPHYSICS)
                roller.rollout([model] * len(chunk), data, initial, nstep=nstep)

    _, wall, cpu = _best(run_all, repeat)
    return {"threads": threads, "runs": runs, "wall_s": wall, "cpu_s": cpu,
            "pendulum_seconds_per_second": runs * DURATION / wall}  # fmt: skip


def dask_sweep(model, runs: int, local_table) -> dict:
    from distributed import Client, LocalCluster

    from mechc.sweep.distributed import run_on_dask
    from mechc.sweep.plan import from_columns
    from mechc.sweep.summaries import from_items

    theta1 = np.random.default_rng(1).uniform(0.5, 2.0, runs)
    started = time.perf_counter()
    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cluster, \
            Client(cluster) as client:  # fmt: skip
        summaries = from_items(STATE_SUMMARY)
        options = {"duration": DURATION, "dt": STEP, "integrator": "rk4", "threads": 1}
        warm = from_columns({"theta1": theta1[:2]})
        run_on_dask(client, model, warm, summaries=summaries, options=options, chunk_runs=1)  # load on both workers
        ready = time.perf_counter() - started
        (table, _), wall, _ = _timed(lambda: run_on_dask(client, model, from_columns({"theta1": theta1}),
                                                    summaries=summaries, options=options))  # fmt: skip
    same = table.drop_columns(["wall_time"]).equals(local_table.drop_columns(["wall_time"]))
    return {"runs": runs, "wall_s": wall, "startup_s": ready, "identical_to_local": bool(same)}


MEMORY_CHILD = r"""
import json, resource, sys, time
import numpy as np
import mechc
model = mechc.compile_model(sys.argv[1])
runs = int(sys.argv[2])
started = time.perf_counter()
table = model.sweep(description={"seed": 3, "random": {"runs": runs, "theta1": {"uniform": [0.5, 2.0]}}},
                    summaries=[{"name": "E_drift", "quantity": "E", "reduction": "drift"}], duration=0.01, dt=0.001,
                    integrator="rk4")
print(json.dumps({"runs": table.num_rows, "wall_s": time.perf_counter() - started,
                  "peak_rss_bytes": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024}))
"""


def memory(runs: int) -> dict:
    done = subprocess.run([sys.executable, "-c", MEMORY_CHILD, str(MODEL), str(runs)], capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(ROOT)}, check=True)  # fmt: skip
    return json.loads(done.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=10_000)
    parser.add_argument("--mujoco-runs", type=int, default=400)
    parser.add_argument("--mujoco-batch", type=int, default=100)
    parser.add_argument("--memory-runs", type=int, default=1_000_000)
    parser.add_argument("--repeat", type=int, default=2)
    parser.add_argument("--skip-memory", action="store_true")
    parser.add_argument("--skip-dask", action="store_true")
    args = parser.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    import mechc

    model = mechc.compile_model(MODEL)
    model.simulate(duration=0.01, integrator="rk4")  # compile or load the kernels and the driver first
    figures: dict = {"cores": os.cpu_count(), "load_average": os.getloadavg()}
    for threads in (1, 2):
        print(f"mechc, {threads} thread(s)...", file=sys.stderr)
        figures[f"mechc_{threads}"] = mechc_sweep(model, args.runs, threads, args.repeat)
        energy = mechc_sweep(model, args.runs, threads, args.repeat, ENERGY_SUMMARY)
        energy.pop("table")
        figures[f"mechc_energy_summary_{threads}"] = energy
        print(f"mujoco rollout, {threads} thread(s)...", file=sys.stderr)
        figures[f"mujoco_{threads}"] = mujoco_rollout(args.mujoco_runs, args.mujoco_batch, threads, args.repeat)
    for threads in (1, 2):
        figures[f"ratio_{threads}_core"] = (figures[f"mechc_{threads}"]["pendulum_seconds_per_second"]
                                            / figures[f"mujoco_{threads}"]["pendulum_seconds_per_second"])  # fmt: skip
    figures["mechc_energy_summary_scaling_1_to_2"] = (figures["mechc_energy_summary_2"]["pendulum_seconds_per_second"]
                                                      / figures["mechc_energy_summary_1"]["pendulum_seconds_per_second"])  # fmt: skip
    figures["mechc_scaling_1_to_2"] = figures["mechc_2"]["pendulum_seconds_per_second"] / figures["mechc_1"]["pendulum_seconds_per_second"]
    figures["mujoco_scaling_1_to_2"] = figures["mujoco_2"]["pendulum_seconds_per_second"] / figures["mujoco_1"]["pendulum_seconds_per_second"]
    print(json.dumps({k: {n: v for n, v in f.items() if n != "table"} if isinstance(f, dict) else f
                      for k, f in figures.items()}), file=sys.stderr)  # fmt: skip  (kept if a later part fails)
    if not args.skip_dask:
        print("dask LocalCluster, 2 workers...", file=sys.stderr)
        try:
            figures["dask"] = dask_sweep(model, args.runs, figures["mechc_2"]["table"])
            figures["dask"]["overhead"] = figures["dask"]["wall_s"] / figures["mechc_2"]["wall_s"] - 1.0
        except Exception as error:  # e.g. mechc edited meanwhile: the workers' content hash differs (refused)
            figures["dask"] = {"error": str(error)}
    for threads in (1, 2):
        figures[f"mechc_{threads}"].pop("table")
    if not args.skip_memory:
        print(f"memory of a {args.memory_runs:,}-run summary-only sweep...", file=sys.stderr)
        figures["memory"] = memory(args.memory_runs)
    figures["own_peak_rss_bytes"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    print(json.dumps(figures, indent=2))


if __name__ == "__main__":
    main()
