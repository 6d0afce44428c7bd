"""Ctrl-C during a long run: every loop stops within a step, keeps its rows, and the CLI exits 130.

Each test runs mechc in a subprocess and sends it SIGINT, so that the signal reaches a
real main thread (never the test runner's). A run here would take hours if the signal
were ignored until the loop ends (the behaviour before the fix); the bound on the wait
only tells a stopped run from one that ignores the signal.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from .conftest import MODELS, ROOT, default_sigint

IGNORED_SIGNAL_BOUND = 30.0  # seconds after the signal; an ignored one would take hours
ENERGY_RTOL = 1e-6  # every loop here keeps H of the pendulum far better than this at steps of 1e-5 s

INTERRUPTED_RUNS = r"""
import json, os, signal, sys, threading, time
import numpy as np
import mechc
from mechc.simulate import RK4, Dopri5, ImplicitMidpoint, StormerVerlet, DiscreteGradient

model = mechc.compile_model(sys.argv[1])
integrators = {"rk4": RK4(step=1e-5), "dopri5": Dopri5(max_step=1e-5), "implicit_midpoint": ImplicitMidpoint(step=1e-5),
               "stormer_verlet": StormerVerlet(step=1e-5), "discrete_gradient": DiscreteGradient(step=1e-5)}
report = {}
for name, integrator in integrators.items():
    model.simulate(integrator=integrator, duration=1e-3, dt=1e-3)  # compile first: only the run is interrupted
    sent = []
    def interrupt():
        time.sleep(1.0)
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)
    threading.Thread(target=interrupt).start()
    run = model.simulate(integrator=integrator, duration=1e5, dt=0.1, max_steps=10**15)
    H = run.column("H")
    report[name] = {"outcome": run.outcome.name, "rows": len(run.times), "increasing": bool(np.all(np.diff(run.times) > 0)),
                    "t_last": float(run.times[-1]), "outcome_time": run.outcome_time,
                    "energy_error": float(np.max(np.abs(H - H[0])) / abs(H[0])),
                    "waited": time.perf_counter() - sent[0]}
print(json.dumps(report))
"""


def _environment() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(ROOT)}


def test_every_loop_stops_at_ctrl_c_and_the_api_returns_the_rows_so_far():
    done = subprocess.run([sys.executable, "-c", INTERRUPTED_RUNS, str(MODELS / "pendulum_hamiltonian.yaml")],
                          capture_output=True, text=True, env=_environment(), timeout=900,
                          preexec_fn=default_sigint)  # fmt: skip
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout.strip().splitlines()[-1])
    assert set(report) == {"rk4", "dopri5", "implicit_midpoint", "stormer_verlet", "discrete_gradient"}
    for name, run in report.items():
        assert run["outcome"] == "interrupted", (name, run)
        assert run["waited"] < IGNORED_SIGNAL_BOUND, (name, run)
        assert run["rows"] > 2 and run["increasing"], (name, run)
        assert run["t_last"] == run["outcome_time"] > 0.0, (name, run)
        assert run["energy_error"] < ENERGY_RTOL, (name, run)


def _wait_for_line(process: subprocess.Popen, text: str, limit: float) -> None:
    started = time.monotonic()
    for line in process.stdout:
        if text in line:
            return
        if time.monotonic() - started > limit:
            break
    process.kill()
    pytest.fail(f"`{text}` never appeared on the output")


def test_cli_ctrl_c_writes_the_rows_computed_and_exits_130(tmp_path):
    csv = tmp_path / "interrupted.csv"
    command = [sys.executable, "-m", "mechc", "simulate", str(MODELS / "pendulum.yaml"), "--integrator", "rk4",
               "--step", "1e-6", "--duration", "1e4", "--dt", "0.1", "--max-steps", str(10**15), "--no-rrd", "--csv", str(csv)]  # fmt: skip
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               env=_environment(), cwd=tmp_path, preexec_fn=default_sigint)  # fmt: skip
    _wait_for_line(process, "✓ compile", limit=600)
    time.sleep(1.0)
    process.send_signal(signal.SIGINT)
    sent = time.monotonic()
    try:
        output, _ = process.communicate(timeout=IGNORED_SIGNAL_BOUND)
    except subprocess.TimeoutExpired:
        process.kill()
        pytest.fail("the run ignored Ctrl-C")
    assert time.monotonic() - sent < IGNORED_SIGNAL_BOUND
    assert process.returncode == 130, output
    assert "Interrupted (Ctrl-C or SIGTERM)" in output and "Traceback" not in output
    table = np.genfromtxt(csv, delimiter=",", names=True)
    assert len(table) > 2 and np.all(np.diff(table["t"]) > 0)
    np.testing.assert_allclose(table["t"][:-1], 0.1 * np.arange(len(table) - 1), atol=1e-9)
    np.testing.assert_allclose(table["E"], table["E"][0], rtol=1e-9)  # RK4 at 1 µs conserves E to round-off
    assert not [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_check_stops_at_ctrl_c_and_exits_130(tmp_path):
    long_run = tmp_path / "long_pendulum.yaml"
    long_run.write_text((MODELS / "pendulum.yaml").read_text().replace("  duration: 10.0\n", "  duration: 1.0e5\n")
                        .replace("  dt: 0.01\n", "  dt: 1.0\n  max_steps: 1000000000000000\n")
                        .replace("  rtol: 1.0e-10\n", "  rtol: 1.0e-13\n  max_step: 1.0e-6\n"))  # fmt: skip
    process = subprocess.Popen([sys.executable, "-m", "mechc", "check", str(long_run), str(MODELS / "pendulum.yaml")],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=_environment(),
                               preexec_fn=default_sigint)  # fmt: skip
    time.sleep(10.0)  # compiled (cached) and running; an earlier signal also ends in 130
    process.send_signal(signal.SIGINT)
    try:
        output, _ = process.communicate(timeout=IGNORED_SIGNAL_BOUND)
    except subprocess.TimeoutExpired:
        process.kill()
        pytest.fail("check ignored Ctrl-C")
    assert process.returncode == 130, output
    assert "interrupted" in output.lower() and "the remaining models were not checked" in output
    assert "Traceback" not in output


def _children(pid: int) -> list[int]:
    """The processes whose parent is ``pid`` (from /proc)."""
    found = []
    for stat in os.listdir("/proc"):
        if stat.isdigit():
            try:
                fields = open(f"/proc/{stat}/stat").read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(stat))
    return found


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the workers end with their parent on Linux")
def test_check_workers_end_when_the_parent_is_killed(tmp_path):
    """``mechc check -j 2`` killed outright (SIGKILL: no clean-up of its own) leaves no worker running its model."""
    long_run = tmp_path / "long_pendulum.yaml"
    long_run.write_text((MODELS / "pendulum.yaml").read_text().replace("  duration: 10.0\n", "  duration: 1.0e5\n")
                        .replace("  dt: 0.01\n", "  dt: 1.0\n  max_steps: 1000000000000000\n")
                        .replace("  rtol: 1.0e-10\n", "  rtol: 1.0e-13\n  max_step: 1.0e-6\n"))  # fmt: skip
    command = [sys.executable, "-m", "mechc", "check", "-j", "2", str(long_run), str(MODELS / "pendulum.yaml")]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=_environment())
    time.sleep(10.0)  # the workers are running the models
    workers = _children(process.pid)
    assert len(workers) == 2, workers
    process.kill()
    process.wait()
    deadline = time.monotonic() + IGNORED_SIGNAL_BOUND
    while time.monotonic() < deadline and any(os.path.exists(f"/proc/{w}") for w in workers):
        time.sleep(0.2)
    left = [w for w in workers if os.path.exists(f"/proc/{w}")]
    for worker in left:
        os.kill(worker, signal.SIGKILL)
    assert not left, "a worker outlived its killed parent"
