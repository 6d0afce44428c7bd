"""Cost per step of constrained models: the augmented (KKT) solve against the unconstrained one.

    python benchmarks/constraints.py

Each model runs fixed-step RK4 (h = 1e-3, 10 s, 10 000 steps, 4 rhs calls a step) inside
one jitted loop, after a warm-up run that loads or compiles the loop; the figure is the
best of ``REPEATS`` wall times divided by the steps. ``+projection`` adds the projection
onto the constraints after every step.
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ.setdefault("MECHC_CACHE_DIR", str(ROOT / ".mechc_cache"))

from mechc.pipeline import compile_model  # noqa: E402
from mechc.simulate import RK4  # noqa: E402

REPEATS = 5
CASES = [
    ("pendulum", False),
    ("pendulum_cartesian", False),
    ("pendulum_cartesian", True),
    ("cylinder_on_slope", False),
    ("cylinder_on_slope_dependent", False),
    ("rolling_disk", False),
    ("rolling_disk", True),
]


def cost_per_step(name: str, projection: bool) -> tuple[float, int]:
    compiled = compile_model(ROOT / "models" / f"{name}.yaml")
    settings = dict(duration=10.0, dt=0.01, integrator=RK4(step=1e-3), constraint_projection=projection)
    if name.startswith("cylinder"):
        settings["duration"] = 2.0  # before the end of the slope
    compiled.simulate(**settings)  # warm-up: load or compile the loop
    best = float("inf")
    for _ in range(REPEATS):
        started = time.perf_counter()
        run = compiled.simulate(**settings)
        best = min(best, time.perf_counter() - started)
    return best / run.steps, run.steps


def main() -> None:
    print(f"{'model':<30} {'projection':<11} {'steps':>7} {'µs/step':>9}")
    for name, projection in CASES:
        seconds, steps = cost_per_step(name, projection)
        print(f"{name:<30} {'yes' if projection else 'no':<11} {steps:>7} {seconds * 1e6:>9.3f}")


if __name__ == "__main__":
    main()
