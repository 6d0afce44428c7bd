"""Measure one model inside this process and print the figures as one JSON object on stdout.

    MECHC_CACHE_DIR=/tmp/empty python benchmarks/measure.py models/double_pendulum.yaml --phase cold
    MECHC_CACHE_DIR=/tmp/empty python benchmarks/measure.py models/double_pendulum.yaml --phase warm

``cold`` expects an empty cache directory: it times each stage of the pipeline,
the first (compiling) call of each jitted entry point, and then the steady-state
costs (ns per right-hand side, µs per RK4 step, 10 s runs, energy drift).
``warm`` runs on the cache the cold process filled and times what a second
process pays: ``compile_model`` and the first call of each loop, checking that
numba really loaded them from its cache. ``benchmarks/run.py`` drives both.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import sys
import time
from pathlib import Path

RK4_STEP = 1e-3
DOPRI5_RTOL = 1e-8
DOPRI5_ATOL = 1e-10
RHS_LOOP_SECONDS = 0.3  # the timed rhs loop runs this long, so timer resolution does not matter

_RHS_LOOP_SOURCE = '''"""Benchmark helper: calls the model's compiled rhs in a jitted loop (no Python call overhead)."""
import numpy as np
from numba import njit
from {drivers} import address


@njit
def rhs_loop(rhs, x0, p, n_rates, count):
    """``count`` rhs evaluations; each state is nudged by the last derivative, so none can be hoisted."""
    n = x0.shape[0]
    x = x0.copy()
    dx = np.zeros(n_rates)
    for _ in range(count):
        rhs(0.0, address(x), address(p), address(dx))
        for i in range(n):
            x[i] = x0[i] + 1e-9 * dx[i]
    return dx
'''


def _timed(function, *args, **kwargs):
    """``(result, seconds)`` of one call."""
    started = time.perf_counter()
    result = function(*args, **kwargs)
    return result, time.perf_counter() - started


def _best(function, repeats: int):
    """``(last result, least seconds)`` over ``repeats`` calls: the least is the least disturbed."""
    best = float("inf")
    result = None
    for _ in range(repeats):
        result, seconds = _timed(function)
        best = min(best, seconds)
    return result, best


def _inputs(compiled):
    """Writable arrays in the dtypes ``simulate`` passes, so first calls compile the same specialisation."""
    import numpy as np

    x0 = np.array(compiled.initial_state, dtype=np.float64)
    p = np.array(compiled.parameter_defaults, dtype=np.float64)
    directions = np.asarray(tuple(compiled.event_directions), dtype=np.int64)
    return x0, p, directions


def _first_calls(compiled) -> dict:
    """Seconds of the first use of the rhs kernel, the RK4 driver, the dopri5 driver and the observe kernel
    (compile or cache load), in that order.

    Also the CPU seconds of all four (``first_calls_cpu_s``): on a shared machine they say
    what the compilation itself cost, whatever else ran beside it.
    """
    import numpy as np

    from mechc.simulate.integrators import RK4, Dopri5

    kernels = compiled.kernels
    x0, p, directions = _inputs(compiled)
    one = np.zeros(1)
    cpu = time.process_time()
    _, rhs_s = _timed(kernels.native, "rhs")
    _, rk4_s = _timed(RK4(step=RK4_STEP).run, kernels, x0, p, one, 1, directions)
    _, dopri5_s = _timed(Dopri5(rtol=DOPRI5_RTOL, atol=DOPRI5_ATOL).run, kernels, x0, p, one, 1, directions)
    _, observe_s = _timed(kernels.native, "observe")
    cpu = time.process_time() - cpu
    return {
        "first_rhs_s": rhs_s,
        "first_rk4_s": rk4_s,
        "first_dopri5_s": dopri5_s,
        "first_observe_s": observe_s,
        "first_calls_cpu_s": cpu,
    }


def _rhs_loop(compiled, cache_dir: Path):
    """The jitted loop of ``_RHS_LOOP_SOURCE``, written beside the generated modules."""
    from mechc.simulate.driver_module import driver_module

    path = cache_dir / "bench_rhs_loop.py"
    path.write_text(_RHS_LOOP_SOURCE.format(drivers=driver_module().__name__), encoding="utf-8")
    spec = importlib.util.spec_from_file_location(path.stem, path)
    helper = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(helper)
    return helper.rhs_loop


def _rhs_ns(compiled, cache_dir: Path, repeats: int) -> float:
    """Nanoseconds per rhs evaluation, from a jitted loop sized to run ~RHS_LOOP_SECONDS."""
    rhs_loop = _rhs_loop(compiled, cache_dir)
    x0, p, _ = _inputs(compiled)
    rhs, n_rates = compiled.kernels.native("rhs"), compiled.kernels.n_rates
    rhs_loop(rhs, x0, p, n_rates, 1)  # compile
    count = 1000
    _, seconds = _timed(rhs_loop, rhs, x0, p, n_rates, count)
    count = max(1000, int(count * RHS_LOOP_SECONDS / max(seconds, 1e-9)))
    _, best = _best(lambda: rhs_loop(rhs, x0, p, n_rates, count), repeats)
    return best / count * 1e9


def _relative_drift(trajectory) -> float:
    """max |H(t) - H(0)| / |H(0)| over the stored rows."""
    import numpy as np

    H = trajectory.column("H")
    return float(np.max(np.abs(H - H[0])) / max(abs(H[0]), 1e-300))


def _steady_state(compiled, cache_dir: Path, duration: float, repeats: int) -> dict:
    """Per-evaluation and per-step costs, and the 10 s runs with RK4 and Dormand–Prince."""
    import numpy as np

    from mechc.simulate import simulate
    from mechc.simulate.integrators import RK4, Dopri5
    from mechc.simulate.run import output_times

    x0, p, directions = _inputs(compiled)
    rk4 = RK4(step=RK4_STEP)
    dopri5 = Dopri5(rtol=DOPRI5_RTOL, atol=DOPRI5_ATOL)
    t_out = output_times(duration, RK4_STEP)
    loop, loop_s = _best(lambda: rk4.run(compiled.kernels, x0, p, t_out, 10**9, directions), repeats)
    figures = {"rhs_ns": _rhs_ns(compiled, cache_dir, repeats), "rk4_step_us": loop_s / loop.steps * 1e6}
    # simulate() evaluates the observed quantities at every stored row inside the driver: their share.
    _, observing_s = _best(lambda: rk4.run(compiled.kernels, x0, p, t_out, 10**9, directions, observe=True), repeats)
    figures["observe_s"] = max(observing_s - loop_s, 0.0)
    figures["rows"] = int(loop.times.shape[0])
    for name, integrator in (("rk4", rk4), ("dopri5", dopri5)):
        def one_run(integrator=integrator):
            return simulate(compiled, integrator=integrator, duration=duration, dt=RK4_STEP)

        run, wall = _best(one_run, repeats)
        figures[f"{name}_wall_s"] = wall
        figures[f"{name}_loop_and_observe_s"] = run.wall_time
        figures[f"{name}_steps"] = run.steps
        figures[f"{name}_rejected"] = run.rejected_steps
        figures[f"{name}_outcome"] = run.outcome.name
        figures[f"{name}_drift"] = _relative_drift(run)
    return figures


def cold(path: Path, cache_dir: Path, duration: float, repeats: int) -> dict:
    """Every stage timed on an empty cache, then the steady-state figures."""
    started = time.perf_counter()
    from mechc.codegen.cache import content_hash, module_name_for
    from mechc.codegen.generate import load_cached, module_source
    from mechc.codegen.module_loader import load_generated_module
    from mechc.pipeline import derive_model, load_model

    figures = {"phase": "cold", "import_s": time.perf_counter() - started}
    model, figures["load_s"] = _timed(load_model, path)
    eom, figures["derive_s"] = _timed(derive_model, model)
    digest = content_hash(model)
    source, figures["source_s"] = _timed(module_source, eom, digest)
    name = module_name_for(model, digest)
    _, figures["write_import_s"] = _timed(load_generated_module, source, cache_dir=cache_dir, module_name=name)
    compiled = load_cached(model, cache_dir=cache_dir)
    figures.update(_first_calls(compiled))
    figures.update(digest=digest, source_lines=source.count("\n"), n_state=len(compiled.state_names))
    figures.update(_steady_state(compiled, cache_dir, duration, repeats))
    return figures


def _numba_cache_misses(compiled) -> list[str]:
    """The kernels and drivers that numba compiled in this process instead of loading from its cache."""
    from mechc.simulate.driver_module import _ENTRIES

    kernels = [n for n in ("rhs", "observe") if compiled.kernels.native(n).cache_hits == 0]
    drivers = [n for n in ("rk4_driver", "dopri5_driver") if n + "_c" in _ENTRIES and not _ENTRIES[n + "_c"].from_cache]
    return kernels + drivers


def warm(path: Path, cache_dir: Path, expect_digest: str | None) -> dict:
    """What a second process on the same cache pays: compile_model and the first calls."""
    started = time.perf_counter()
    from mechc.pipeline import compile_model

    figures = {"phase": "warm", "import_s": time.perf_counter() - started}
    compiled, figures["compile_model_s"] = _timed(compile_model, path, cache_dir=cache_dir)
    figures.update(_first_calls(compiled))
    figures["digest"] = compiled.content_hash
    figures["digest_matches"] = expect_digest is None or expect_digest == compiled.content_hash
    figures["derived_again"] = compiled.equations is not None  # a cache miss derives
    figures["numba_cache_misses"] = _numba_cache_misses(compiled)
    return figures


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model", type=Path, help="the model YAML file")
    parser.add_argument("--phase", choices=("cold", "warm"), required=True)
    parser.add_argument("--duration", type=float, default=10.0, help="simulated seconds of the timed runs")
    parser.add_argument("--repeats", type=int, default=3, help="timed repetitions (the least is kept)")
    parser.add_argument("--expect-digest", help="warm: the content hash the cold process used")
    args = parser.parse_args(argv)
    cache_dir = Path(os.environ.get("MECHC_CACHE_DIR") or sys.exit("set MECHC_CACHE_DIR to an empty directory"))
    if args.phase == "cold":
        figures = cold(args.model, cache_dir, args.duration, args.repeats)
    else:
        figures = warm(args.model, cache_dir, args.expect_digest)
    json.dump(figures, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
