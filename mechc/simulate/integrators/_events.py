"""Driver pieces shared by the integrators: stop-condition crossings, blow-ups, interrupts, stored rows.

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

# |x| beyond this is a blow-up (the literal 1e150 in `first_non_finite`, which is pasted into
# the driver module): the squares in the energies would overflow float64 (~1.8e308).
BLOW_UP_LIMIT = 1e150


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
    """Index of the first entry of ``x`` that is NaN, infinite or beyond ±BLOW_UP_LIMIT, or -1.

    A state that grows without bound is a blow-up (code 3) before it overflows: a state of
    1e197 stays finite under a bounded force (sin θ) and ran to the end time as "finished".
    """
    for i in range(x.shape[0]):
        if not abs(x[i]) <= 1e150:  # NaN fails every comparison
            return i
    return -1


def failure_status(code, stage):
    """The status of a step that failed with ``code``: a singular solve (5, 6) at a stage state
    that overflowed (an entry NaN or infinite) is a blow-up (3), not a singular configuration.

    ``stage`` is the input of the evaluation that failed. An overflowed state makes M(q) NaN
    (cos(inf)), which fails the positive-definiteness test like a singular matrix would.
    """
    if code == 5 or code == 6:
        for i in range(stage.shape[0]):
            if not math.isfinite(stage[i]):
                return 3
    return code


def failure_status_rows(code, rows):
    """``failure_status`` over every row of the 2-D ``rows`` (the work rows of a step)."""
    for row in range(rows.shape[0]):
        code = failure_status(code, rows[row])
    return code


def copy_into(target, source):
    """target[i] = source[i] for every i: ``target[:] = source`` without numba's overlap copy (an allocation)."""
    for i in range(target.shape[0]):
        target[i] = source[i]


def interrupted(flag):
    """True once the caller has asked the loop to stop (Ctrl-C): ``flag[0]`` != 0, read once per step."""
    return flag[0] != 0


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
    if code != 0:  # left finite: a NaN here would make the next step's failure look like a blow-up
        for i in range(rates.shape[0]):
            rates[i] = 0.0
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


SHARED_HELPERS = (first_crossing, first_non_finite, failure_status, failure_status_rows, copy_into, interrupted, write_row,
                  observe_row, observe_row_with_rates, write_info)  # fmt: skip
# Pasted with forceinline=True (LLVM inlines them): a call per step of these costs more than they do
# (measured, RK4 at 4 states).
INLINED = ("first_non_finite", "interrupted", "copy_into")
