"""Compare a signal with its reference inside a tolerance tube (the "funnel" of csv-compare).

On the reference grid t_i (spacing Δ), with δt = ``time_tolerance`` and k = ⌊δt/Δ⌋:

    lo_i = min(y_ref[i−k .. i+k]),  hi_i = max(y_ref[i−k .. i+k])       (the band over [t_i − δt, t_i + δt])
    w_i  = atol + rtol · max(|lo_i|, |hi_i|)                           (widened by the value tolerance)
    excess_i = max(lo_i − w_i − y_i, y_i − hi_i − w_i)                  (> 0: outside the tube)

so a small shift in time near a steep edge stays inside the tube, and with rtol = atol = δt = 0
the tube is the reference itself (a bit-identical comparison).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Band:
    low: np.ndarray  # the widened band, lo − w
    high: np.ndarray  # hi + w


def tube(reference: np.ndarray, spacing: float, *, rtol: float, atol: float, time_tolerance: float) -> Band:
    """The tube around ``reference`` sampled every ``spacing`` seconds."""
    n = len(reference)
    k = min(n, int(np.floor(time_tolerance / spacing + 1e-9))) if spacing > 0 else 0
    low, high = reference.copy(), reference.copy()
    for shift in range(1, k + 1):
        ahead = np.concatenate([reference[shift:], np.repeat(reference[-1:], shift)])
        behind = np.concatenate([np.repeat(reference[:1], shift), reference[:-shift]])
        low = np.minimum(low, np.minimum(ahead, behind))
        high = np.maximum(high, np.maximum(ahead, behind))
    width = atol + rtol * np.maximum(np.abs(low), np.abs(high))
    return Band(low - width, high + width)


def excess(values: np.ndarray, band: Band) -> np.ndarray:
    """How far each value lies outside the band (<= 0 inside; +inf where it is not finite)."""
    with np.errstate(invalid="ignore"):
        out = np.maximum(band.low - values, values - band.high)
    return np.where(np.isfinite(values), out, np.inf)
