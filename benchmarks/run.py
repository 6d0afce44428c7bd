"""Run mechc's benchmarks and print one table: ``python benchmarks/run.py [--quick] [--n 5,12,20]``.

Each model is measured by ``benchmarks/measure.py`` in a fresh subprocess whose
``MECHC_CACHE_DIR`` is a new, empty directory ("cold"), then by a second
subprocess on the same directory ("warm"); ``benchmarks/baseline.py`` runs the
lambdify + solve_ivp baseline in a third. The whole ``mechc simulate`` process
is timed on the double pendulum with its own cache directory. The speed
targets live here, never in timed unit tests; see benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from n_link_pendulum import n_link_pendulum_yaml
from report import render

ROOT = Path(__file__).resolve().parent.parent
HERE = Path(__file__).resolve().parent
CLI_MODEL = "double_pendulum"


def _python_json(script: str, arguments: list[str], cache_dir: Path) -> tuple[dict, float]:
    """Run ``python benchmarks/<script> ...`` with ``MECHC_CACHE_DIR=cache_dir``; its JSON and its wall time."""
    env = dict(os.environ, MECHC_CACHE_DIR=str(cache_dir))
    command = [sys.executable, str(HERE / script), *arguments]
    started = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - started
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed with code {done.returncode}:\n{done.stderr[-3000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1]), wall


def measure_model(name: str, path: Path, *, duration: float, repeats: int, budget: float) -> dict:
    """Cold and warm processes on one fresh cache directory, then the baseline process."""
    options = ["--duration", str(duration), "--repeats", str(repeats)]
    for attempt in (1, 2, 3):
        cache_dir = Path(tempfile.mkdtemp(prefix=f"mechc-bench-{name}-"))
        try:
            _progress(f"{name}: cold process (attempt {attempt})")
            cold, cold_wall = _python_json("measure.py", [str(path), "--phase", "cold", *options], cache_dir)
            _progress(f"{name}: warm process")
            arguments = [str(path), "--phase", "warm", "--expect-digest", cold["digest"]]
            warm, warm_wall = _python_json("measure.py", arguments, cache_dir)
        finally:
            shutil.rmtree(cache_dir, ignore_errors=True)
        if warm["digest_matches"]:
            break
        # Someone edited a stage of mechc between the two processes: the cache key moved on; measure again.
        _progress(f"{name}: the cache key changed between the processes (tree edited); measuring again")
    cold["process_s"], warm["process_s"] = cold_wall, warm_wall
    _progress(f"{name}: baseline (lambdify + solve_ivp)")
    with tempfile.TemporaryDirectory(prefix="mechc-bench-baseline-") as scratch:
        baseline, _ = _python_json(
            "baseline.py", [str(path), "--duration", str(duration), "--budget", str(budget)], Path(scratch)
        )
    return {"name": name, "cold": cold, "warm": warm, "baseline": baseline}


def _mechc_command() -> list[str]:
    """The console script beside this interpreter (a pyenv shim would add ~0.15 s of bash to every run)."""
    script = Path(sys.executable).parent / "mechc"
    return [str(script)] if script.exists() else [shutil.which("mechc") or "mechc"]


def measure_cli(path: Path, *, repeats: int) -> dict:
    """Wall time of whole ``mechc simulate`` processes: one cold, then warm without and with the .rrd."""
    with tempfile.TemporaryDirectory(prefix="mechc-bench-cli-") as scratch:
        cache_dir = Path(scratch) / "cache"
        env = dict(os.environ, MECHC_CACHE_DIR=str(cache_dir))
        rrd = Path(scratch) / "run.rrd"

        def timed(*extra: str) -> float:
            command = [*_mechc_command(), "simulate", str(path), "-q", *extra]
            started = time.perf_counter()
            done = subprocess.run(command, cwd=scratch, env=env, capture_output=True, text=True)
            wall = time.perf_counter() - started
            if done.returncode != 0:
                raise RuntimeError(f"{' '.join(command)} failed:\n{done.stdout[-2000:]}{done.stderr[-2000:]}")
            return wall

        _progress("mechc simulate: cold process, then warm processes")
        figures = {"command": f"mechc simulate {path.relative_to(ROOT)}", "cold_no_rrd_s": timed("--no-rrd")}
        no_rrd = [timed("--no-rrd") for _ in range(repeats)]
        with_rrd = [timed("--out", str(rrd)) for _ in range(repeats)]
        figures.update(warm_no_rrd_s=statistics.median(no_rrd), warm_no_rrd_all=no_rrd)
        figures.update(warm_rrd_s=statistics.median(with_rrd), warm_rrd_all=with_rrd)
        figures["rrd_bytes"] = rrd.stat().st_size
    return figures


def measure_mujoco() -> float | None:
    """µs per MuJoCo RK4 step of a 2-link chain, or None when mujoco is not installed."""
    with tempfile.TemporaryDirectory(prefix="mechc-bench-mujoco-") as scratch:
        figures, _ = _python_json("baseline.py", ["--mujoco"], Path(scratch))
    return figures["mujoco_rk4_step_us"]


def _models(sizes: list[int], scratch: Path) -> list[tuple[str, Path]]:
    models = [("pendulum", ROOT / "models/pendulum.yaml"), ("double_pendulum", ROOT / "models/double_pendulum.yaml")]
    for n in sizes:
        path = scratch / f"n_link_pendulum_{n}.yaml"
        path.write_text(n_link_pendulum_yaml(n), encoding="utf-8")
        models.append((f"n_link_{n}", path))
    return models


def _sizes(text: str) -> list[int]:
    try:
        sizes = [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--n takes comma-separated link counts such as 5,12,20; got {text!r}")
    if any(n < 1 for n in sizes):
        raise argparse.ArgumentTypeError(f"every link count must be at least 1; got {text!r}")
    return sizes


def _guarded(measure, name, *args, **kwargs) -> dict:
    """``measure(name, ...)``, or ``{"name": name, "error": ...}`` so that one failure does not lose the rest."""
    try:
        return measure(name, *args, **kwargs)
    except (RuntimeError, json.JSONDecodeError, KeyError) as error:
        _progress(f"{name}: FAILED: {error}")
        return {"name": str(name), "error": str(error)}


def _progress(message: str) -> None:
    print(f"[{time.strftime('%H:%M:%S')}] {message}", file=sys.stderr, flush=True)


def _machine() -> dict:
    return {
        "python": sys.version.split()[0],
        "cpus": os.cpu_count(),
        "load_average": list(os.getloadavg()),
        "openblas_env": {k: v for k, v in os.environ.items() if "BLAS" in k or k.endswith("_NUM_THREADS")},
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="pendulum and double pendulum only, one repetition")
    parser.add_argument("--n", type=_sizes, default=None, help="n-link pendulum sizes, e.g. 5,12,20 (default)")
    parser.add_argument("--markdown", action="store_true", help="print Markdown tables")
    parser.add_argument("--json", type=Path, help="also save the raw figures to this file")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated seconds of the timed runs")
    parser.add_argument("--budget", type=float, default=None, help="wall seconds for one baseline run")
    args = parser.parse_args(argv)
    sizes = args.n if args.n is not None else ([] if args.quick else [5, 12, 20])
    repeats = 1 if args.quick else 5
    budget = args.budget if args.budget is not None else (15.0 if args.quick else 90.0)

    started = time.perf_counter()
    machine = _machine()
    with tempfile.TemporaryDirectory(prefix="mechc-bench-models-") as scratch:
        models = _models(sizes, Path(scratch))
        results = [_guarded(measure_model, n, p, duration=args.duration, repeats=repeats, budget=budget)
                   for n, p in models]
    cli = _guarded(measure_cli, ROOT / f"models/{CLI_MODEL}.yaml", repeats=repeats)
    figures = {
        "machine": machine,
        "duration": args.duration,
        "quick": args.quick,
        "models": results,
        "cli": cli,
        "mujoco_rk4_step_us": measure_mujoco(),
        "load_average_after": list(os.getloadavg()),
        "benchmark_wall_s": time.perf_counter() - started,
    }
    print(render(figures, markdown=args.markdown))
    if args.json is not None:
        args.json.write_text(json.dumps(figures, indent=2) + "\n", encoding="utf-8")
        _progress(f"wrote {args.json}")


if __name__ == "__main__":
    main()
