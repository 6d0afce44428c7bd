"""Where the wall time of ``mechc check models/ -j N`` goes: a timeline per worker process.

    python benchmarks/check_timeline.py              # -j 2 on a new, empty cache (cold)
    python benchmarks/check_timeline.py -j 1 --cache DIR   # on DIR (warm when filled)
    python benchmarks/check_timeline.py --json timeline.json

Runs the real ``mechc check`` in a fresh interpreter with timers wrapped around its pieces
(nothing in mechc changes; the wrappers are installed in the parent before the fork, the
deeper ones in each process on its first model, after timing the imports that model pays):
per process its start, and per model the imports (first model of a process), derivation
and code generation (``compile_model``), each kernel compile, its driver's compile or load
with the wait on the driver lock, the rest of the run, and the checks; then the idle time
between models and at the end. Every piece in wall and CPU seconds (the machine is shared:
CPU seconds hold under load, wall seconds show the waits).
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
_OUT = os.environ.get("MECHC_TIMELINE_OUT", "")
_ACTIVE: list[dict] = []  # the model under way in this process (its pieces go there)


def _event(**fields) -> None:
    with open(_OUT, "a", encoding="utf-8") as out:  # one short line per write: appends do not interleave
        out.write(json.dumps({"pid": os.getpid(), **fields}) + "\n")


def _piece(kind: str, started: float, cpu: float, **extra) -> None:
    if _ACTIVE:
        _ACTIVE[-1]["pieces"].append({"kind": kind, "wall": time.perf_counter() - started,
                                      "cpu": time.process_time() - cpu, **extra})  # fmt: skip


def _timed(kind: str, function, skip=None):
    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        if skip is not None and skip(*args, **kwargs):
            return function(*args, **kwargs)
        started, cpu = time.perf_counter(), time.process_time()
        try:
            return function(*args, **kwargs)
        finally:
            _piece(kind, started, cpu, what=str(args[1]) if kind == "kernel" else "")

    return wrapper


_deep_installed = [False]


def _install_deep() -> None:
    """The wrappers inside the model pipeline (imported by now in this process)."""
    from mechc import pipeline
    from mechc.codegen.native import ModelKernels
    from mechc.regression import runner
    from mechc.simulate import driver_module

    pipeline.compile_model = _timed("compile_model", pipeline.compile_model)
    runner._simulate = _timed("simulate", runner._simulate)
    ModelKernels.machine = _timed("kernel", ModelKernels.machine, skip=lambda self, name: self.is_cached(name))
    original_entry, original_lock = driver_module.entry_point, driver_module._compile_lock
    from mechc.simulate import native_driver

    def entry_point(name):
        if name in driver_module._ENTRIES:
            return original_entry(name)
        started, cpu = time.perf_counter(), time.process_time()
        how = ["load" if native_driver.is_cached(name) else "compile"]

        @contextlib.contextmanager
        def lock(driver):
            waited = time.perf_counter()
            with original_lock(driver):
                _piece("lock_wait", waited, time.process_time())
                yield

        driver_module._compile_lock = lock
        try:
            return original_entry(name)
        finally:
            driver_module._compile_lock = original_lock
            _piece("driver", started, cpu, what=f"{name} {how[0]}")

    driver_module.entry_point = entry_point
    _deep_installed[0] = True


def _install(launched: float) -> None:
    from mechc.regression import runner

    original = runner.check_model
    first = [True]

    def check_model(path, options=runner.RunOptions()):
        record = {"event": "model", "path": Path(path).name, "start": time.perf_counter(), "pieces": []}
        cpu = time.process_time()
        _ACTIVE.append(record)
        try:
            if first[0]:
                first[0] = False
                started, cpu0 = time.perf_counter(), time.process_time()
                import importlib

                for name in runner.WARM_IMPORTS:  # what a worker imports at its start (not numba)
                    importlib.import_module(name)
                _piece("imports", started, cpu0)
                if not _deep_installed[0]:
                    _install_deep()
            return original(path, options)
        finally:
            _ACTIVE.pop()
            record.update(end=time.perf_counter(), cpu=time.process_time() - cpu, process_cpu=time.process_time())
            _event(**record)

    runner.check_model = check_model
    from mechc.cli import check as cli_check

    original_start = cli_check._worker_start

    def worker_start(*arguments):
        first[0] = True  # a forked worker pays its own imports
        _event(event="worker_start", at=time.perf_counter())
        original_start(*arguments)

    cli_check._worker_start = worker_start
    _event(event="parent_start", at=launched, imported=time.perf_counter())


def run_here(arguments: list[str]) -> None:
    launched = float(os.environ["MECHC_TIMELINE_LAUNCHED"])
    _install(launched)
    from mechc.cli import main

    import atexit

    atexit.register(lambda: _event(event="parent_end", at=time.perf_counter(), cpu=time.process_time()))
    sys.argv = ["mechc", "check", *arguments]
    main()  # runs the exit handlers, then ends the process


def collect(path: Path) -> dict:
    """Per process: its models with their pieces (exclusive wall/CPU), and idle time."""
    events = [json.loads(line) for line in path.read_text().splitlines()]
    parent = next(e for e in events if e["event"] == "parent_start")
    launched, end = parent["at"], next(e["at"] for e in events if e["event"] == "parent_end")
    processes: dict[int, dict] = {}
    for e in events:
        p = processes.setdefault(e["pid"], {"models": [], "start": launched, "cpu": 0.0})
        if e["event"] == "worker_start":
            p["start"] = e["at"]
        elif e["event"] == "model":
            p["models"].append(e)
            p["cpu"] = max(p["cpu"], e["process_cpu"])
    table = {}
    for pid, p in processes.items():
        if not p["models"]:
            continue
        models = sorted(p["models"], key=lambda m: m["start"])
        sums: dict[str, list[float]] = {}

        def add(kind, wall, cpu):
            s = sums.setdefault(kind, [0.0, 0.0])
            s[0] += wall
            s[1] += cpu

        for m in models:
            pieces = m["pieces"]
            wall = {k: sum(x["wall"] for x in pieces if x["kind"] == k) for k in
                    ("imports", "compile_model", "simulate", "kernel", "driver", "lock_wait")}  # fmt: skip
            cpu = {k: sum(x["cpu"] for x in pieces if x["kind"] == k) for k in wall}
            for x in pieces:
                if x["kind"] == "driver":
                    kind = "driver " + x["what"].split()[-1]
                    add(kind, x["wall"] - wall["lock_wait"], x["cpu"] - cpu["lock_wait"])
            add("imports", wall["imports"], cpu["imports"])
            add("derive+codegen", wall["compile_model"], cpu["compile_model"])
            add("kernels", wall["kernel"], cpu["kernel"])
            add("lock wait", wall["lock_wait"], cpu["lock_wait"])
            add("run", wall["simulate"] - wall["kernel"] - wall["driver"], cpu["simulate"] - cpu["kernel"] - cpu["driver"])
            rest = m["end"] - m["start"] - wall["imports"] - wall["compile_model"] - wall["simulate"]
            add("checks", rest, m["cpu"] - cpu["imports"] - cpu["compile_model"] - cpu["simulate"])
        busy = sum(m["end"] - m["start"] for m in models)
        sums["start (to first model)"] = [models[0]["start"] - p["start"], float("nan")]
        sums["idle between"] = [models[-1]["end"] - models[0]["start"] - busy, float("nan")]
        sums["idle at end"] = [end - models[-1]["end"], float("nan")]
        table[str(pid)] = {"models": [(m["path"], round(m["start"] - launched, 2), round(m["end"] - launched, 2),
                                       [(x["kind"], x.get("what", ""), round(x["wall"], 2)) for x in m["pieces"]])
                                      for m in models],  # fmt: skip
                           "sums": sums, "cpu": p["cpu"]}
    # A forked worker's CPU clock starts at the fork; the parent's at its launch.
    cpu_path = max(p["cpu"] + (p["start"] - launched) for p in processes.values() if p["models"])
    return {"wall": end - launched, "cpu_path": cpu_path, "processes": table}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-j", type=int, default=2)
    parser.add_argument("--cache", help="MECHC_CACHE_DIR to use (default: a new, empty one)")
    parser.add_argument("--json", type=Path)
    parser.add_argument("--here", nargs=argparse.REMAINDER, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.here is not None:
        run_here(args.here)
        return
    with tempfile.TemporaryDirectory() as scratch:
        out = Path(scratch) / "timeline.jsonl"
        environment = {**os.environ, "MECHC_CACHE_DIR": args.cache or str(Path(scratch) / "cache"),
                       "PYTHONPATH": str(ROOT), "MECHC_TIMELINE_OUT": str(out),
                       "MECHC_TIMELINE_LAUNCHED": repr(time.perf_counter())}  # fmt: skip
        done = subprocess.run([sys.executable, __file__, "--here", "-j", str(args.j), "models/"], cwd=ROOT,
                              env=environment, capture_output=True, text=True)  # fmt: skip
        if done.returncode != 0:
            raise SystemExit(f"mechc check failed ({done.returncode}):\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}")
        figures = collect(out)
    print(f"-j {args.j}: wall {figures['wall']:.1f} s (from the interpreter's launch)")
    kinds = sorted({k for p in figures["processes"].values() for k in p["sums"]})
    pids = list(figures["processes"])
    print(f"{'wall s (cpu s)':24s}" + "".join(f"{'process ' + pid:>22s}" for pid in pids))
    for kind in kinds:
        cells = []
        for pid in pids:
            wall, cpu = figures["processes"][pid]["sums"].get(kind, [0.0, 0.0])
            cells.append(f"{wall:8.2f}" + (f" ({cpu:6.2f})" if cpu == cpu else " " * 9))
        print(f"{kind:24s}" + "".join(f"{c:>22s}" for c in cells))
    print(f"{'process CPU':24s}" + "".join(f"{figures['processes'][pid]['cpu']:>22.2f}" for pid in pids))
    print(f"CPU critical path {figures['cpu_path']:.1f} s (until the fork, then the busiest process's CPU s: "
          "the wall time on free cores)")
    for pid in pids:
        print(f"process {pid}:")
        for name, start, end, pieces in figures["processes"][pid]["models"]:
            shown = ", ".join(f"{k}{' ' + w if w else ''} {s}" for k, w, s in pieces if s >= 0.05 and k != "simulate")
            print(f"  {start:6.2f}-{end:6.2f} {name:38s} {shown}")
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n")


if __name__ == "__main__":
    main()
