"""The Dormand–Prince continuous extension and the stop conditions located with it, as real Python
pasted into the driver module.

After an accepted step, the 4th-order continuous extension (Hairer–Nørsett–Wanner I, II.6, "Dense
output"; the coefficients of DOPRI5's CONTD5) gives the state anywhere in the step: at output times,
so they do not shorten the steps, and where a stop condition changes sign, which is checked at 1/4,
1/2 and 3/4 of the step so a step spanning two crossings stops at the first, then bisected.
"""

from __future__ import annotations

from ..driver_source import address
from ._events import copy_into, first_crossing


def _dopri5_dense_coefficients(h, x, x_new, k1, k3, k4, k5, k6, k7, rcont):
    """Coefficients of the 4th-order continuous extension over the accepted step (HNW I, II.6)."""
    n = x.shape[0]
    for i in range(n):
        difference = x_new[i] - x[i]
        bspl = h * k1[i] - difference
        rcont[0, i] = x[i]
        rcont[1, i] = difference
        rcont[2, i] = bspl
        rcont[3, i] = difference - h * k7[i] - bspl
        rcont[4, i] = h * (
            -12715105075.0 / 11282082432.0 * k1[i]
            + 87487479700.0 / 32700410799.0 * k3[i]
            - 10690763975.0 / 1880347072.0 * k4[i]
            + 701980252875.0 / 199316789632.0 * k5[i]
            - 1453857185.0 / 822651844.0 * k6[i]
            + 69997945.0 / 29380423.0 * k7[i]
        )


def _dopri5_dense(rcont, theta, out):
    """The state at t + theta h, 0 <= theta <= 1, from the dense-output coefficients."""
    n = out.shape[0]
    theta1 = 1.0 - theta
    for i in range(n):
        out[i] = rcont[0, i] + theta * (
            rcont[1, i] + theta1 * (rcont[2, i] + theta * (rcont[3, i] + theta1 * rcont[4, i]))
        )


def _dopri5_crossing(events, rcont, t, h, t_new, p, g_old, g_new, event_dir, x_dense, g_lo, g_try):
    """Fraction θ in (0, 1] of the accepted step where the first stop condition crosses zero, or -1.

    g is also evaluated on the dense output at θ = 1/4, 1/2 and 3/4, so a step that spans two
    crossings (g back at its starting sign: a spin through π/2 and 3π/2 in one step) still
    stops at the first. The quarter where g first changes sign is bisected down to ~1e-13
    relative in t; ``g_lo`` is left holding g at that quarter's start, the crossing's reference.
    """
    copy_into(g_lo, g_old)
    lo = 0.0
    hi = -1.0
    for quarter in range(1, 5):
        theta = 0.25 * quarter
        if quarter < 4:
            _dopri5_dense(rcont, theta, x_dense)
            events(t + theta * h, address(x_dense), address(p), address(g_try))
        else:
            copy_into(g_try, g_new)
        if first_crossing(g_lo, g_try, event_dir) >= 0:
            hi = theta
            break
        lo = theta
        copy_into(g_lo, g_try)
    if hi < 0.0:
        return -1.0
    for _ in range(200):
        if (hi - lo) * h <= 1e-13 * max(abs(t_new), h):
            break
        mid = 0.5 * (lo + hi)
        _dopri5_dense(rcont, mid, x_dense)
        events(t + mid * h, address(x_dense), address(p), address(g_try))
        if first_crossing(g_lo, g_try, event_dir) >= 0:
            hi = mid
        else:
            lo = mid
    return hi
