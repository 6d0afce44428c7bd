"""``mechc check models/`` on every shipped model: warm and cold cache, -j 1 against -j 2.

    python benchmarks/check_models.py               # warm -j 1, warm -j 2 (best of 3 each), cold -j 2
    python benchmarks/check_models.py --cold-j1     # also cold -j 1 (a few minutes more)
    python benchmarks/check_models.py --cold-pairs 7   # also 7 cold -j 1 / -j 2 pairs, alternated
    python benchmarks/check_models.py --json out.json

Each figure is the wall time of the whole ``mechc check`` process. **Warm** runs on a cache
filled by a previous run (the first, not timed); **cold** on a new, empty ``MECHC_CACHE_DIR``
(every model derived, generated and compiled by numba, each integrator's driver once).
The per-model split (compile = load to kernels ready, simulate = the run, total = the
model in its worker) comes from ``--json``. Goal (issue 11): warm <= 15 s for all models,
and -j 2 at least 1.7x faster than -j 1, on this 2-core machine.

**The bound on a warm -j 2.** Every process that checks a model must first start an
interpreter and import the libraries a check needs (numpy, llvmlite, pyarrow, PyYAML): the
*floor*, measured here as the least of 5 wall times of a process that does only that. With
W the model work of a warm run (the sum of the per-model CPU seconds of ``-j 2``, whose
workers import before their first model; two processes loading the same modules make it no
smaller than ``-j 1``'s; CPU seconds, which waiting for a busy core does not inflate), no process-parallel checker, even one whose own start cost nothing, can beat ``(floor + W) / (floor + W / 2)``
on 2 cores (Amdahl); the table prints it beside the measured figure and mechc's own start
(``-j 1`` wall time minus W). The processes run with bytecode files written and read, as
an installed mechc does (pip compiles them at install; ``PYTHONDONTWRITEBYTECODE`` is
dropped from their environment).
"""


from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FLOOR_IMPORTS = "import numpy, llvmlite.binding, pyarrow.parquet, yaml"


def _run(jobs: int, cache: str, report: Path) -> float:
    environment = {**_environment(), "MECHC_CACHE_DIR": cache, "PYTHONPATH": str(ROOT)}
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "mechc", "check", "-j", str(jobs), "models/", "--json", str(report)],
                          cwd=ROOT, env=environment, capture_output=True, text=True)  # fmt: skip
    seconds = time.perf_counter() - started
    if done.returncode != 0:
        raise SystemExit(f"mechc check failed ({done.returncode}):\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}")
    return seconds


def _environment() -> dict:
    return {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _floor() -> float:
    """Least of 5 wall times of a process that only imports what every model's check needs."""
    times = []
    for _ in range(5):
        started = time.perf_counter()
        subprocess.run([sys.executable, "-c", FLOOR_IMPORTS], check=True, env=_environment())
        times.append(time.perf_counter() - started)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--cold-j1", action="store_true")
    parser.add_argument("--cold-pairs", type=int, default=0,
                        help="alternate N cold -j 1 and -j 2 runs, each on a new empty cache, and print every ratio")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    figures: dict = {}
    with tempfile.TemporaryDirectory() as scratch:
        report = Path(scratch) / "report.json"
        cold = Path(scratch) / "cold"
        figures["cold_j2"] = _run(2, str(cold), report)
        figures["per_model_cold"] = _split(report)
        if args.cold_j1:
            figures["cold_j1"] = _run(1, str(Path(scratch) / "cold1"), report)
        pairs = [(_run(1, str(Path(scratch) / f"pair{k}-1"), report), _run(2, str(Path(scratch) / f"pair{k}-2"), report))
                 for k in range(args.cold_pairs)]  # fmt: skip
        figures["cold_pairs"] = pairs
        for jobs in (1, 2):
            runs = [_run(jobs, str(cold), report) for _ in range(args.repeat)]
            figures[f"warm_j{jobs}"] = {"least": min(runs), "median": statistics.median(runs), "runs": runs}
            figures[f"per_model_warm_j{jobs}"] = _split(report)
    figures["floor"] = _floor()
    work = sum(m["cpu"] for m in figures["per_model_warm_j2"].values())  # imports done before the first model
    one, two = figures["warm_j1"]["least"], figures["warm_j2"]["least"]
    figures["speedup_warm"] = one / two
    figures["work"] = work
    figures["bound_warm"] = (figures["floor"] + work) / (figures["floor"] + work / 2)
    print(f"cold -j 2: {figures['cold_j2']:.1f} s" + (f", cold -j 1: {figures['cold_j1']:.1f} s, speed-up "
          f"{figures['cold_j1'] / figures['cold_j2']:.2f}x" if args.cold_j1 else ""))  # fmt: skip
    if pairs:
        ratios = sorted(one / two for one, two in pairs)
        print("cold pairs (-j 1 s, -j 2 s, ratio): " + ", ".join(f"{one:.1f} {two:.1f} {one / two:.2f}x" for one, two in pairs))
        print(f"cold -j 1 median {statistics.median(p[0] for p in pairs):.1f} s, -j 2 median "
              f"{statistics.median(p[1] for p in pairs):.1f} s; ratio least {ratios[0]:.2f}x, median "
              f"{statistics.median(ratios):.2f}x, most {ratios[-1]:.2f}x; {sum(r >= 1.7 for r in ratios)} of {len(ratios)} "
              "at least 1.7x")  # fmt: skip
    for jobs in (1, 2):
        w = figures[f"warm_j{jobs}"]
        print(f"warm -j {jobs}: least {w['least']:.2f} s, median {w['median']:.2f} s")
    print(f"-j 2 speed-up (warm, least): {figures['speedup_warm']:.2f}x")
    print(f"model work W {work:.2f} s; mechc's start and exit (warm -j 1 minus W) {one - work:.2f} s; floor of a process "
          f"({FLOOR_IMPORTS.removeprefix('import ')}) {figures['floor']:.2f} s")  # fmt: skip
    print(f"best -j 2 speed-up of any checker on 2 cores with W and the floor: {figures['bound_warm']:.2f}x")
    print("per model (warm, -j 2; compile / simulate / total s)   (cold total s)")
    for name, warm in figures["per_model_warm_j2"].items():
        cold_total = figures["per_model_cold"].get(name, {}).get("total", float("nan"))
        print(f"  {name:40s} {warm.get('compile', 0):5.2f} {warm.get('simulate', 0):6.2f} {warm['total']:6.2f}"
              f"   ({cold_total:6.1f})")  # fmt: skip
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n")


def _split(report: Path) -> dict:
    data = json.loads(report.read_text())
    return {Path(m["path"]).name: m["seconds"] for m in data["models"]}


if __name__ == "__main__":
    main()
