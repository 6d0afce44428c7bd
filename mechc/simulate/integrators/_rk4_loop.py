"""The classic Runge–Kutta loop, as real Python that is pasted into generated modules.

``rhs``, ``events``, ``N_STATE`` and ``N_EVENT`` are the generated module's globals
(see :mod:`mechc.simulate.loop_source`); the helpers are pasted under the names
they are imported as here.
"""

from __future__ import annotations

import numpy as np

from ..loop_source import N_EVENT, N_STATE, events, project, rhs
from ._events import failure_status as _rk4_failure_status
from ._events import first_crossing as _rk4_first_crossing
from ._events import first_non_finite as _rk4_first_non_finite
from ._events import interrupted as _rk4_interrupted
from ._events import write_info as _rk4_write_info
from ._events import write_row as _rk4_write_row


def _rk4_step(t, x, p, h, k1, k2, k3, k4, stage, x_new):
    """One classic RK4 step (Hairer–Nørsett–Wanner I, Table 1.2); returns rhs's code."""
    code = rhs(t, x, p, k1)
    if code != 0:
        return code
    for i in range(N_STATE):
        stage[i] = x[i] + 0.5 * h * k1[i]
    code = rhs(t + 0.5 * h, stage, p, k2)
    if code != 0:
        return code
    for i in range(N_STATE):
        stage[i] = x[i] + 0.5 * h * k2[i]
    code = rhs(t + 0.5 * h, stage, p, k3)
    if code != 0:
        return code
    for i in range(N_STATE):
        stage[i] = x[i] + h * k3[i]
    code = rhs(t + h, stage, p, k4)
    if code != 0:
        return code
    for i in range(N_STATE):
        x_new[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    return 0


def rk4_loop(x0, p, t_out, h, max_steps, event_dir, xs, ts, info, projection, interrupt):
    """Fixed-step RK4 from t_out[0] to t_out[-1], landing exactly on every output time.

    ``projection`` != 0 moves every step's end back onto the constraints (``project``);
    ``interrupt[0]`` != 0, set by another thread, ends the run (code 9) before the next step.
    """
    n_out = t_out.shape[0]
    x = x0.copy()
    x_new = np.empty(N_STATE)
    x_try = np.empty(N_STATE)
    k1 = np.empty(N_STATE)
    k2 = np.empty(N_STATE)
    k3 = np.empty(N_STATE)
    k4 = np.empty(N_STATE)
    stage = np.zeros(N_STATE)  # the input of a failing stage (see failure_status)
    g_old = np.empty(N_EVENT)
    g_new = np.empty(N_EVENT)
    g_try = np.empty(N_EVENT)
    t = t_out[0]
    rows = _rk4_write_row(ts, xs, 0, t, x)
    status = 0
    steps = 0
    event_index = -1
    bad_variable = -1
    step = 0.0
    if N_EVENT > 0:
        events(t, x, p, g_old)
    next_out = 1
    while next_out < n_out:
        if steps >= max_steps:
            status = 2
            break
        if _rk4_interrupted(interrupt):
            status = 9
            break
        target = t_out[next_out]
        step = h
        # A step that would end within a millionth of h of the output time (or past it)
        # ends on it exactly, so rounding in t never leaves a sliver of a step.
        landing = t + h * (1.0 + 1e-6) >= target
        if landing:
            step = target - t
        code = _rk4_step(t, x, p, step, k1, k2, k3, k4, stage, x_new)
        steps += 1
        if code != 0:
            status = _rk4_failure_status(code, stage)
            break
        bad_variable = _rk4_first_non_finite(x_new)
        if bad_variable >= 0:
            status = 3
            break
        t_new = target if landing else t + step
        if projection != 0:
            code = project(t_new, x_new, p)
            if code != 0:
                status = _rk4_failure_status(code, x_new)
                break
        if N_EVENT > 0:
            events(t_new, x_new, p, g_new)
            event_index = _rk4_first_crossing(g_old, g_new, event_dir)
            if event_index >= 0:
                # Bisect on the fraction theta of the step, each trial a fresh RK4 step of
                # theta*step from the step's start, until t is known to ~1e-13 relative.
                lo = 0.0
                hi = 1.0
                for _ in range(200):
                    if (hi - lo) * step <= 1e-13 * max(abs(t_new), step):
                        break
                    mid = 0.5 * (lo + hi)
                    code = _rk4_step(t, x, p, mid * step, k1, k2, k3, k4, stage, x_try)
                    crossed = False
                    if code == 0:
                        events(t + mid * step, x_try, p, g_try)
                        crossed = _rk4_first_crossing(g_old, g_try, event_dir) >= 0
                    if crossed:
                        hi = mid
                    else:
                        lo = mid
                if hi < 1.0:
                    _rk4_step(t, x, p, hi * step, k1, k2, k3, k4, stage, x_new)
                    t_new = t + hi * step
                    events(t_new, x_new, p, g_new)
                    event_index = max(_rk4_first_crossing(g_old, g_new, event_dir), 0)
                t = t_new
                x[:] = x_new
                rows = _rk4_write_row(ts, xs, rows, t, x)
                status = 1
                break
            g_old[:] = g_new
        t = t_new
        x[:] = x_new
        if landing:
            rows = _rk4_write_row(ts, xs, rows, t, x)
            next_out += 1
    if status != 0 and status != 1 and t > ts[rows - 1]:
        # A failure keeps everything computed so far: the last good state ends the rows.
        rows = _rk4_write_row(ts, xs, rows, t, x)
    _rk4_write_info(info, status, rows, steps, 0, event_index, bad_variable, t, step)
