"""Derivatives of the forward dynamics, d q̈ / d(q, v), on the n-link rod chain, side by side.

    python benchmarks/linearize.py                 # n = 2, 10, 20, 50 (long: mechc's cold compile at n = 50)
    python benchmarks/linearize.py --n 2,10        # other sizes
    python benchmarks/linearize.py --json out.json

The chain is ``n_link_bodies.py``'s (point masses on massless rods, revolute joints about z,
relative angles, gravity along -y), at the state q = (0.35, 0.05, ...), v = (0.1, -0.2, 0.1, ...).
Columns, CPU µs per Jacobian (least of 5 repetitions of a timed loop):

- *Pinocchio*: ``pin.computeABADerivatives`` through its Python binding (per call, so it
  includes the binding's call overhead, measured alone as *pin call*: ``pin.aba`` at n = 1).
- *mechc exact*: the generated Jacobian kernel (``mechc.linearize``), position and velocity
  columns, as machine code from ``linearize/jacobian_ir.py`` (column blocks as SIMD lanes); *from
  Python* is a ctypes call, *in numba* the same kernel called in a numba loop (no Python per call).
- *mechc FD*: a central finite difference of mechc's compiled ``rhs`` inside numba (4n rhs calls).
- *MuJoCo FD*: ``mujoco.mjd_transitionFD`` (centred, Euler integrator: it refuses RK4; it differentiates the discrete step, so the
  figure is its cost, not an agreement check) on the same chain.
- *sympy*: ``sympy.physics.mechanics`` ``LagrangesMethod(...).to_linearizer().linearize()`` once,
  in a subprocess with a time budget (skipped above the first n that exceeds it).

Agreement: max |J_mechc − J_pin| / max |J_pin|. Cold figures: CPU seconds of deriving + generating
the Jacobian module and of numba compiling it (once per model, cached). Also the wall time of
``mechc linearize`` on the chain (cold: an empty cache directory; warm: the same again).
"""

from __future__ import annotations

import ctypes
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

from n_link_bodies import n_link_bodies_yaml  # noqa: E402

SYMPY_BUDGET_S = 240.0


def state(n: int) -> tuple[np.ndarray, np.ndarray]:
    q = np.full(n, 0.05)
    q[0] = 0.35
    v = np.array([(0.1, -0.2)[k % 2] if k % 3 else 0.1 for k in range(n)])
    return q, v


def best_us(call, repetitions: int) -> float:
    best = float("inf")
    for _ in range(5):
        started = time.process_time()  # CPU time: the machine is shared
        for _ in range(repetitions):
            call()
        best = min(best, (time.process_time() - started) / repetitions)
    return best * 1e6


def pinocchio_chain(n: int):
    import pinocchio as pin

    model = pin.Model()
    parent, l = 0, 1.0 / n
    for k in range(n):
        placement = pin.SE3(np.eye(3), np.array([0.0, -l if k else 0.0, 0.0]))
        joint = model.addJoint(parent, pin.JointModelRZ(), placement, f"theta{k + 1}")
        model.appendBodyToJoint(joint, pin.Inertia(1.0, np.array([0.0, -l, 0.0]), np.zeros((3, 3))), pin.SE3.Identity())
        parent = joint
    model.gravity.linear = np.array([0.0, -9.81, 0.0])
    return model


def measure_pinocchio(n: int, q, v, repetitions: int) -> dict:
    import pinocchio as pin

    model = pinocchio_chain(n)
    data = model.createData()
    tau = np.zeros(n)
    pin.computeABADerivatives(model, data, q, v, tau)
    jacobian = np.hstack([data.ddq_dq, data.ddq_dv]).copy()
    us = best_us(lambda: pin.computeABADerivatives(model, data, q, v, tau), repetitions)
    one = pinocchio_chain(1)
    one_data = one.createData()
    z = np.zeros(1)
    call = best_us(lambda: pin.aba(one, one_data, z, z, z), repetitions)
    return {"pin_us": us, "pin_call_us": call, "jacobian": jacobian, "ddq": pin.aba(model, data, q, v, tau).copy()}


def measure_mechc(n: int, q, v, repetitions: int, cache: Path) -> dict:
    import numba

    from mechc.codegen.object_cache import first_class
    from mechc.linearize.jacobian_native import signature
    from mechc.linearize.jacobian_module import jacobian_kernel
    from mechc.linearize.linearisation import extended_parameters
    from mechc.pipeline import compile_model
    from mechc.schema import validate
    from mechc.source import load_source_text

    model = validate(load_source_text(n_link_bodies_yaml(n), file=f"n_link_bodies_{n}.yaml"))
    compiled = compile_model(model, cache_dir=cache)
    cpu = time.process_time()
    kernel = jacobian_kernel(model, cache_dir=cache)
    generate_cpu = time.process_time() - cpu
    x = np.concatenate([q, v])
    p = extended_parameters(compiled, kernel)
    cpu = time.process_time()
    code, value, full = kernel.evaluate(0.0, x, p, ("positions", "velocities"))
    compile_cpu = time.process_time() - cpu
    assert code == 0
    jacobian = full[n : 2 * n, : 2 * n].copy()
    module = kernel.module
    value = np.empty(module.N_ROW)
    out = np.zeros((module.N_ROW, module.N_STATE + module.N_PARAM))
    native = kernel.native  # machine code from linearize/jacobian_ir.py (pointer arguments), or None: numba's
    if native is not None:
        wanted = np.array([name in ("positions", "velocities") for name in kernel.groups], dtype=np.float64)
        pointers = [a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for a in (x, p, wanted, value, out)]
        from_python = best_us(lambda: native.ctypes(0.0, *pointers), repetitions)
        jacobian_kernel = first_class(native, signature())

        @numba.njit
        def loop(count, x, p, wanted, value, out):
            for _ in range(count):
                jacobian_kernel(0.0, x.ctypes, p.ctypes, wanted.ctypes, value.ctypes, out.ctypes)
    else:
        wanted = np.array([name in ("positions", "velocities") for name in kernel.groups], dtype=np.int64)
        function = module.jacobian
        from_python = best_us(lambda: function(0.0, x, p, wanted, value, out), repetitions)

        @numba.njit
        def loop(count, x, p, wanted, value, out):
            for _ in range(count):
                function(0.0, x, p, wanted, value, out)

    loop(1, x, p, wanted, value, out)
    count = repetitions * 10
    in_numba = best_us(lambda: loop(count, x, p, wanted, value, out), 1) / count

    rhs = compiled.kernels.native("rhs")
    n_rates = compiled.kernels.n_rates

    @numba.njit
    def central_difference(count, x, p, out):
        m = x.shape[0]
        up, down = np.empty(n_rates), np.empty(n_rates)
        shifted = x.copy()
        for _ in range(count):
            for j in range(m):
                h = 1e-6 * max(1.0, abs(x[j]))
                shifted[j] = x[j] + h
                rhs(0.0, shifted.ctypes, p.ctypes, up.ctypes)
                shifted[j] = x[j] - h
                rhs(0.0, shifted.ctypes, p.ctypes, down.ctypes)
                shifted[j] = x[j]
                for i in range(m):
                    out[i, j] = (up[i] - down[i]) / (2.0 * h)

    p_model = np.ascontiguousarray(compiled.parameter_defaults)
    fd = np.empty((2 * n, 2 * n))
    central_difference(1, x, p_model, fd)
    fd_us = best_us(lambda: central_difference(count, x, p_model, fd), 1) / count
    return {
        "generate_cpu_s": generate_cpu, "compile_cpu_s": compile_cpu, "exact_python_us": from_python,
        "exact_numba_us": in_numba, "fd_numba_us": fd_us, "jacobian": jacobian, "fd": fd[n:, :].copy(),
        "ddq": value[n : 2 * n].copy(),
    }  # fmt: skip


def measure_mujoco(n: int, q, v, repetitions: int) -> float | None:
    try:
        import mujoco
    except ImportError:
        return None
    l = 1.0 / n
    body = ""
    for k in range(n):
        body += (f'<body pos="0 {-l if k else 0} 0"><joint type="hinge" axis="0 0 1"/>'
                 f'<geom type="sphere" size="0.01" pos="0 {-l} 0" mass="1"/>')  # fmt: skip
    body += "</body>" * n
    xml = ('<mujoco><option timestep="0.001" gravity="0 -9.81 0"><flag contact="disable"/>'
           f"</option><worldbody>{body}</worldbody></mujoco>")  # fmt: skip
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:] = q, v
    A = np.zeros((2 * n, 2 * n))
    return best_us(lambda: mujoco.mjd_transitionFD(model, data, 1e-6, True, A, None, None, None), repetitions)


SYMPY_SCRIPT = r"""
import sys, time
import sympy as sm
import sympy.physics.mechanics as me
n = int(sys.argv[1])
q = me.dynamicsymbols(f"q1:{n + 1}")
u = me.dynamicsymbols(f"q1:{n + 1}", 1)
l, g = 1.0 / n, sm.Rational(981, 100)
t = me.dynamicsymbols._t
phi, x, y, T, V = 0, 0, 0, 0, 0
for k in range(n):
    phi += q[k]
    x += l * sm.sin(phi)
    y -= l * sm.cos(phi)
    T += sm.Rational(1, 2) * (sm.diff(x, t) ** 2 + sm.diff(y, t) ** 2)
    V += g * y
started = time.perf_counter()
method = me.LagrangesMethod(T - V, q)
method.form_lagranges_equations()
linearizer = method.to_linearizer(q_ind=q, qd_ind=u)
point = {**{qk: (0.35 if k == 0 else 0.05) for k, qk in enumerate(q)}, **{uk: 0.0 for uk in u}}
A = linearizer.linearize(op_point=point, A_and_B=True, simplify=False)[0]
print(time.perf_counter() - started)
"""


def measure_sympy(n: int) -> float | None:
    try:
        done = subprocess.run([sys.executable, "-c", SYMPY_SCRIPT, str(n)], capture_output=True, text=True,
                              timeout=SYMPY_BUDGET_S, check=True)  # fmt: skip
    except subprocess.TimeoutExpired:
        return None
    return float(done.stdout.strip().splitlines()[-1])


def cli_wall(n: int, work: Path) -> tuple[float, float]:
    path = work / f"n_link_bodies_{n}.yaml"
    path.write_text(n_link_bodies_yaml(n), encoding="utf-8")
    env = {**os.environ, "MECHC_CACHE_DIR": str(work / f"cli_cache_{n}"), "PYTHONPATH": str(HERE.parent)}
    times = []
    for _ in range(2):
        started = time.perf_counter()
        subprocess.run([sys.executable, "-m", "mechc", "linearize", str(path)], env=env, check=True, capture_output=True)
        times.append(time.perf_counter() - started)
    return times[0], times[1]


def main(argv: list[str]) -> None:
    sizes = [2, 10, 20, 50]
    if "--n" in argv:
        sizes = [int(s) for s in argv[argv.index("--n") + 1].split(",")]
    load = os.getloadavg()[0]
    rows, sympy_open = [], True
    with tempfile.TemporaryDirectory() as scratch:
        work = Path(scratch)
        for n in sizes:
            q, v = state(n)
            repetitions = max(20, 40000 // (n * n))
            print(f"n = {n} ...", file=sys.stderr, flush=True)
            pin_row = measure_pinocchio(n, q, v, repetitions)
            mechc_row = measure_mechc(n, q, v, repetitions, work / f"cache_{n}")
            scale = np.abs(pin_row["jacobian"]).max()
            row = {
                "n": n, **{k: v for k, v in pin_row.items() if k not in ("jacobian", "ddq")},
                **{k: v for k, v in mechc_row.items() if k not in ("jacobian", "fd", "ddq")},
                "agreement": float(np.abs(mechc_row["jacobian"] - pin_row["jacobian"]).max() / scale),
                "fd_agreement": float(np.abs(mechc_row["fd"] - pin_row["jacobian"]).max() / scale),
                "ddq_agreement": float(np.abs(mechc_row["ddq"] - pin_row["ddq"]).max() / np.abs(pin_row["ddq"]).max()),
                "mujoco_fd_us": measure_mujoco(n, q, v, repetitions),
                "sympy_s": measure_sympy(n) if sympy_open else None,
            }  # fmt: skip
            sympy_open = sympy_open and row["sympy_s"] is not None
            rows.append(row)
            print(json.dumps(row), file=sys.stderr, flush=True)
        cold, warm = cli_wall(10, work)
    print(f"d qdd / d(q, v) on the n-link chain, us per Jacobian (load average {load:.1f} at the start)")
    print(f"{'n':>3} {'Pinocchio':>10} {'pin call':>9} {'mechc exact':>12} {'in numba':>9} {'mechc FD':>9} "
          f"{'MuJoCo FD':>10} {'sympy s':>9} {'|mechc-pin|':>12} {'gen CPU s':>10} {'JIT CPU s':>10}")  # fmt: skip
    for r in rows:
        mujoco_text = f"{r['mujoco_fd_us']:.2f}" if r["mujoco_fd_us"] is not None else "-"
        sympy_text = f"{r['sympy_s']:.1f}" if r["sympy_s"] is not None else f">{SYMPY_BUDGET_S:.0f}"
        print(f"{r['n']:>3} {r['pin_us']:>10.2f} {r['pin_call_us']:>9.2f} {r['exact_python_us']:>12.2f} "
              f"{r['exact_numba_us']:>9.2f} {r['fd_numba_us']:>9.2f} {mujoco_text:>10} {sympy_text:>9} "
              f"{r['agreement']:>12.1e} {r['generate_cpu_s']:>10.2f} {r['compile_cpu_s']:>10.2f}")  # fmt: skip
    print(f"mechc linearize on the n = 10 chain: cold {cold:.1f} s, warm {warm:.2f} s (wall)")
    if "--json" in argv:
        Path(argv[argv.index("--json") + 1]).write_text(json.dumps({"rows": rows, "cli": [cold, warm]}, indent=2))


if __name__ == "__main__":
    main(sys.argv[1:])
