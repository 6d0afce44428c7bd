"""One Dormand–Prince 5(4) step, as real Python pasted into the driver module: the seven stages
(FSAL: the last is the next step's first), the RMS norm of the embedded 4th-order error estimate
scaled by ``atol + rtol max(|x|, |x_new|)`` (Hairer–Nørsett–Wanner I, eq. 4.11) and the first step
chosen from the problem (HNW I, II.4), with the coefficients of Table 5.2.
"""

from __future__ import annotations

import math

from ..driver_source import address


def _dopri5_initial_step(rhs, t, x, p, f0, rtol, atol, h_max, x1, f1):
    """Starting step from the sizes of x, f and an estimate of f' (HNW I, II.4, "Starting step size")."""
    n = x.shape[0]
    dnf = 0.0
    dny = 0.0
    for i in range(n):
        sk = atol + rtol * abs(x[i])
        dnf += (f0[i] / sk) ** 2
        dny += (x[i] / sk) ** 2
    h = 1e-6 if dnf <= 1e-10 or dny <= 1e-10 else 0.01 * math.sqrt(dny / dnf)
    h = min(h, h_max)
    for i in range(n):
        x1[i] = x[i] + h * f0[i]
    if rhs(t + h, address(x1), address(p), address(f1)) != 0:
        return h
    der2 = 0.0
    for i in range(n):
        sk = atol + rtol * abs(x[i])
        der2 += ((f1[i] - f0[i]) / sk) ** 2
    der12 = max(math.sqrt(der2) / h, math.sqrt(dnf))
    if not math.isfinite(der12):
        return h
    h1 = max(1e-6, h * 1e-3) if der12 <= 1e-15 else (0.01 / der12) ** 0.2
    return min(100.0 * h, h1, h_max)


def _dopri5_stages(rhs, t, x, p, h, k1, k2, k3, k4, k5, k6, k7, stage, x_new):
    """Stages 2..7 from k1 = f(t, x); x_new is the 5th-order solution, k7 = f(t + h, x_new) (FSAL)."""
    n = x.shape[0]
    for i in range(n):
        stage[i] = x[i] + h * (1.0 / 5.0) * k1[i]
    code = rhs(t + h / 5.0, address(stage), address(p), address(k2))
    if code != 0:
        return code
    for i in range(n):
        stage[i] = x[i] + h * (3.0 / 40.0 * k1[i] + 9.0 / 40.0 * k2[i])
    code = rhs(t + 3.0 * h / 10.0, address(stage), address(p), address(k3))
    if code != 0:
        return code
    for i in range(n):
        stage[i] = x[i] + h * (44.0 / 45.0 * k1[i] - 56.0 / 15.0 * k2[i] + 32.0 / 9.0 * k3[i])
    code = rhs(t + 4.0 * h / 5.0, address(stage), address(p), address(k4))
    if code != 0:
        return code
    for i in range(n):
        stage[i] = x[i] + h * (
            19372.0 / 6561.0 * k1[i] - 25360.0 / 2187.0 * k2[i] + 64448.0 / 6561.0 * k3[i] - 212.0 / 729.0 * k4[i]
        )
    code = rhs(t + 8.0 * h / 9.0, address(stage), address(p), address(k5))
    if code != 0:
        return code
    for i in range(n):
        stage[i] = x[i] + h * (
            9017.0 / 3168.0 * k1[i]
            - 355.0 / 33.0 * k2[i]
            + 46732.0 / 5247.0 * k3[i]
            + 49.0 / 176.0 * k4[i]
            - 5103.0 / 18656.0 * k5[i]
        )
    code = rhs(t + h, address(stage), address(p), address(k6))
    if code != 0:
        return code
    for i in range(n):
        x_new[i] = x[i] + h * (
            35.0 / 384.0 * k1[i]
            + 500.0 / 1113.0 * k3[i]
            + 125.0 / 192.0 * k4[i]
            - 2187.0 / 6784.0 * k5[i]
            + 11.0 / 84.0 * k6[i]
        )
    return rhs(t + h, address(x_new), address(p), address(k7))


def _dopri5_error(h, x, x_new, k1, k3, k4, k5, k6, k7, rtol, atol):
    """RMS of the embedded error estimate scaled by atol + rtol max(|x|, |x_new|) (HNW I, eq. 4.11)."""
    n = x.shape[0]
    total = 0.0
    for i in range(n):
        estimate = h * (
            71.0 / 57600.0 * k1[i]
            - 71.0 / 16695.0 * k3[i]
            + 71.0 / 1920.0 * k4[i]
            - 17253.0 / 339200.0 * k5[i]
            + 22.0 / 525.0 * k6[i]
            - 1.0 / 40.0 * k7[i]
        )
        sk = atol + rtol * max(abs(x[i]), abs(x_new[i]))
        total += (estimate / sk) ** 2
    return math.sqrt(total / max(n, 1))
