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


if __name__ == "__main__" and "--yaml" in sys.argv:
    sys.stdout.write(n_link_bodies_yaml(int(sys.argv[-1])))
