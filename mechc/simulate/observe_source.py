"""The loop that evaluates the observed quantities at every stored row, as pasteable source.

Lives beside the integrator loops for the same reason (``mechc.simulate.loop_source``):
a global call to ``observe`` lets numba cache it.
"""

from __future__ import annotations

import numpy as np

from .loop_source import N_OBSERVED, njit_source, observe


def observe_all(ts, xs, p, out):
    """``out[k] = observe(ts[k], xs[k], p)`` for every row; returns the first non-zero code, else 0."""
    first_code = 0
    row = np.empty(N_OBSERVED)
    for k in range(ts.shape[0]):
        row[:] = np.nan  # a row that observe cannot fill stays NaN, not the previous row's values
        code = observe(ts[k], xs[k], p, row)
        if code != 0 and first_code == 0:
            first_code = code
        for j in range(N_OBSERVED):
            out[k, j] = row[j]
    return first_code


OBSERVE_ALL_SOURCE = njit_source(observe_all)
