"""Write the n-link pendulum as a mechc model: n point masses on massless rods in a plane.

Each angle ``thetaK`` is measured from the downward vertical; T and V are written as
energy functions through named definitions of each bob's position and velocity.

    python benchmarks/n_link_pendulum.py 12 > /tmp/pendulum_12.yaml
"""

from __future__ import annotations

import sys


def n_link_pendulum_yaml(n: int, *, duration: float = 10.0, dt: float = 0.001) -> str:
    """The YAML text of an n-link pendulum model (rk4 at ``dt`` by default)."""
    if n < 1:
        raise ValueError(f"n must be at least 1, got {n}")
    lines = [
        "mechc: 1",
        f"name: n_link_pendulum_{n}",
        f"description: {n} point masses on massless rods in the vertical plane (benchmark model).",
        "parameters:",
        "  g: {value: 9.81, unit: m/s^2}",
    ]
    lines += [f"  m{k}: {{value: 1.0, unit: kg}}" for k in range(1, n + 1)]
    lines += [f"  l{k}: {{value: {1.0 / n:.6g}, unit: m}}" for k in range(1, n + 1)]
    lines.append("coordinates:")
    lines += [f"  theta{k}: {{initial: {0.3 + 0.05 * k:.3f}, rate: 0.0, unit: rad}}" for k in range(1, n + 1)]
    lines.append("definitions:")
    for k in range(1, n + 1):
        previous = k - 1
        x = f"l{k}*sin(theta{k})" if k == 1 else f"x{previous} + l{k}*sin(theta{k})"
        y = f"-l{k}*cos(theta{k})" if k == 1 else f"y{previous} - l{k}*cos(theta{k})"
        vx = f"l{k}*cos(theta{k})*theta{k}_dot"
        vy = f"l{k}*sin(theta{k})*theta{k}_dot"
        if k > 1:
            vx, vy = f"vx{previous} + {vx}", f"vy{previous} + {vy}"
        lines += [f"  x{k}: {x}", f"  y{k}: {y}", f"  vx{k}: {vx}", f"  vy{k}: {vy}"]
    kinetic = " + ".join(f"0.5*m{k}*(vx{k}**2 + vy{k}**2)" for k in range(1, n + 1))
    potential = " + ".join(f"m{k}*g*y{k}" for k in range(1, n + 1))
    lines += ["lagrangian:", f"  kinetic: {kinetic}", f"  potential: {potential}"]
    lines += ["outputs:", f"  tip_x: x{n}", f"  tip_y: y{n}"]
    lines += ["simulate:", f"  duration: {duration}", f"  dt: {dt}", "  integrator: rk4", f"  step: {dt}"]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.stdout.write(n_link_pendulum_yaml(int(sys.argv[1]) if len(sys.argv) > 1 else 5))
