"""The Dormand–Prince 5(4) driver, as real Python pasted into the driver module.

Coefficients, error norm, PI step-size control, initial step and dense output
follow Hairer–Nørsett–Wanner I (II.4, II.5, II.6, Table 5.2) and their code DOPRI5.
The model's kernels are first-class function arguments called with pointers
(``address``); every size comes from the arrays. One step (stages, error norm, first step) is
``_dopri5_step.py``, the continuous extension and the stop conditions ``_dopri5_dense_output.py``.
"""

from __future__ import annotations

import math

from ..driver_source import address
from ._dopri5_dense_output import _dopri5_crossing, _dopri5_dense, _dopri5_dense_coefficients
from ._dopri5_step import _dopri5_error, _dopri5_initial_step, _dopri5_stages
from ._events import (
    copy_into,
    failure_status,
    first_crossing,
    first_non_finite,
    interrupted,
    observe_row,
    observe_row_with_rates,
    write_info,
    write_row,
)


def dopri5_workspace(n, n_rates, n_event):
    """float64 words of the Dormand–Prince driver's scratch ``work``, carved in this order: x, x_new,
    x_dense, stage (n each), k1..k7, rates (n_rates each), g_old, g_new, g_try, g_lo (n_event each). The
    dense-output coefficients rcont are the 2-D argument ``work_dense`` (5, n)."""
    return 4 * n + 8 * n_rates + 4 * n_event


def dopri5_driver(rhs, events, project, observe, x0, p, t_out, rtol, atol, h0, max_steps, event_dir, xs, ts, obs, info,
                  controller, projection, n_rates, work, work_dense, interrupt):  # fmt: skip
    """Adaptive Dormand–Prince from t_out[0] to t_out[-1]; rows at t_out from the dense output.

    ``controller`` = [safety, min_factor, max_factor, max_step, beta]: the new step is
    h err^-(0.2 - 0.75 beta) err_old^beta times the safety factor, kept within
    [min_factor, max_factor] h (PI control, HNW II, IV.2; beta = 0 is the standard one).
    ``projection`` != 0 moves every accepted step's end, and every row from the dense output,
    back onto the constraints (``project``); the next step then starts from f(t, x) anew.
    When ``obs`` has columns, every stored row gets its observed quantities (``observe``), with
    the rates of a step's end taken from k7 = f(t_new, x_new) (FSAL) and computed elsewhere.
    ``interrupt[0]`` != 0, set by another thread, ends the run (code 9) before the next step.
    """
    safety = controller[0]
    min_factor = controller[1]
    max_factor = controller[2]
    max_step = controller[3]
    beta = controller[4]
    n_out = t_out.shape[0]
    t = t_out[0]
    t_end = t_out[n_out - 1]
    n = x0.shape[0]
    n_event = event_dir.shape[0]
    # Every scratch array is a view of ``work`` (zeros, ``dopri5_workspace`` words) or ``work_dense``:
    # the driver allocates nothing (no copy, no reshape), so its C entry point runs without numba's runtime.
    x = work[0:n]
    for i in range(n):
        x[i] = x0[i]
    x_new = work[n : 2 * n]  # x_new or stage is the input of a failing stage (see failure_status)
    x_dense = work[2 * n : 3 * n]
    stage = work[3 * n : 4 * n]
    rcont = work_dense
    at = 4 * n
    k1 = work[at : at + n_rates]
    k2 = work[at + n_rates : at + 2 * n_rates]
    k3 = work[at + 2 * n_rates : at + 3 * n_rates]
    k4 = work[at + 3 * n_rates : at + 4 * n_rates]
    k5 = work[at + 4 * n_rates : at + 5 * n_rates]
    k6 = work[at + 5 * n_rates : at + 6 * n_rates]
    k7 = work[at + 6 * n_rates : at + 7 * n_rates]
    rates = work[at + 7 * n_rates : at + 8 * n_rates]
    at += 8 * n_rates
    g_old = work[at : at + n_event]
    g_new = work[at + n_event : at + 2 * n_event]
    g_try = work[at + 2 * n_event : at + 3 * n_event]
    g_lo = work[at + 3 * n_event : at + 4 * n_event]
    observing = obs.shape[1] > 0
    # int(0), not 0: numba would compile a helper for the literal 0 (Literal[int](0)) and again for int64.
    rows = write_row(ts, xs, int(0), t, x)
    if observing:
        observe_row(rhs, observe, obs, int(0), t, x, p, rates)
    status = 0
    steps = 0
    rejected = int(0)
    event_index = -1
    bad_variable = -1
    trial_bad = -1
    trial_failure = 0
    h = 0.0
    next_out = 1
    if n_out > 1:
        status = rhs(t, address(x), address(p), address(k1))
        if status == 0:
            bad_variable = first_non_finite(k1[:n])
            if bad_variable >= 0:
                status = 3
        if n_event > 0:
            events(t, address(x), address(p), address(g_old))
        h = h0 if h0 > 0.0 else _dopri5_initial_step(rhs, t, x, p, k1, rtol, atol, max_step, stage, k2)
        h = min(h, max_step)
    expo1 = 0.2 - 0.75 * beta
    facold = 1e-4
    last_rejected = False
    while n_out > 1 and status == 0:
        if steps + rejected >= max_steps:
            status = 2
            break
        if interrupted(interrupt):
            status = 9
            break
        if h < max(16.0 * 2.220446049250313e-16 * abs(t), 1e-300):
            # Failed trials all the way down to no step at all: the failure is the solution's own.
            status = trial_failure if trial_failure != 0 else 4
            bad_variable = trial_bad
            break
        # Stretch the last step by up to 1% rather than leave a sliver before t_end (as DOPRI5).
        last = t + 1.01 * h >= t_end
        if last:
            h = t_end - t
        code = _dopri5_stages(rhs, t, x, p, h, k1, k2, k3, k4, k5, k6, k7, stage, x_new)
        err = _dopri5_error(h, x, x_new, k1, k3, k4, k5, k6, k7, rtol, atol) if code == 0 else 0.0
        if code != 0 or not math.isfinite(err):
            # A trial stage can leave the region where M is positive definite, or overflow,
            # while the solution does not: retry a fifth as long, whatever min_factor says.
            trial_failure = failure_status(failure_status(code, stage), x_new) if code != 0 else 3
            trial_bad = -1
            if code == 0:
                trial_bad = first_non_finite(x_new)
                if trial_bad < 0:
                    trial_bad = first_non_finite(k7[:n])
            rejected += 1
            h *= 0.2
            last_rejected = True
            continue
        trial_failure = 0
        trial_bad = -1
        fac11 = err**expo1
        if err > 1.0:
            rejected += 1
            h = h / min(1.0 / min_factor, fac11 / safety)
            last_rejected = True
            continue
        steps += 1
        fac = min(1.0 / min_factor, max(1.0 / max_factor, fac11 / facold**beta / safety))
        h_new = h / fac
        facold = max(err, 1e-4)
        t_new = t_end if last else t + h
        _dopri5_dense_coefficients(h, x, x_new, k1, k3, k4, k5, k6, k7, rcont)
        if projection != 0:
            code = project(t_new, address(x_new), address(p), address(x_new))
            if code == 0:
                code = rhs(t_new, address(x_new), address(p), address(k7))
            if code != 0:
                status = failure_status(code, x_new)
                break
        bad_variable = first_non_finite(x_new)
        if bad_variable >= 0:
            status = 3  # an accurate step beyond ±1e150: the solution itself blows up
            break
        t_limit = t_new
        theta_stop = 1.0
        if n_event > 0:
            events(t_new, address(x_new), address(p), address(g_new))
            theta_stop = _dopri5_crossing(events, rcont, t, h, t_new, p, g_old, g_new, event_dir, x_dense, g_lo, g_try)
            event_index = -1 if theta_stop < 0.0 else 0  # which condition: decided at theta_stop below
            if theta_stop < 0.0:
                theta_stop = 1.0
            elif theta_stop < 1.0:
                t_limit = t + theta_stop * h
        while next_out < n_out and (t_out[next_out] < t_limit or (event_index < 0 and t_out[next_out] == t_new)):
            if t_out[next_out] == t_new:
                rows = write_row(ts, xs, rows, t_new, x_new)
                if observing and (projection != 0 or t_new == t + h):  # k7 = f(t_new, x_new) (FSAL)
                    observe_row_with_rates(observe, obs, rows - 1, t_new, x_new, p, k7)
                elif observing:
                    observe_row(rhs, observe, obs, rows - 1, t_new, x_new, p, rates)
            else:
                _dopri5_dense(rcont, (t_out[next_out] - t) / h, x_dense)
                if projection != 0:
                    project(t_out[next_out], address(x_dense), address(p), address(x_dense))
                rows = write_row(ts, xs, rows, t_out[next_out], x_dense)
                if observing:
                    observe_row(rhs, observe, obs, rows - 1, t_out[next_out], x_dense, p, rates)
            next_out += 1
        if event_index >= 0:
            if theta_stop < 1.0:
                _dopri5_dense(rcont, theta_stop, x_new)
                events(t_limit, address(x_new), address(p), address(g_new))
            event_index = max(first_crossing(g_lo, g_new, event_dir), 0)
            t = t_limit
            copy_into(x, x_new)
            rows = write_row(ts, xs, rows, t, x)
            if observing:
                observe_row(rhs, observe, obs, rows - 1, t, x, p, rates)
            status = 1
            break
        if last_rejected:
            h_new = min(h_new, h)
        last_rejected = False
        copy_into(k1, k7)
        copy_into(x, x_new)
        t = t_new
        if n_event > 0:
            copy_into(g_old, g_new)
        if last:
            break
        h = min(h_new, max_step)
    if status != 0 and status != 1 and t > ts[rows - 1]:
        # A failure keeps everything computed so far: the last good state ends the rows.
        rows = write_row(ts, xs, rows, t, x)
        if observing:
            observe_row(rhs, observe, obs, rows - 1, t, x, p, rates)
    write_info(info, status, rows, steps, rejected, event_index, bad_variable, t, h)
