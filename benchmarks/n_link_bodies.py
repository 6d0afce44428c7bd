"""The n-link pendulum built from bodies, and its benchmark table.

Link k is a point mass m_k at the end of a massless rod of length l_k, hanging from
the end of link k-1 on a revolute joint about z; ``thetaK`` is the angle of link k
relative to link k-1 (link 1 from the downward vertical), gravity along -y. The same
system as ``n_link_pendulum.py`` (absolute angles, hand-written T and V).

    python benchmarks/n_link_bodies.py --yaml 12 > /tmp/bodies_12.yaml
    python benchmarks/n_link_bodies.py            # the table for n = 2, 5, 10, 12, 20
    python benchmarks/n_link_bodies.py --mujoco   # also MuJoCo's RK4 on the same chains
"""

from __future__ import annotations

import sys


def n_link_bodies_yaml(n: int, *, duration: float = 10.0, dt: float = 0.001) -> str:
    """The YAML text of an n-link pendulum built from bodies (rk4 at ``dt``)."""
    if n < 1:
        raise ValueError(f"n must be at least 1, got {n}")
    lines = [
        "mechc: 1",
        f"name: n_link_bodies_{n}",
        f"description: {n} point masses on massless rods built from bodies (benchmark model).",
        "parameters:",
        "  g: {value: 9.81, unit: m/s^2}",
    ]
    lines += [f"  m{k}: {{value: 1.0, unit: kg}}" for k in range(1, n + 1)]
    lines += [f"  l{k}: {{value: {1.0 / n:.6g}, unit: m}}" for k in range(1, n + 1)]
    lines.append("coordinates:")
    lines += [f"  theta{k}: {{initial: {0.3 + 0.05 * k if k == 1 else 0.05:.3f}, rate: 0.0, unit: rad}}"
              for k in range(1, n + 1)]  # fmt: skip
    lines.append("bodies:")
    for k in range(1, n + 1):
        lines += [
            f"  link{k}:",
            f"    parent: {'world' if k == 1 else f'link{k - 1}'}",
            f"    joint: {{type: revolute, axis: [0, 0, 1], coordinate: theta{k}}}",
        ]
        if k > 1:
            lines.append(f"    offset: [0, -l{k - 1}, 0]")
        lines += [f"    mass: m{k}", f"    centre_of_mass: [0, -l{k}, 0]", "    shape: {type: point}"]
    lines.append("gravity: [0, -g, 0]")
    lines += ["points:", f"  tip: {{body: link{n}, position: [0, -l{n}, 0]}}"]
    lines += ["simulate:", f"  duration: {duration}", f"  dt: {dt}", "  integrator: rk4", f"  step: {dt}"]
    return "\n".join(lines) + "\n"


def _measure(n: int, workdir) -> dict:
    """Cold derivation + source, numba compile, µs per RK4 step (the loop alone, best of 3) and
    wall time of the whole 10 s run (loop + observed quantities at every row)."""
    import subprocess
    import time
    from pathlib import Path

    path = Path(workdir) / f"n_link_bodies_{n}.yaml"
    path.write_text(n_link_bodies_yaml(n))
    cache = Path(workdir) / f"cache_{n}"
    script = f"""
import time, json, numpy as np
t0 = time.perf_counter()
from mechc.pipeline import load_model, derive_model
from mechc.codegen.generate import module_source, generate
model = load_model({str(path)!r}); eom = derive_model(model); module_source(eom, "x")
t1 = time.perf_counter()
from pathlib import Path
compiled = generate(eom, model, cache_dir=Path({str(cache)!r}))
from mechc.simulate import RK4
c0 = time.perf_counter(); compiled.simulate(duration=0.01); c1 = time.perf_counter()
w0 = time.perf_counter(); run = compiled.simulate(); w1 = time.perf_counter()
# The RK4 loop alone (as benchmarks/run.py measures it): the 10 s run without the observed quantities.
from mechc.simulate.run import output_times
x0, p = compiled.initial_state.copy(), compiled.parameters()
dirs = np.asarray(compiled.event_directions, dtype=np.int64)
t_out = output_times(10.0, 1e-3)
loop = min(
    (lambda s: (RK4(step=1e-3).run(compiled.kernels, x0, p, t_out, 10**8, dirs), time.perf_counter() - s)[1])(time.perf_counter())
    for _ in range(3)
)
print(json.dumps(dict(derive=t1 - t0, compile=c1 - c0, wall=w1 - w0, steps=run.steps, loop=loop)))
"""
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True,
                         cwd=Path(__file__).resolve().parent.parent)  # fmt: skip
    import json

    row = json.loads(out.stdout.strip().splitlines()[-1])
    row["us_per_step"] = 1e6 * row["loop"] / row["steps"]
    return row


def _mujoco_us_per_step(n: int, *, contacts: bool) -> float | None:
    """MuJoCo's RK4 (h = 1e-3) on the same chain: hinges about z, unit masses (spheres of radius
    1 cm) at the link ends, gravity along -y. The steps run inside MuJoCo (``nstep``), best of 3;
    ``contacts=False`` skips collision detection, which the mechc model does not have."""
    try:
        import mujoco
    except ImportError:
        return None
    import time

    l = 1.0 / n
    body = ""
    for k in range(n):
        body += f'<body pos="0 {-l if k else 0} 0"><joint type="hinge" axis="0 0 1"/>' \
                f'<geom type="sphere" size="0.01" pos="0 {-l} 0" mass="1"/>'
    body += "</body>" * n
    flag = "" if contacts else '<flag contact="disable"/>'
    xml = (f'<mujoco><option timestep="0.001" integrator="RK4" gravity="0 -9.81 0">{flag}</option>'
           f"<worldbody>{body}</worldbody></mujoco>")  # fmt: skip
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.qpos[0], data.qpos[1:] = 0.35, 0.05
    steps, best = 10_000, float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        mujoco.mj_step(model, data, nstep=steps)
        best = min(best, time.perf_counter() - t0)
    return 1e6 * best / steps


def main(sizes=(2, 5, 10, 12, 20)) -> None:  # 12: the core issue's derivation target
    import tempfile

    targets = {2: 0.9, 5: 1.3, 10: 1.9}
    source_targets = {12: 3.0, 20: 8.0}
    print("n-link pendulum from bodies (rk4, h = 1e-3, 10 s)")
    header = f"{'n':>3} {'derive+source s':>16} {'compile s':>10} {'us/RK4 step':>12} {'target':>7} {'10 s wall s':>12}"
    with_mujoco = "--mujoco" in sys.argv
    if with_mujoco:
        import mujoco

        print(f"MuJoCo {mujoco.__version__}: us per RK4 step with its default collision detection, and without;"
              " ratio = MuJoCo without contacts / mechc")  # fmt: skip
    print(header + (f" {'MuJoCo us':>10} {'no contact':>10} {'ratio':>6}" if with_mujoco else ""))
    with tempfile.TemporaryDirectory() as workdir:
        for n in sizes:
            row = _measure(n, workdir)
            target = targets.get(n)
            line = (f"{n:>3} {row['derive']:>11.2f} {'(<=' + str(source_targets[n]) + ')' if n in source_targets else '':>4} "
                    f"{row['compile']:>10.2f} {row['us_per_step']:>12.2f} {target if target else '-':>7} {row['wall']:>12.3f}")
            if with_mujoco:
                mj, bare = _mujoco_us_per_step(n, contacts=True), _mujoco_us_per_step(n, contacts=False)
                line += f" {mj:>10.2f} {bare:>10.2f} {bare / row['us_per_step']:>5.1f}x"
            print(line, flush=True)


if __name__ == "__main__":
    if "--yaml" in sys.argv:
        sys.stdout.write(n_link_bodies_yaml(int(sys.argv[-1])))
    else:
        main()
