"""Vehicles: mechc's RK4 step of the 6-DOF quaternion body and of the naval vessel against MuJoCo's free body.

    python benchmarks/vehicles.py [--steps 200000] [--repeats 5]

In one run, at the same fixed step:

* mechc: ``free_rigid_body_vehicle`` (13 states, quaternion attitude) and ``naval_vessel_4dof``
  (8 states, non-symmetric 4 x 4 M solved by LU), RK4 at h = 1 ms for ``--steps`` steps with a
  row stored every 1000 steps; µs per step = best wall time of the integrator run / steps;
* MuJoCo: one body on a free joint (quaternion attitude too), I = diag(10, 20, 26), no gravity, no
  contacts, ``integrator="RK4"`` at the same step; ``mj_step(..., nstep)`` and ``mujoco.rollout`` run
  the steps in C (no Python per step; the speed-up is against the faster of the two), and the
  Python ``mj_step`` loop is given for reference;
* the whole ``mechc simulate models/naval_vessel_4dof.yaml --no-rrd`` process (600 s scenario at
  h = 0.05 s), cold (empty cache directory: derive, generate, compile kernels and the RK4 driver)
  and warm (the same directory again), best of ``--repeats`` for warm.

Prints one JSON object on stdout.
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

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
STEP = 1e-3
ROW_EVERY = 1000  # steps between stored rows: the loop, not the writing, is measured

MUJOCO_FREE_BODY = """<mujoco><option timestep="{h}" integrator="RK4" gravity="0 0 0"/><worldbody>
<body><freejoint/><inertial pos="0 0 0" mass="1" diaginertia="10 20 26"/></body>
</worldbody></mujoco>"""


def mechc_step_us(name: str, steps: int, repeats: int, step: float = STEP) -> dict:
    """Best µs per RK4 step of a shipped model (the kernels and driver compiled beforehand)."""
    from mechc.pipeline import compile_model
    from mechc.simulate import RK4

    compiled = compile_model(ROOT / "models" / f"{name}.yaml")
    duration = steps * step
    integrator = RK4(step=step)
    compiled.simulate(integrator=integrator, duration=duration, dt=ROW_EVERY * step)  # compile, warm up
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        run = compiled.simulate(integrator=integrator, duration=duration, dt=ROW_EVERY * step)
        best = min(best, time.perf_counter() - start)
    return {"us_per_step": 1e6 * best / run.steps, "steps": int(run.steps), "states": len(compiled.state_names)}


def mujoco_step_us(steps: int, repeats: int) -> dict | None:
    """µs per RK4 step of MuJoCo's free body, by ``rollout`` (C loop) and by a Python ``mj_step`` loop."""
    try:
        import mujoco
        from mujoco import rollout
    except ImportError:
        return None
    model = mujoco.MjModel.from_xml_string(MUJOCO_FREE_BODY.format(h=STEP))
    data = mujoco.MjData(model)
    data.qvel[3:6] = (1.0, 15.0, 1.0)
    mujoco.mj_forward(model, data)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, state, spec)
    control = np.zeros((1, steps, model.nu))
    rollout.rollout(model, data, state[None, :], control, nstep=steps)  # warm up
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        rollout.rollout(model, data, state[None, :], control, nstep=steps)
        best = min(best, time.perf_counter() - start)
    inside = float("inf")  # mj_step with nstep: the loop inside MuJoCo, no state copied out per step
    for _ in range(repeats):
        mujoco.mj_setState(model, data, state, spec)
        start = time.perf_counter()
        mujoco.mj_step(model, data, nstep=steps)
        inside = min(inside, time.perf_counter() - start)
    loop_steps = min(steps, 50_000)
    start = time.perf_counter()
    for _ in range(loop_steps):
        mujoco.mj_step(model, data)
    python_loop = time.perf_counter() - start
    return {"nstep_us_per_step": 1e6 * inside / steps, "rollout_us_per_step": 1e6 * best / steps,
            "python_loop_us_per_step": 1e6 * python_loop / loop_steps, "version": mujoco.__version__}  # fmt: skip


def vessel_process_seconds(repeats: int) -> dict:
    """Wall time of the whole `mechc simulate` process for the vessel's 600 s scenario, cold and warm."""
    command = [sys.executable, "-m", "mechc", "simulate", str(ROOT / "models" / "naval_vessel_4dof.yaml"), "--no-rrd", "-q"]
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "MECHC_CACHE_DIR": cache, "PYTHONPATH": str(ROOT)}

        def once() -> float:
            start = time.perf_counter()
            subprocess.run(command, env=env, check=True, capture_output=True)
            return time.perf_counter() - start

        cold = once()
        warm = min(once() for _ in range(repeats))
    return {"cold_s": cold, "warm_s": warm}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    body = mechc_step_us("free_rigid_body_vehicle", args.steps, args.repeats)
    vessel = mechc_step_us("naval_vessel_4dof", args.steps, args.repeats)
    mujoco_figures = mujoco_step_us(args.steps, args.repeats)
    figures = {"step": STEP, "mechc_free_body_quaternion": body, "mechc_naval_vessel": vessel, "mujoco_free_body": mujoco_figures}
    if mujoco_figures:
        fastest = min(mujoco_figures["nstep_us_per_step"], mujoco_figures["rollout_us_per_step"])
        figures["speedup_free_body_vs_mujoco"] = fastest / body["us_per_step"]
        figures["speedup_vessel_vs_mujoco"] = fastest / vessel["us_per_step"]
    figures["naval_vessel_600s_process"] = vessel_process_seconds(args.repeats)
    print(json.dumps(figures, indent=2))


if __name__ == "__main__":
    main()
