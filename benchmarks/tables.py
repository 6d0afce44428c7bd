"""Cost of a table in the compiled kernels: the Piecewise binary search against numba's np.interp.

    python benchmarks/tables.py [--sizes 10,100,1000,10000]

A unit mass driven by a tabulated force F(t) (n points on [0, 10] s, ``outside: clamp``) runs
fixed-step RK4 (h = 1e-3, 10 s, 10 000 steps, 4 rhs calls a step) inside one jitted loop, after a
warm-up run; the figure is the best of ``REPEATS`` wall times per step, next to the same model with
F = sin(t) instead of the table. Also printed per size: validation + derivation + code generation
time, the kernels' numba compile time, and, for reference, one np.interp lookup on a global array
in a numba loop (the "jitted helper" alternative, not built into mechc), per lookup.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

REPEATS = 5
MODEL = """\
mechc: 1
name: tabulated_force_{n}
coordinates: {{x: {{initial: 0.0, rate: 0.0}}}}
{tables}
lagrangian: {{kinetic: 0.5*x_dot**2}}
forces: {{x: {force}}}
simulate: {{duration: 10.0, dt: 0.01, integrator: rk4, step: 0.001}}
"""


def _model(folder: Path, n: int | None) -> Path:
    if n is None:
        text = MODEL.format(n=0, tables="", force="sin(t)")
    else:
        (folder / f"force_{n}.csv").write_text("t,F\n" + "".join(f"{10 * k / (n - 1)!r},{(k * 7919) % 13 / 13!r}\n"
                                                                   for k in range(n)))  # fmt: skip
        tables = f"tables:\n  push:\n    input: t\n    file: force_{n}.csv\n    columns: [t, F]\n    outside: clamp"
        text = MODEL.format(n=n, tables=tables, force="push")
    path = folder / f"model_{n}.yaml"
    path.write_text(text)
    return path


def _measure(path: Path) -> dict:
    from mechc.pipeline import compile_model
    from mechc.simulate import RK4
    from mechc.simulate.prepare import prepare

    started = time.perf_counter()
    compiled = compile_model(path)
    generated = time.perf_counter() - started
    started = time.perf_counter()
    compiled.kernels.rhs  # noqa: B018  (compiles the cfunc)
    prepare(compiled, RK4(step=1e-3))
    compile_time = time.perf_counter() - started
    compiled.simulate(integrator=RK4(step=1e-3))  # warm-up
    best = min(_timed(compiled) for _ in range(REPEATS))
    return {"generate_s": generated, "compile_s": compile_time, "step_us": best / 10_000 * 1e6}


def _timed(compiled) -> float:
    from mechc.simulate import RK4

    started = time.perf_counter()
    compiled.simulate(integrator=RK4(step=1e-3))
    return time.perf_counter() - started


def _interp_lookup_ns(n: int) -> float:
    import numba
    import numpy as np

    xs = np.linspace(0.0, 10.0, n)
    ys = np.sin(xs)

    @numba.njit(cache=False)
    def loop(m):
        total = 0.0
        for k in range(m):
            total += np.interp(k * 1e-5, xs, ys)
        return total

    loop(10)
    started = time.perf_counter()
    loop(1_000_000)
    return (time.perf_counter() - started) / 1_000_000 * 1e9


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="10,100,1000,10000")
    sizes = [int(s) for s in parser.parse_args().sizes.split(",")]
    with tempfile.TemporaryDirectory() as folder:
        os.environ["MECHC_CACHE_DIR"] = str(Path(folder) / "cache")
        base = _measure(_model(Path(folder), None))
        print(f"F = sin(t): RK4 step {base['step_us']:.3f} us")
        print("| n | validate+derive+generate s | numba compile s | RK4 step us | vs sin(t) | np.interp in numba ns/lookup |")
        print("|---|---|---|---|---|---|")
        for n in sizes:
            row = _measure(_model(Path(folder), n))
            print(f"| {n} | {row['generate_s']:.2f} | {row['compile_s']:.2f} | {row['step_us']:.3f} | "
                  f"{row['step_us'] / base['step_us']:.2f}x | {_interp_lookup_ns(n):.1f} |", flush=True)  # fmt: skip


if __name__ == "__main__":
    main()
