"""Cold start, warm start and cost per step of the n-link chain from ``bodies:``, with MuJoCo beside it.

    python benchmarks/startup.py                 # n = 2, 10, 20, 50 (several minutes on 2 cores)
    python benchmarks/startup.py --n 2,10        # chosen sizes
    python benchmarks/startup.py --memory        # also the peak memory of a 1e6-row run of the 20-state chain

Every figure is a whole process or a best-of-N in a fresh process, on the chain of
``n_link_bodies.py`` (RK4, h = 1e-3, 10 s, a row every step):

- *cold s*: ``mechc simulate NEW.yaml --no-rrd``, the first run of a model no cache has
  seen, on a cache directory where mechc already ran once (another model): the
  integrator drivers are compiled once for every model, so this is what a user pays
  after editing a model. *fresh s*: the same on an empty cache directory (the very
  first run of an installation, drivers included; n = 2 only).
- *driver compiled*: whether that cold run compiled an integrator driver (it must not).
- *warm s*: the same command again (least of 5).
- *µs/step loop*: ``RK4(step=1e-3).run(kernels, ...)`` without observed quantities (least of 5).
- *µs/step simulate*: the same run as ``simulate`` does it, with every observed quantity at
  every row (least of 5); *ratio* = simulate / loop.
- *MuJoCo µs*: MuJoCo's RK4 on the same chain, contacts off (``n_link_bodies.py``), when
  ``mujoco`` is importable (not a mechc dependency), and *× MuJoCo* = MuJoCo / mechc simulate.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

from n_link_bodies import _mujoco_us_per_step, n_link_bodies_yaml  # noqa: E402

STEPS_SCRIPT = r"""
import json, sys, time
import numpy as np
from mechc.pipeline import compile_model
from mechc.simulate import RK4
from mechc.simulate.run import output_times
compiled = compile_model(sys.argv[1])
x0, p = compiled.initial_state.copy(), compiled.parameters()
dirs = np.asarray(compiled.event_directions, dtype=np.int64)
t_out = output_times(10.0, 1e-3)
rk4 = RK4(step=1e-3)

def best(observe):
    least = float("inf")
    for _ in range(5):
        started = time.perf_counter()
        run = rk4.run(compiled.kernels, x0, p, t_out, 10**8, dirs, observe=observe)
        least = min(least, time.perf_counter() - started)
    return least / run.steps * 1e6

best(True)  # compile or load everything first
print(json.dumps({"loop_us": best(False), "simulate_us": best(True), "n_state": len(compiled.state_names)}))
"""

MEMORY_SCRIPT = r"""
import json, resource, sys
from mechc.pipeline import compile_model
compiled = compile_model(sys.argv[1])
compiled.simulate(duration=0.01)  # compile or load everything first
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
run = compiled.simulate(duration=1000.0, dt=1e-3)
after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
stored = run.times.nbytes + run.states.nbytes + run.observed.nbytes
print(json.dumps({"rows": len(run.times), "n_state": run.states.shape[1], "stored_mb": stored / 1e6,
                  "peak_growth_mb": (after - before) / 1e3, "peak_mb": after / 1e3}))
"""

def _mechc(*arguments: str, cache: Path) -> tuple[float, str]:
    """Wall seconds and standard output of one whole ``python -m mechc ...`` process on cache directory ``cache``."""
    env = dict(os.environ, MECHC_CACHE_DIR=str(cache))
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "mechc", *arguments], cwd=ROOT, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - started
    if done.returncode != 0:
        raise RuntimeError(f"mechc {' '.join(arguments)} failed:\n{done.stdout[-2000:]}{done.stderr[-2000:]}")
    return wall, done.stdout


def _python_json(script: str, *arguments: str, cache: Path) -> dict:
    env = dict(os.environ, MECHC_CACHE_DIR=str(cache))
    done = subprocess.run([sys.executable, "-c", script, *arguments], cwd=ROOT, env=env, capture_output=True, text=True,
                          check=True)  # fmt: skip
    return json.loads(done.stdout.strip().splitlines()[-1])


def measure(n: int, work: Path, primed: Path, *, fresh: bool) -> dict:
    model = work / f"n_link_bodies_{n}.yaml"
    model.write_text(n_link_bodies_yaml(n), encoding="utf-8")
    row: dict = {"n": n}
    if fresh:
        row["fresh_s"], _ = _mechc("simulate", str(model), "--no-rrd", "-q", cache=work / f"fresh_{n}")
    cache = work / f"cache_{n}"
    shutil.copytree(primed, cache)
    row["cold_s"], output = _mechc("simulate", str(model), "--no-rrd", cache=cache)
    row["driver_compiled"] = "once for every model" in output  # the compile line names a compiled driver so
    row["warm_s"] = min(_mechc("simulate", str(model), "--no-rrd", "-q", cache=cache)[0] for _ in range(5))
    row.update(_python_json(STEPS_SCRIPT, str(model), cache=cache))
    row["ratio"] = row["simulate_us"] / row["loop_us"]
    mujoco = _mujoco_us_per_step(n, contacts=False)
    if mujoco is not None:
        row["mujoco_us"] = mujoco
        row["vs_mujoco"] = mujoco / row["simulate_us"]
    return row


def _table(rows: list[dict]) -> str:
    columns = [("n", "n", "{:>3}"), ("fresh_s", "fresh s", "{:>7.2f}"), ("cold_s", "cold s", "{:>7.2f}"),
               ("driver_compiled", "driver compiled", "{!s:>15}"), ("warm_s", "warm s", "{:>7.2f}"),
               ("loop_us", "µs/step loop", "{:>12.3f}"), ("simulate_us", "µs/step simulate", "{:>16.3f}"),
               ("ratio", "ratio", "{:>6.2f}"), ("mujoco_us", "MuJoCo µs", "{:>9.2f}"), ("vs_mujoco", "× MuJoCo", "{:>8.1f}")]  # fmt: skip
    present = [c for c in columns if any(c[0] in r for r in rows)]
    lines = ["  ".join(f"{title:>{max(len(title), 3)}}" for _, title, _ in present)]
    for r in rows:
        cells = []
        for key, title, form in present:
            text = form.format(r[key]) if key in r else "-"
            cells.append(f"{text:>{max(len(title), 3)}}")
        lines.append("  ".join(cells))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", default="2,10,20,50", help="chain sizes, e.g. 2,10")
    parser.add_argument("--memory", action="store_true", help="also the peak memory of a 1e6-row run (n = 10)")
    args = parser.parse_args(argv)
    sizes = [int(part) for part in args.n.split(",") if part.strip()]
    print(f"load average {os.getloadavg()[0]:.2f}; n-link chain from bodies, RK4 h = 1e-3, 10 s, a row every step",
          file=sys.stderr)  # fmt: skip
    with tempfile.TemporaryDirectory(prefix="mechc-startup-") as scratch:
        work = Path(scratch)
        primed = work / "primed"
        other = work / "other.yaml"
        other.write_text(n_link_bodies_yaml(1).replace("n_link_bodies_1", "priming_model"), encoding="utf-8")
        _mechc("simulate", str(other), "--no-rrd", "-q", cache=primed)  # compiles the drivers once
        for model_cache in primed.glob("mechc_priming_model_*"):
            model_cache.unlink()
        rows = []
        for k, n in enumerate(sizes):
            rows.append(measure(n, work, primed, fresh=k == 0))
            print(f"[{time.strftime('%H:%M:%S')}] n = {n} done", file=sys.stderr, flush=True)
        print(_table(rows))
        if args.memory:
            model = work / "n_link_bodies_10.yaml"
            model.write_text(n_link_bodies_yaml(10), encoding="utf-8")
            memory = _python_json(MEMORY_SCRIPT, str(model), cache=work / "cache_10")
            print(f"\npeak memory, {memory['rows']} rows of a {memory['n_state']}-state run: stored arrays "
                  f"{memory['stored_mb']:.0f} MB, the run grew the process by {memory['peak_growth_mb']:.0f} MB "
                  f"({memory['peak_growth_mb'] / memory['stored_mb']:.2f}× the stored arrays)")  # fmt: skip


if __name__ == "__main__":
    main()
