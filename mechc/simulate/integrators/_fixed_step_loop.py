"""A fixed-step loop and a simplified Newton solve shared by the structure-preserving methods.

The loop is the RK4 loop's (land on every output time, bisect a stop condition with
fresh partial steps) around a step function ``_fs_step``; each integrator pastes it
with its own step and prefix (see :func:`fixed_step_loop_source`), so several of
them live in one generated module.

The implicit methods solve G(y) = 0 for the new state with a simplified Newton
iteration (Hairer–Wanner II, IV.8): the matrix I − (h/2) ∂f/∂x(t, x) is formed once per
step from a forward-difference Jacobian of ``rhs`` (step √ε·max(1, |x_j|), relative
accuracy ~1e-8, which only slows convergence, never moves its fixed point) and
factorised by the module's ``_solve_general``; the iteration stops when the update is
below ``tol``·(1 + max|y|), and returns code 8 after ``NEWTON_MAX_ITERATIONS``.
"""

from __future__ import annotations

import math
import re

import numpy as np

from ..loop_source import N_EVENT, N_STATE, _solve_general, events, njit_source, rhs
from ._events import SHARED_HELPERS, prefixed_names
from ._events import failure_status as _fs_failure_status
from ._events import first_crossing as _fs_first_crossing
from ._events import first_non_finite as _fs_first_non_finite
from ._events import interrupted as _fs_interrupted
from ._events import write_info as _fs_write_info
from ._events import write_row as _fs_write_row

NEWTON_NOT_CONVERGED = 8
NEWTON_MAX_ITERATIONS = 50


def _fs_step(t, x, p, h, tol, W, A, x_new):  # pragma: no cover - replaced by each integrator's step
    return 0


def newton_matrix(t, x, p, h, f0, x_pert, f_pert, A):
    """A = I − (h/2) ∂f/∂x at (t, x) by forward differences; f0 = f(t, x) on entry. Returns rhs's code."""
    for j in range(N_STATE):
        for i in range(N_STATE):
            x_pert[i] = x[i]
        delta = 1.4901161193847656e-08 * max(1.0, abs(x[j]))
        x_pert[j] = x[j] + delta
        code = rhs(t, x_pert, p, f_pert)
        if code != 0:
            return code
        for i in range(N_STATE):
            A[i, j] = -0.5 * h * (f_pert[i] - f0[i]) / delta
        A[j, j] += 1.0
    return 0


def newton_update(A, residual, work_matrix, y, tol):
    """y −= A⁻¹ residual (A copied into work_matrix first); returns 0 when converged, 1 if not yet, else a code."""
    for i in range(N_STATE):
        for j in range(N_STATE):
            work_matrix[i, j] = A[i, j]
    code = _solve_general(work_matrix, residual)
    if code != 0:
        return code
    size = 0.0
    scale = 1.0
    for i in range(N_STATE):
        y[i] -= residual[i]
        size = max(size, abs(residual[i]))
        scale = max(scale, abs(y[i]))
    if not math.isfinite(size):
        return 3
    return 0 if size <= tol * scale else 1


def fixed_step_loop(x0, p, t_out, h, max_steps, event_dir, xs, ts, info, tol, projection, interrupt):
    """Fixed step h from t_out[0] to t_out[-1], landing exactly on every output time.

    ``projection`` != 0 moves every step's end back onto the constraints (``project``);
    ``interrupt[0]`` != 0, set by another thread, ends the run (code 9) before the next step.
    """
    n_out = t_out.shape[0]
    x = x0.copy()
    x_new = np.zeros(N_STATE)
    x_try = np.empty(N_STATE)
    W = np.zeros((8, N_STATE))  # work rows; a failing stage's input is among them (see failure_status)
    A = np.empty((N_STATE, 3 * N_STATE))  # Newton matrix, its working copy, S = J − R
    g_old = np.empty(N_EVENT)
    g_new = np.empty(N_EVENT)
    g_try = np.empty(N_EVENT)
    t = t_out[0]
    rows = _fs_write_row(ts, xs, 0, t, x)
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
        if _fs_interrupted(interrupt):
            status = 9
            break
        target = t_out[next_out]
        step = h
        landing = t + h * (1.0 + 1e-6) >= target
        if landing:
            step = target - t
        code = _fs_step(t, x, p, step, tol, W, A, x_new)
        steps += 1
        if code != 0:
            status = _fs_failure_status(_fs_failure_status(code, x_new), W.ravel())
            break
        t_new = target if landing else t + step
        if projection != 0:
            code = project(t_new, x_new, p)
            if code != 0:
                status = _fs_failure_status(code, x_new)
                break
        bad_variable = _fs_first_non_finite(x_new)
        if bad_variable >= 0:
            status = 3
            break
        if N_EVENT > 0:
            events(t_new, x_new, p, g_new)
            event_index = _fs_first_crossing(g_old, g_new, event_dir)
            if event_index >= 0:
                lo = 0.0
                hi = 1.0
                for _ in range(200):
                    if (hi - lo) * step <= 1e-13 * max(abs(t_new), step):
                        break
                    mid = 0.5 * (lo + hi)
                    code = _fs_step(t, x, p, mid * step, tol, W, A, x_try)
                    crossed = False
                    if code == 0:
                        events(t + mid * step, x_try, p, g_try)
                        crossed = _fs_first_crossing(g_old, g_try, event_dir) >= 0
                    if crossed:
                        hi = mid
                    else:
                        lo = mid
                if hi < 1.0:
                    _fs_step(t, x, p, hi * step, tol, W, A, x_new)
                    t_new = t + hi * step
                    events(t_new, x_new, p, g_new)
                    event_index = max(_fs_first_crossing(g_old, g_new, event_dir), 0)
                t = t_new
                x[:] = x_new
                rows = _fs_write_row(ts, xs, rows, t, x)
                status = 1
                break
            g_old[:] = g_new
        t = t_new
        x[:] = x_new
        if landing:
            rows = _fs_write_row(ts, xs, rows, t, x)
            next_out += 1
    if status != 0 and status != 1 and t > ts[rows - 1]:
        rows = _fs_write_row(ts, xs, rows, t, x)
    _fs_write_info(info, status, rows, steps, 0, event_index, bad_variable, t, step)


def fixed_step_loop_source(prefix: str, step) -> str:
    """Helpers, ``step`` and the loop, with ``_fs_`` renamed ``_<prefix>_`` and the loop ``<prefix>_loop``."""
    text = njit_source(*SHARED_HELPERS, rename=prefixed_names("fs")) + "\n\n"
    text += njit_source(newton_matrix, newton_update, step, fixed_step_loop, rename={step.__name__: "_fs_step"})
    text = re.sub(r"\b_fs_", f"_{prefix}_", text)
    text = re.sub(r"\bnewton_(matrix|update)\b", rf"_{prefix}_newton_\1", text)
    return re.sub(r"\bfixed_step_loop\b", f"{prefix}_loop", text)


def run_fixed_step(module, loop_name, step, tolerance, x0, p, t_out, max_steps, event_directions, projection=False):
    """Call the pasted loop ``loop_name`` with the arrays in the dtypes it is compiled for."""
    from ._buffers import allocate, loop_arguments, read_result
    from ._interruptible import run_interruptibly

    x0, p, t_out, event_dir = loop_arguments(x0, p, t_out, event_directions)
    xs, ts, info = allocate(t_out, x0.shape[0])
    if step is None:
        step = float(t_out[1] - t_out[0]) if t_out.shape[0] > 1 else 1.0
    loop = getattr(module, loop_name)
    run_interruptibly(loop, x0, p, t_out, float(step), int(max_steps), event_dir, xs, ts, info, float(tolerance),
                      int(projection))  # fmt: skip
    return read_result(xs, ts, info)
