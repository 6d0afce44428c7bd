"""The classic Runge–Kutta step, as real Python pasted into the driver module.

It runs inside the fixed-step driver (:mod:`._fixed_step_driver`), which calls every
fixed-step method's step with the same arguments; ``rhs`` is the model's right-hand
side, a first-class function called with pointers (``address``).
"""

from __future__ import annotations

from ..driver_source import address


def rk4_step(rhs, gradient, structure, t, x, p, h, tol, n_coordinate, W, A, S, x_new, known):
    """One classic RK4 step (Hairer–Nørsett–Wanner I, Table 1.2); returns rhs's code.

    Work rows ``W[0..4]`` = k1, k2, k3, k4, stage; ``known`` says that ``W[0]`` holds
    k1 = f(t, x) already (the rates of a stored row), so it is not evaluated again.
    """
    n = x.shape[0]
    k1 = W[0]
    k2 = W[1]
    k3 = W[2]
    k4 = W[3]
    stage = W[4]
    if not known:
        code = rhs(t, address(x), address(p), address(k1))
        if code != 0:
            return code
    for i in range(n):
        stage[i] = x[i] + 0.5 * h * k1[i]
    code = rhs(t + 0.5 * h, address(stage), address(p), address(k2))
    if code != 0:
        return code
    for i in range(n):
        stage[i] = x[i] + 0.5 * h * k2[i]
    code = rhs(t + 0.5 * h, address(stage), address(p), address(k3))
    if code != 0:
        return code
    for i in range(n):
        stage[i] = x[i] + h * k3[i]
    code = rhs(t + h, address(stage), address(p), address(k4))
    if code != 0:
        return code
    for i in range(n):
        x_new[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    return 0
