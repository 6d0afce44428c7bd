"""Loop pieces shared by the integrators: stop-condition crossings, blow-ups and interrupts.

These are pasted into each integrator's ``LOOP_SOURCE`` under a prefixed name
(``_rk4_first_crossing``, ``_dopri5_first_crossing``, ...) so that the sources of
several integrators can live in one generated module.
"""

from __future__ import annotations

import math

# |x| beyond this is a blow-up (the literal 1e150 in `first_non_finite`, which is pasted into
# generated modules): the squares in the energies would overflow float64 (~1.8e308).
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


def interrupted(flag):
    """True once the caller has asked the loop to stop (Ctrl-C): ``flag[0]`` != 0, read once per step."""
    return flag[0] != 0


def write_row(ts, xs, row, t, x):
    """Store the state ``x`` at time ``t`` as row ``row``; returns the next row index."""
    ts[row] = t
    for i in range(x.shape[0]):
        xs[row, i] = x[i]
    return row + 1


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


SHARED_HELPERS = (first_crossing, first_non_finite, failure_status, interrupted, write_row, write_info)


def prefixed_names(prefix: str) -> dict[str, str]:
    """The pasted name of each shared helper for one integrator: ``first_crossing`` -> ``_rk4_first_crossing``."""
    return {helper.__name__: f"_{prefix}_{helper.__name__}" for helper in SHARED_HELPERS}
