"""µs per step of every integrator driver on shipped models, A/B against another mechc tree, alternated.

    python benchmarks/driver_steps.py                          # this tree only, 3 rounds
    python benchmarks/driver_steps.py --against /work/main     # this tree and /work/main, alternated
    python benchmarks/driver_steps.py --rounds 5 --models models/pendulum_hamiltonian.yaml --integrators rk4,dopri5

The drivers' machine code is the same for every model, so a change to a driver shows on
a small model, where the model's kernels cost least. Each round runs one process per tree
(alternating A, B, A, B ... so that the machine's load falls on both alike), each on its
own warm cache directory (primed by a first run outside the timing): every integrator the
model takes (Störmer–Verlet only on a separable H, the discrete gradient only with an
explicit structure) runs 10 s at a fixed step of 1 ms (Dormand–Prince at rtol 1e-8, atol
1e-10, rows every 1 ms), without and with the observed quantities, least of 5 in the
process. The table shows each tree's least over the rounds, in µs per step.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MODELS = ("models/pendulum_hamiltonian.yaml", "models/mass_spring_2dof_hamiltonian.yaml",
          "models/double_pendulum_hamiltonian.yaml", "models/double_pendulum.yaml")  # fmt: skip

SCRIPT = r"""
import json, sys, time
import numpy as np
from mechc.pipeline import compile_model
from mechc.simulate.integrators.names import integrator_from_name
from mechc.simulate.run import output_times
compiled = compile_model(sys.argv[1])
module = compiled.kernels.module
x0, p = compiled.initial_state.copy(), compiled.parameters()
dirs = np.asarray(compiled.event_directions, dtype=np.int64)
t_out = output_times(10.0, 1e-3)
chosen = {"rk4": {"step": 1e-3}, "implicit_midpoint": {"step": 1e-3}, "dopri5": {}}
if getattr(module, "SEPARABLE", False):
    chosen["stormer_verlet"] = {"step": 1e-3}
if getattr(module, "HAS_STRUCTURE", False):
    chosen["discrete_gradient"] = {"step": 1e-3}
wanted = sys.argv[2].split(",") if len(sys.argv) > 2 and sys.argv[2] else list(chosen)
result = {}
for name, settings in ((n, s) for n, s in chosen.items() if n in wanted):
    integrator = integrator_from_name(name, **settings)
    for observe in (False, True):
        least = float("inf")
        for _ in range(6):  # the first compiles or loads
            started = time.perf_counter()
            run = integrator.run(compiled.kernels, x0, p, t_out, 10**8, dirs, observe=observe)
            least = min(least, time.perf_counter() - started)
        result[f"{name}{' obs' if observe else ''}"] = least / run.steps * 1e6
print(json.dumps(result))
"""


def _run(tree: Path, model: str, cache: Path, integrators: str) -> dict:
    env = dict(os.environ, MECHC_CACHE_DIR=str(cache), PYTHONPATH=str(tree))
    done = subprocess.run([sys.executable, "-c", SCRIPT, str(ROOT / model), integrators], cwd=tree, env=env,
                          capture_output=True, text=True)  # fmt: skip
    if done.returncode != 0:
        raise RuntimeError(f"{tree}: {model} failed:\n{done.stderr[-3000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--against", type=Path, action="append", default=[],
                        help="another mechc tree (e.g. /work/main), run alternately; may be repeated")
    parser.add_argument("--integrators", default="", help="comma-separated integrator names (default: all it takes)")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--models", default=",".join(MODELS))
    args = parser.parse_args(argv)
    trees = [ROOT] + [tree.resolve() for tree in args.against]
    print(f"load average {os.getloadavg()[0]:.2f}", file=sys.stderr)
    with tempfile.TemporaryDirectory(prefix="mechc-driver-steps-") as scratch:
        for model in [m.strip() for m in args.models.split(",") if m.strip()]:
            best: list[dict] = [{} for _ in trees]
            caches = [Path(scratch) / f"{k}-{Path(model).stem}" for k in range(len(trees))]
            for tree, cache in zip(trees, caches):
                _run(tree, model, cache, args.integrators)  # prime: compile the model and the drivers
            for _ in range(args.rounds):
                for k, (tree, cache) in enumerate(zip(trees, caches)):
                    for key, value in _run(tree, model, cache, args.integrators).items():
                        best[k][key] = min(best[k].get(key, float("inf")), value)
            print(f"{model} (µs/step, least of {args.rounds} rounds)")
            header = "  ".join(f"{str(tree)[-24:]:>24s}" for tree in trees) + ("  ratio to 2nd" if len(trees) > 1 else "")
            print(f"  {'integrator':22s} {header}")
            for key in best[0]:
                cells = "  ".join(f"{b[key]:24.4f}" for b in best)
                ratio = f"  {best[0][key] / best[1][key]:13.3f}" if len(trees) > 1 else ""
                print(f"  {key:22s} {cells}{ratio}", flush=True)


if __name__ == "__main__":
    main()
