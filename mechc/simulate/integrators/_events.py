"""Driver pieces shared by the integrators: stop-condition crossings, finiteness, stored rows.

A stored row is written with ``write_row`` and, when the run stores observed quantities,
completed with ``observe_row`` (two calls rather than one with every argument: at a few
states a call that passes a dozen arrays costs as much as the RK4 step around it).

Pasted once into the driver module (:mod:`mechc.simulate.driver_source`); the kernels
``rhs`` and ``observe`` are the model's, passed to the drivers as first-class functions
and called with pointers (``address``), see :mod:`mechc.codegen.kernel_abi`.
"""

from __future__ import annotations

import math

from ..driver_source import address


def first_crossing(g_old, g_new, event_dir):
    """Index of the first stop condition whose value changed sign in its direction, or -1.

    Rising (+1) means from below zero to zero or above, falling (-1) the reverse,
    0 either. A value exactly zero before the step is not a crossing, so a run
    that starts on a stop condition's zero does not end at once.
    """
    for k in range(g_old.shape[0]):
        before = g_old[k]
        after = g_new[k]
        rising = before < 0.0 and after >= 0.0
        falling = before > 0.0 and after <= 0.0
        direction = event_dir[k]
        if (rising and direction >= 0) or (falling and direction <= 0):
            return k
    return -1


def first_non_finite(x):
    """Index of the first NaN or infinite entry of ``x``, or -1 when all are finite."""
    for i in range(x.shape[0]):
        if not math.isfinite(x[i]):
            return i
    return -1


def write_row(ts, xs, row, t, x):
    """Store the state ``x`` at time ``t`` as row ``row``; returns the next row index."""
    ts[row] = t
    for i in range(x.shape[0]):
        xs[row, i] = x[i]
    return row + 1


def observe_row(rhs, observe, obs, row, t, x, p, rates):
    """The observed quantities of row ``row`` = (t, x) into ``obs[row]``; True when ``rates`` = f(t, x) now.

    They need the rates f(t, x), computed into ``rates`` (NaN where ``rhs`` fails, so that only
    the quantities that need them are NaN); the next step may use them as its first stage.
    Called only when ``obs`` has columns: a run without observed quantities pays nothing.
    """
    code = rhs(t, address(x), address(p), address(rates))
    if code != 0:
        for i in range(rates.shape[0]):
            rates[i] = math.nan
    observe(t, address(x), address(p), address(rates), address(obs[row]))
    return code == 0


def observe_row_with_rates(observe, obs, row, t, x, p, rates):
    """The observed quantities of row ``row`` = (t, x), with ``rates`` = f(t, x) already known."""
    observe(t, address(x), address(p), address(rates), address(obs[row]))


def write_info(info, status, rows, steps, rejected, event_index, bad_variable, t_stop, last_step):
    """Fill ``info`` = [status, n_rows, n_steps, n_rejected, event_index, bad_variable_index, t_stop, last_step]."""
    info[0] = status
    info[1] = rows
    info[2] = steps
    info[3] = rejected
    info[4] = event_index
    info[5] = bad_variable
    info[6] = t_stop
    info[7] = last_step


SHARED_HELPERS = (first_crossing, first_non_finite, write_row, observe_row, observe_row_with_rates, write_info)
# Pasted with inline="always": a call per step of these costs more than they do (measured, RK4 at 4 states).
INLINED = ("first_non_finite",)
