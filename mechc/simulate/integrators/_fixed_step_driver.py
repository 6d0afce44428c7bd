"""The fixed-step driver and the simplified Newton solve of the implicit methods.

One loop for every fixed-step method (land on every output time, bisect a stop
condition with fresh partial steps from the step's start), around a step function
``_fs_step``; the driver module pastes it once per method with that method's step
(:func:`fixed_step_driver_source`), and numba compiles each once, for every model.
Every step takes the same arguments:

    step(rhs, gradient, structure, t, x, p, h, tol, n_coordinate, W, A, S, x_new, known)

with work rows ``W`` (8, n_rates), ``A`` (n, 2n) = [Newton matrix | its working copy],
``S`` (n² + n) = the structure kernel's output, and ``known``: ``W[0]`` holds f(t, x)
already (the rates of the row just stored), so the step need not evaluate it. A step
never overwrites ``W[0]``, so the partial steps of a bisection reuse it too.

The implicit methods solve G(y) = 0 for the new state with a simplified Newton
iteration (Hairer–Wanner II, IV.8): the matrix I − (h/2) ∂f/∂x(t, x) is formed once per
step from a forward-difference Jacobian of ``rhs`` (step √ε·max(1, |x_j|), relative
accuracy ~1e-8, which only slows convergence, never moves its fixed point) and
factorised by ``_solve_general`` (LU with partial pivoting); the iteration stops when the
update is below ``tol``·(1 + max|y|), and returns code 8 after ``NEWTON_MAX_ITERATIONS``.
"""

from __future__ import annotations

import math
import re

import numpy as np

from ..driver_source import address, njit_source
from ._events import (copy_into, failure_status, failure_status_rows, first_crossing, first_non_finite, interrupted,
                      observe_row, write_info, write_row)  # fmt: skip

NEWTON_NOT_CONVERGED = 8
NEWTON_MAX_ITERATIONS = 50


def _fs_step(rhs, gradient, structure, t, x, p, h, tol, n_coordinate, W, A, S, x_new, known):  # pragma: no cover
    return 0  # replaced by each method's step in the pasted text


def _solve_general(A, b):  # pragma: no cover - stand-in: the driver module pastes codegen's LU solve
    return 0


def newton_matrix(rhs, t, x, p, h, f0, x_pert, f_pert, A):
    """A = I − (h/2) ∂f/∂x at (t, x) by forward differences; f0 = f(t, x) on entry. Returns rhs's code."""
    n = x.shape[0]
    for j in range(n):
        for i in range(n):
            x_pert[i] = x[i]
        delta = 1.4901161193847656e-08 * max(1.0, abs(x[j]))
        x_pert[j] = x[j] + delta
        code = rhs(t, address(x_pert), address(p), address(f_pert))
        if code != 0:
            return code
        for i in range(n):
            A[i, j] = -0.5 * h * (f_pert[i] - f0[i]) / delta
        A[j, j] += 1.0
    return 0


def newton_update(A, residual, work_matrix, y, tol):
    """y −= A⁻¹ residual (A copied into work_matrix first); returns 0 when converged, 1 if not yet, else a code."""
    n = y.shape[0]
    for i in range(n):
        for j in range(n):
            work_matrix[i, j] = A[i, j]
    code = _solve_general(work_matrix, residual)
    if code != 0:
        return code
    size = 0.0
    scale = 1.0
    for i in range(n):
        y[i] -= residual[i]
        size = max(size, abs(residual[i]))
        scale = max(scale, abs(y[i]))
    if not math.isfinite(size):
        return 3
    return 0 if size <= tol * scale else 1


def fixed_step_workspace(n, n_rates, n_event):
    """float64 words of the fixed-step driver's scratch ``work``, carved in this order: x, x_new,
    x_try (n each), S (n² + n), g_old, g_new, g_try (n_event each). The work rows W and the
    Newton matrices A are the 2-D arguments ``work_rows`` (8, n_rates) and ``work_matrix`` (n, 2n)."""
    return 3 * n + n * n + n + 3 * n_event


def fixed_step_driver(rhs, events, project, gradient, structure, observe, x0, p, t_out, h, max_steps, event_dir,
                      xs, ts, obs, info, tol, projection, n_rates, n_coordinate, work, work_rows, work_matrix,
                      interrupt):  # fmt: skip
    """Fixed step h from t_out[0] to t_out[-1], landing exactly on every output time.

    Rows (and, when ``obs`` has columns, the observed quantities) at every output time;
    ``projection`` != 0 moves every step's end back onto the constraints (``project``);
    ``interrupt[0]`` != 0, set by another thread, ends the run (code 9) before the next step.
    Every scratch array is a view of ``work`` (zeros, ``fixed_step_workspace`` words), ``work_rows``
    or ``work_matrix`` (zeros): the driver allocates nothing (no copy, no reshape), so its C entry
    point runs without numba's runtime.
    """
    n = x0.shape[0]
    n_event = event_dir.shape[0]
    n_out = t_out.shape[0]
    x = work[0:n]
    for i in range(n):
        x[i] = x0[i]
    x_new = work[n : 2 * n]
    x_try = work[2 * n : 3 * n]
    at = 3 * n
    W = work_rows  # work rows; a failing stage's input is among them (see failure_status)
    A = work_matrix  # Newton matrix and its working copy
    S = work[at : at + n * n + n]  # S = J − R and f of the structure kernel
    at += n * n + n
    g_old = work[at : at + n_event]
    g_new = work[at + n_event : at + 2 * n_event]
    g_try = work[at + 2 * n_event : at + 3 * n_event]
    observing = obs.shape[1] > 0
    t = t_out[0]
    # int(0), not 0: numba would compile a helper for the literal 0 (Literal[int](0)) and again for int64.
    rows = write_row(ts, xs, int(0), t, x)
    known = observing and observe_row(rhs, observe, obs, int(0), t, x, p, W[0])
    status = 0
    steps = 0
    event_index = -1
    bad_variable = -1
    step = 0.0
    if n_event > 0:
        events(t, address(x), address(p), address(g_old))
    next_out = 1
    while next_out < n_out:
        if steps >= max_steps:
            status = 2
            break
        if interrupted(interrupt):
            status = 9
            break
        target = t_out[next_out]
        step = h
        # A step that would end within a millionth of h of the output time (or past it)
        # ends on it exactly, so rounding in t never leaves a sliver of a step.
        landing = t + h * (1.0 + 1e-6) >= target
        if landing:
            step = target - t
        code = _fs_step(rhs, gradient, structure, t, x, p, step, tol, n_coordinate, W, A, S, x_new, known)
        steps += 1
        if code != 0:
            status = failure_status_rows(failure_status(code, x_new), W)
            break
        bad_variable = first_non_finite(x_new)
        if bad_variable >= 0:
            status = 3
            break
        t_new = target if landing else t + step
        if projection != 0:
            code = project(t_new, address(x_new), address(p), address(x_try))
            if code != 0:
                status = failure_status(code, x_new)
                break
        known = False
        if n_event > 0:
            events(t_new, address(x_new), address(p), address(g_new))
            event_index = first_crossing(g_old, g_new, event_dir)
            if event_index >= 0:
                # Bisect on the fraction theta of the step, each trial a fresh step of
                # theta*step from the step's start (whose f(t, x) is W[0] by now), until t
                # is known to ~1e-13 relative.
                start_known = bool(True)  # a bool, not the literal True: the step is compiled once (see int(0))
                lo = 0.0
                hi = 1.0
                for _ in range(200):
                    if (hi - lo) * step <= 1e-13 * max(abs(t_new), step):
                        break
                    mid = 0.5 * (lo + hi)
                    code = _fs_step(rhs, gradient, structure, t, x, p, mid * step, tol, n_coordinate, W, A, S, x_try,
                                    start_known)  # fmt: skip
                    crossed = False
                    if code == 0:
                        events(t + mid * step, address(x_try), address(p), address(g_try))
                        crossed = first_crossing(g_old, g_try, event_dir) >= 0
                    if crossed:
                        hi = mid
                    else:
                        lo = mid
                if hi < 1.0:
                    _fs_step(rhs, gradient, structure, t, x, p, hi * step, tol, n_coordinate, W, A, S, x_new, start_known)
                    t_new = t + hi * step
                    events(t_new, address(x_new), address(p), address(g_new))
                    event_index = max(first_crossing(g_old, g_new, event_dir), 0)
                t = t_new
                copy_into(x, x_new)
                rows = write_row(ts, xs, rows, t, x)
                if observing:
                    observe_row(rhs, observe, obs, rows - 1, t, x, p, W[0])
                status = 1
                break
            copy_into(g_old, g_new)
        t = t_new
        copy_into(x, x_new)
        if landing:
            rows = write_row(ts, xs, rows, t, x)
            if observing:
                known = observe_row(rhs, observe, obs, rows - 1, t, x, p, W[0])
            next_out += 1
    if status != 0 and status != 1 and t > ts[rows - 1]:
        # A failure keeps everything computed so far: the last good state ends the rows.
        rows = write_row(ts, xs, rows, t, x)
        if observing:
            observe_row(rhs, observe, obs, rows - 1, t, x, p, W[0])
    write_info(info, status, rows, steps, int(0), event_index, bad_variable, t, step)


def fixed_step_driver_source(name: str, step, *, inline_step: bool = False) -> str:
    """``step`` and the fixed-step driver around it, named ``<name>_step`` and ``<name>_driver``.

    ``inline_step``: LLVM inlines the step into the driver (``forceinline``: for a short explicit
    step, whose call would cost a tenth of it at a few states: RK4 at 4 states, 0.252 -> 0.240 µs;
    numba's IR inlining of it, at the driver's three calls, cost 0.4 s of its compile). The
    Newton helpers and the shared pieces are pasted once for all methods (see
    ``mechc.simulate.driver_module``).
    """
    text = njit_source(step, inline=(step.__name__,) if inline_step else ())
    text += "\n\n" + njit_source(fixed_step_driver)
    text = re.sub(rf"\bdef {step.__name__}\(", f"def {name}_step(", text)
    text = re.sub(r"\b_fs_step\b", f"{name}_step", text)
    return re.sub(r"\bfixed_step_driver\b", f"{name}_driver", text)


NEWTON_HELPERS = (newton_matrix, newton_update)


def run_fixed_step(kernels, driver, step, tolerance, x0, p, t_out, max_steps, event_directions, *, projection=False,
                   observe=False, structure=False):  # fmt: skip
    """Call the fixed-step driver ``driver`` (``<name>_driver``) with the arrays in the dtypes it is compiled for,
    interruptibly (Ctrl-C ends it with code 9 and the rows so far)."""
    from ..driver_module import run_driver
    from ._buffers import allocate, loop_arguments, model_kernels, read_result

    x0, p, t_out, event_dir = loop_arguments(x0, p, t_out, event_directions)
    xs, ts, obs, info = allocate(t_out, x0.shape[0], kernels.n_observed if observe else 0)
    if step is None:
        step = float(t_out[1] - t_out[0]) if t_out.shape[0] > 1 else 1.0
    chosen, projection = model_kernels(kernels, projection=projection, observe=observe, structure=structure)
    n = x0.shape[0]
    work = np.zeros(fixed_step_workspace(n, kernels.n_rates, event_dir.shape[0]))
    work_rows, work_matrix = np.zeros((8, kernels.n_rates)), np.zeros((n, 2 * n))
    run_driver(driver, *chosen, x0, p, t_out, float(step), int(max_steps), event_dir, xs, ts, obs, info,
               float(tolerance), projection, kernels.n_rates, int(getattr(kernels.module, "N_COORDINATE", 0)), work,
               work_rows, work_matrix)  # fmt: skip
    return read_result(xs, ts, obs, info)
