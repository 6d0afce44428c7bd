"""Output buffers of the jitted loops and the result read back from them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Layout of the loops' ``info`` array (float64[8]).
INFO_FIELDS = ("status", "n_rows", "n_steps", "n_rejected", "event_index", "bad_variable_index", "t_stop", "last_step")


@dataclass(frozen=True)
class LoopResult:
    """What one jitted loop produced: the stored rows and how the run ended."""

    times: np.ndarray
    states: np.ndarray
    status: int
    steps: int
    rejected_steps: int
    event_index: int
    bad_variable_index: int
    t_stop: float
    last_step: float


def allocate(t_out: np.ndarray, n_state: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``xs`` (len(t_out)+1, n_state), ``ts`` and ``info``: one row per output time plus a final row."""
    rows = t_out.shape[0] + 1
    return np.zeros((rows, n_state)), np.zeros(rows), np.zeros(len(INFO_FIELDS))


def loop_arguments(x0, p, t_out, event_directions) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The arrays in the dtypes the jitted loops are compiled for (one signature, one cache entry).

    Always fresh, writable, C-contiguous copies: numba types a read-only array
    differently, and a read-only ``event_directions`` (as ``CompiledModel`` keeps it)
    would compile and cache a second version of the loop (measured: 5.6 s).
    """
    return tuple(
        np.array(a, dtype=dtype, order="C", copy=True)
        for a, dtype in ((x0, np.float64), (p, np.float64), (t_out, np.float64), (event_directions, np.int64))
    )


def read_result(xs: np.ndarray, ts: np.ndarray, info: np.ndarray) -> LoopResult:
    """The loop's result: views of the buffers when the run filled most of them (no copy of a
    whole run's states: 1.6 MB and 0.56 ms for 10 s of a 20-state model at 1 ms, 3% of that
    loop's time), copies when it stopped early (so that the unused rows are freed)."""
    rows = int(info[1])
    keep = 2 * rows >= ts.shape[0]
    return LoopResult(
        times=ts[:rows] if keep else ts[:rows].copy(),
        states=xs[:rows] if keep else xs[:rows].copy(),
        status=int(info[0]),
        steps=int(info[2]),
        rejected_steps=int(info[3]),
        event_index=int(info[4]),
        bad_variable_index=int(info[5]),
        t_stop=float(info[6]),
        last_step=float(info[7]),
    )
