"""Save every shipped model's trajectories, or compare them with a saved snapshot, bit for bit.

    python benchmarks/trajectory_snapshot.py save /tmp/before      # before a change
    python benchmarks/trajectory_snapshot.py compare /tmp/before   # after it: which runs differ, and how much

Each model in ``models/`` runs with its own settings and then, over at most 2 s, with every
integrator it admits (an integrator it refuses is skipped). Times and states are compared
exactly; observed quantities too, with the largest difference relative to the column's size
reported where they differ (a different, equally exact evaluation order changes the last bits).

Each model is compiled in a fresh process on a cache that starts empty: the generated source of a
model depends on what the process derived before it (symengine orders the terms of a sum
by internal hashes, so the same model can round differently after another one), and a
comparison must not mistake that for a change of arithmetic. Run the "before" snapshot
with the old tree first on PYTHONPATH (e.g. ``git archive <commit> | tar -x -C /tmp/old``).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SHORT = 2.0
INTEGRATORS = ("rk4", "dopri5", "implicit_midpoint", "stormer_verlet", "discrete_gradient")


def _runs():
    """Every model's runs, each model compiled by a fresh process (see the module docstring)."""
    import os
    import pickle
    import subprocess
    import tempfile

    with tempfile.TemporaryDirectory(prefix="mechc-snapshot-") as cache:  # empty: every model generated afresh
        for path in sorted((ROOT / "models").glob("*.yaml")):
            done = subprocess.run([sys.executable, __file__, "_one", str(path)], capture_output=True, check=True,
                                  env=dict(os.environ, MECHC_CACHE_DIR=cache))  # fmt: skip
            yield from pickle.loads(done.stdout)


def _model_runs(path: Path):
    """One model's runs: its own settings, then every integrator it admits over at most SHORT seconds."""
    from mechc.errors import SimulationError
    from mechc.pipeline import compile_model

    compiled = compile_model(path)
    yield f"{path.stem}/own", compiled.simulate()
    duration = min(SHORT, compiled.settings.duration)
    for name in INTEGRATORS:
        try:
            run = compiled.simulate(integrator=name, duration=duration)
        except SimulationError:
            continue
        yield f"{path.stem}/{name}", run


def save(folder: Path) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    for key, run in _runs():
        np.savez(folder / (key.replace("/", "__") + ".npz"), times=run.times, states=run.states,
                 observed=run.observed, observed_names=np.array(run.observed_names), status=run.outcome.name)  # fmt: skip
        print(f"saved {key}: {len(run.times)} rows, {run.outcome.name}", flush=True)


def compare(folder: Path) -> int:
    differing = 0
    for key, run in _runs():
        path = folder / (key.replace("/", "__") + ".npz")
        if not path.exists():
            print(f"{key}: not in the snapshot")
            continue
        old = np.load(path)
        problems = []
        if str(old["status"]) != run.outcome.name:
            problems.append(f"outcome {old['status']} -> {run.outcome.name}")
        for field in ("times", "states"):
            a, b = old[field], getattr(run, field)
            if a.shape != b.shape or not np.array_equal(a, b, equal_nan=True):
                problems.append(f"{field} differ" + ("" if a.shape != b.shape else f" (max {np.nanmax(np.abs(a - b)):.3g})"))
        names = [str(n) for n in old["observed_names"]]
        if names != list(run.observed_names):
            problems.append("observed names differ")
        elif old["observed"].shape == run.observed.shape and not np.array_equal(old["observed"], run.observed, equal_nan=True):
            a, b = old["observed"], run.observed
            for j, name in enumerate(names):
                if not np.array_equal(a[:, j], b[:, j], equal_nan=True):
                    scale = max(float(np.nanmax(np.abs(a[:, j]))), 1e-300)
                    problems.append(f"observed `{name}` differs by {float(np.nanmax(np.abs(a[:, j] - b[:, j]))) / scale:.2g} relative")
        print(f"{key}: " + ("bit for bit equal" if not problems else "; ".join(problems)), flush=True)
        differing += bool(problems)
    return differing


class _Run:
    """The fields of a Trajectory that the snapshot keeps (picklable without mechc's classes)."""

    def __init__(self, run):
        self.times, self.states, self.observed = run.times, run.states, run.observed
        self.observed_names = tuple(run.observed_names)
        self.outcome = type("O", (), {"name": run.outcome.name})()

    def __reduce__(self):
        return (_rebuild, (self.times, self.states, self.observed, self.observed_names, self.outcome.name))


def _rebuild(times, states, observed, names, outcome):
    run = _Run.__new__(_Run)
    run.times, run.states, run.observed, run.observed_names = times, states, observed, names
    run.outcome = type("O", (), {"name": outcome})()
    return run


if __name__ == "__main__":
    command = sys.argv[1]
    if command == "_one":
        import pickle

        sys.stdout.buffer.write(pickle.dumps([(key, _Run(run)) for key, run in _model_runs(Path(sys.argv[2]))]))
        sys.exit(0)
    folder = Path(sys.argv[2])
    if command == "save":
        save(folder)
    else:
        sys.exit(1 if compare(folder) else 0)
