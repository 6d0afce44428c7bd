"""The baseline mechc is compared with: ``sympy.lambdify`` + ``scipy.integrate.solve_ivp`` (RK45).

    python benchmarks/baseline.py models/double_pendulum.yaml [--duration 10] [--budget 60]
    python benchmarks/baseline.py --mujoco

The equations are mechc's own (``derive_model``'s linear solve ``A v = b``, for
Lagrange ``M q̈ = f``, then ``ẋ = rates(t, x, p, v)``), so both sides integrate
the very same problem: every entry of ``M``, of ``f`` and of the rates is
converted with ``expr._sympy_()`` and lambdified with ``cse=True`` and
``modules="math"`` (scalar ``math`` calls; measured about 2× to 15× faster here
than ``modules="numpy"`` with nested matrices), and the right-hand side solves
``M q̈ = f`` with ``numpy.linalg.solve`` at each call.
``solve_ivp(method="RK45", rtol=1e-8, atol=1e-10, t_eval=...)`` then runs for
``duration`` seconds with output every 1 ms. A run that would pass ``budget``
seconds of wall time is stopped there and its wall time extrapolated linearly
to ``duration`` (``extrapolated: true`` in the JSON).

Prints one JSON object on stdout.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

RTOL = 1e-8
ATOL = 1e-10
OUTPUT_DT = 1e-3
RHS_TIMING_SECONDS = 0.3  # time the Python rhs for about this long


class _OverBudget(Exception):
    """Raised from inside the rhs to stop a solve_ivp run that passed its wall-time budget."""

    def __init__(self, t: float):
        super().__init__(t)
        self.t = t


def _sympy(expression):
    """A sympy expression from a symengine one (plain Python numbers appear for absent terms)."""
    import sympy

    return expression._sympy_() if hasattr(expression, "_sympy_") else sympy.sympify(expression)


def _arguments(eom) -> list:
    return [_sympy(eom.time)] + [_sympy(s) for s in eom.state] + [_sympy(s) for s in eom.parameters]


def lambdified_rhs(eom, parameters: np.ndarray):
    """``rhs(t, x) -> ẋ`` from mechc's equations of motion through ``sympy.lambdify``.

    As the generated kernel: solve ``A v = b`` numerically (for Lagrange, ``M q̈ = f``),
    then ``ẋ = rates(t, x, p, v)``.
    """
    import sympy

    arguments = _arguments(eom)
    solve = eom.solve
    unknowns = [_sympy(u) for u in solve.unknowns] if solve is not None else []
    k = len(unknowns)
    if solve is not None:
        entries = [_sympy(e) for row in solve.matrix for e in row] + [_sympy(e) for e in solve.rhs]
        system = sympy.lambdify(arguments, entries, modules="math", cse=True)
    rates = sympy.lambdify(arguments + unknowns, [_sympy(e) for e in eom.rates], modules="math", cse=True)
    p = [float(v) for v in parameters]

    def rhs(t, x):
        v = ()
        if k:
            out = system(t, *x, *p)
            v = np.linalg.solve(np.array(out[: k * k]).reshape(k, k), np.array(out[k * k :]))
        return np.array(rates(t, *x, *p, *v))

    return rhs


def _hamiltonian(eom, parameters: np.ndarray):
    """H(t, states) over rows, vectorised with numpy."""
    import sympy

    H = sympy.lambdify(_arguments(eom), _sympy(eom.hamiltonian), modules="numpy")
    return lambda ts, xs: np.broadcast_to(H(ts, *xs.T, *parameters), ts.shape)


def _us_per_call(rhs, x0: np.ndarray) -> float:
    count = 10
    while True:
        started = time.perf_counter()
        for _ in range(count):
            rhs(0.0, x0)
        seconds = time.perf_counter() - started
        if seconds >= RHS_TIMING_SECONDS:
            return seconds / count * 1e6
        count *= 4


def run_baseline(path: Path, duration: float, budget: float) -> dict:
    """Build the lambdified rhs of the model at ``path`` and integrate it with solve_ivp."""
    from scipy.integrate import solve_ivp

    from mechc.pipeline import derive_model, load_model
    from mechc.simulate.run import output_times

    model = load_model(path)
    eom = derive_model(model)
    parameters = np.array([p.value for p in model.parameters.values()])
    x0 = np.array([c.initial for c in model.coordinates.values()] + [c.rate for c in model.coordinates.values()])
    started = time.perf_counter()
    rhs = lambdified_rhs(eom, parameters)
    figures = {"build_s": time.perf_counter() - started, "rhs_us": _us_per_call(rhs, x0)}

    deadline = time.perf_counter() + budget

    def guarded(t, x):
        if time.perf_counter() > deadline:
            raise _OverBudget(t)
        return rhs(t, x)

    t_eval = output_times(duration, OUTPUT_DT)
    started = time.perf_counter()
    try:
        solution = solve_ivp(guarded, (0.0, duration), x0, method="RK45", rtol=RTOL, atol=ATOL, t_eval=t_eval)
        wall = time.perf_counter() - started
        H = _hamiltonian(eom, parameters)(solution.t, solution.y.T)
        figures.update(wall_s=wall, extrapolated=False, t_reached=duration, nfev=int(solution.nfev))
        figures.update(drift=float(np.max(np.abs(H - H[0])) / max(abs(H[0]), 1e-300)), status=int(solution.status))
    except _OverBudget as stop:
        wall = time.perf_counter() - started
        reached = max(stop.t, 1e-9)
        figures.update(wall_s=wall * duration / reached, extrapolated=True, t_reached=reached, drift=None)
    return figures


def mujoco_rk4_step_us(steps: int = 10_000) -> float | None:
    """µs per ``mj_step`` of a 2-link hinge chain with MuJoCo's RK4 at 1 ms (Python loop included), or None."""
    try:
        import mujoco
    except ImportError:
        return None
    chain = """<mujoco><option timestep="0.001" integrator="RK4"/><worldbody>
      <body><joint type="hinge" axis="0 1 0"/><geom type="capsule" fromto="0 0 0 0 0 -1" size="0.02" mass="1"/>
        <body pos="0 0 -1"><joint type="hinge" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0 0 -1" size="0.02" mass="1"/></body></body>
    </worldbody></mujoco>"""
    model = mujoco.MjModel.from_xml_string(chain)
    data = mujoco.MjData(model)
    data.qpos[:] = [1.5, 0.5]
    mujoco.mj_step(model, data)
    started = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return (time.perf_counter() - started) / steps * 1e6


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model", type=Path, nargs="?", help="the model YAML file")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated seconds")
    parser.add_argument("--budget", type=float, default=60.0, help="wall seconds before extrapolating")
    parser.add_argument("--mujoco", action="store_true", help="only time MuJoCo's RK4 on a 2-link chain")
    args = parser.parse_args(argv)
    if args.mujoco:
        figures = {"mujoco_rk4_step_us": mujoco_rk4_step_us()}
    elif args.model is None:
        parser.error("give a model file, or --mujoco")
    else:
        figures = run_baseline(args.model, args.duration, args.budget)
    json.dump(figures, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
