"""The CPU pieces of a cold ``mechc check models/`` and the -j 2 schedules they give.

    python benchmarks/check_schedule.py            # measures on a new, empty cache (1-2 minutes)
    python benchmarks/check_schedule.py --json pieces.json

Measured one after the other in one process, so the figures hold on a loaded machine too
(CPU seconds): the process start (imports), each integrator driver's compile (with the
cheapest model of that integrator), then each shipped model's whole ``check_model`` with the
drivers compiled; and, in a second new process on a second empty cache, the last of those
drivers compiled first: the difference is what the first driver compile of every process
pays on top (numba's set-up, and the code numba generates once per process, such as the
shape-mismatch error of an array slice assignment). From them, the wall time of ``-j 1`` (their sum), of the former ``-j 2``
(the parent ran the first model of each integrator before forking, then the workers took the
rest in file order) and of today's ``-j 2`` (``mechc.regression.schedule``: both workers from
the start, each paying the start and numba's set-up, drivers first, then longest first, a
model whose driver is being compiled waiting for it). Goal (issue 11): -j 2 >= 1.7x -j 1.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def measure() -> dict:
    """In this process, on the cache of $MECHC_CACHE_DIR (new and empty)."""
    started = time.process_time()
    import numba  # noqa: F401

    import mechc.pipeline  # noqa: F401  (the imports of a worker's start)
    import mechc.simulate.prepare  # noqa: F401
    from mechc.regression.discover import discover
    from mechc.regression.runner import RunOptions, check_model
    from mechc.regression.schedule import jobs

    pieces: dict = {"start": time.process_time() - started, "drivers": {}, "models": {}}
    files = discover([ROOT / "models"])
    found = jobs(files)
    for integrator in sorted({j.integrator for j in found if j.integrator}):
        pieces["drivers"][integrator] = _driver_compile(files, found, integrator)
    for path in files:
        before = time.process_time()
        report = check_model(path, RunOptions())
        assert report.error is None, report.error
        pieces["models"][path.name] = time.process_time() - before
    return pieces


def _driver_compile(files, found, integrator: str) -> float:
    """CPU s of compiling ``integrator``'s driver with the cheapest model of it (its kernels left out)."""
    from mechc.pipeline import compile_model
    from mechc.simulate.integrators import integrator_from_settings
    from mechc.simulate.prepare import prepare

    cheapest = min((j for j in found if j.integrator == integrator), key=lambda j: j.cost)
    compiled = compile_model(files[cheapest.index])
    before = time.process_time()
    done = prepare(compiled, integrator_from_settings(compiled.settings, integrator))
    kernels = sum(p.seconds for p in done if p.per_model)  # wall, but nothing else runs here
    return time.process_time() - before - kernels


def measure_first(integrator: str) -> float:
    """In a new process on a new, empty cache: CPU s of ``integrator``'s driver compiled first."""
    from mechc.regression.discover import discover
    from mechc.regression.schedule import jobs

    files = discover([ROOT / "models"])
    return _driver_compile(files, jobs(files), integrator)


def schedules(pieces: dict) -> dict:
    from mechc.regression.discover import discover
    from mechc.regression.schedule import Dispatcher, jobs

    files = discover([ROOT / "models"])
    found = jobs(files)
    model = {j.index: pieces["models"][files[j.index].name] for j in found}
    driver = dict(pieces["drivers"])
    first = next(iter(driver))  # the first one measured paid the per-process warm-up
    warmup = pieces.get("warmup", 0.0)
    driver[first] = max(0.0, driver[first] - warmup)
    start = pieces["start"] + warmup  # every process compiles a driver, so pays it once
    j1 = start + sum(driver.values()) + sum(model.values())
    firsts = sorted({j.integrator: j.index for j in reversed(found)}.values())
    free = [start + sum(model[k] + driver[found[k].integrator] for k in firsts)] * 2
    for k in (j.index for j in found if j.index not in firsts):
        w = min(range(2), key=lambda i: free[i])
        free[w] += model[k]
    old = max(free)
    dispatcher, ready_at, running = Dispatcher(found), {}, []

    def begin(job, at: float):
        if job.integrator not in ready_at:  # this one compiles the driver
            ready_at[job.integrator] = at + model[job.index] + driver[job.integrator]
            return ready_at[job.integrator], job
        return max(at + model[job.index], ready_at[job.integrator]), job  # its kernels, then it waits

    running = [begin(dispatcher.next(), start) for _ in range(2)]
    new = 0.0
    while running:
        running.sort(key=lambda r: r[0])
        new, job = running.pop(0)
        dispatcher.finished(job, True)
        if dispatcher:
            running.append(begin(dispatcher.next(), new))
    bound = start + (sum(driver.values()) + sum(model.values())) / 2  # both workers busy to the end
    return {"j1": j1, "old_j2": old, "new_j2": new, "old_speedup": j1 / old, "new_speedup": j1 / new,
            "bound_j2": bound, "bound_speedup": j1 / bound}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", type=Path)
    parser.add_argument("--pieces", type=Path, help="use these measured pieces (a --json file) instead")
    parser.add_argument("--measure-here", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--measure-first", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.measure_here:
        print(json.dumps(measure()))
        return
    if args.measure_first:
        print(json.dumps(measure_first(args.measure_first)))
        return
    if args.pieces:
        pieces = json.loads(args.pieces.read_text())["pieces"]
    else:
        pieces = json.loads(_in_new_process("--measure-here"))
        last = list(pieces["drivers"])[-1]
        pieces["warmup"] = max(0.0, json.loads(_in_new_process("--measure-first", last)) - pieces["drivers"][last])
    figures = schedules(pieces)
    print(f"CPU s: start {pieces['start']:.2f}, first driver of a process +{pieces['warmup']:.2f}, drivers " + ", ".join(f"{k} {v:.2f}" for k, v in pieces["drivers"].items())
          + f" (sum {sum(pieces['drivers'].values()):.1f}), models {sum(pieces['models'].values()):.1f}")
    print(f"-j 1 {figures['j1']:.1f} s; former -j 2 {figures['old_j2']:.1f} s ({figures['old_speedup']:.2f}x); "
          f"-j 2 {figures['new_j2']:.1f} s ({figures['new_speedup']:.2f}x); both workers busy to the end "
          f"{figures['bound_j2']:.1f} s ({figures['bound_speedup']:.2f}x)")
    if args.json:
        args.json.write_text(json.dumps({"pieces": pieces, **figures}, indent=2) + "\n")


def _in_new_process(*arguments: str) -> str:
    """The last line this script prints with ``arguments``, run in a new process on a new, empty cache."""
    with tempfile.TemporaryDirectory() as cache:
        environment = {**os.environ, "MECHC_CACHE_DIR": cache, "PYTHONPATH": str(ROOT)}
        done = subprocess.run([sys.executable, __file__, *arguments], env=environment, cwd=ROOT,
                              capture_output=True, text=True, check=True)  # fmt: skip
        return done.stdout.splitlines()[-1]


if __name__ == "__main__":
    main()
