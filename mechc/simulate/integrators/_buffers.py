"""Output buffers of the drivers, the arguments they take, and the result read back from them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Layout of the drivers' ``info`` array (float64[8]).
INFO_FIELDS = ("status", "n_rows", "n_steps", "n_rejected", "event_index", "bad_variable_index", "t_stop", "last_step")


@dataclass(frozen=True)
class LoopResult:
    """What one driver produced: the stored rows (with their observed quantities) and how the run ended."""

    times: np.ndarray
    states: np.ndarray
    observed: np.ndarray  # (rows, N_OBSERVED), or (rows, 0) when the run was asked for none
    status: int
    steps: int
    rejected_steps: int
    event_index: int
    bad_variable_index: int
    t_stop: float
    last_step: float


def allocate(t_out: np.ndarray, n_state: int, n_observed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``xs`` (len(t_out)+1, n_state), ``ts``, ``obs`` (len(t_out)+1, n_observed) and ``info``:
    one row per output time plus a final row. Rows are filled by the driver, never copied."""
    rows = t_out.shape[0] + 1
    return np.zeros((rows, n_state)), np.zeros(rows), np.empty((rows, n_observed)), np.zeros(len(INFO_FIELDS))


def loop_arguments(x0, p, t_out, event_directions) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The arrays in the dtypes the drivers are compiled for (one signature, one cache entry).

    Always fresh, writable, C-contiguous copies: numba types a read-only array
    differently, and a read-only ``event_directions`` (as ``CompiledModel`` keeps it)
    would compile and cache a second version of the driver.
    """
    return tuple(
        np.array(a, dtype=dtype, order="C", copy=True)
        for a, dtype in ((x0, np.float64), (p, np.float64), (t_out, np.float64), (event_directions, np.int64))
    )


def model_kernels(kernels, *, projection: bool, observe: bool, structure: bool = False) -> tuple[tuple, int]:
    """The kernel arguments of a driver, ``(rhs, events, project, gradient, structure, observe)``, and the
    projection flag: the addresses of the model's kernels where it has them and the run uses them,
    of stand-ins otherwise."""
    from ..driver_module import absent_kernel, absent_observe

    def kernel(name: str, wanted: bool = True) -> int:
        return kernels.address(name) if wanted and kernels.has(name) else absent_kernel()

    project = projection and kernels.has("project")
    chosen = (
        kernels.address("rhs"),
        kernel("events"),
        kernel("project", project),
        kernel("hamiltonian_gradient", structure),
        kernel("structure", structure),
        kernels.address("observe") if observe else absent_observe(),
    )
    return chosen, int(project)


def read_result(xs: np.ndarray, ts: np.ndarray, obs: np.ndarray, info: np.ndarray) -> LoopResult:
    """The driver's result: views of the buffers when the run filled most of them (no copy of a
    whole run's states: 1.6 MB and 0.56 ms for 10 s of a 20-state model at 1 ms, 3% of that
    loop's time), copies when it stopped early (so that the unused rows are freed)."""
    rows = int(info[1])
    keep = 2 * rows >= ts.shape[0]
    return LoopResult(
        times=ts[:rows] if keep else ts[:rows].copy(),
        states=xs[:rows] if keep else xs[:rows].copy(),
        observed=obs[:rows] if keep else obs[:rows].copy(),
        status=int(info[0]),
        steps=int(info[2]),
        rejected_steps=int(info[3]),
        event_index=int(info[4]),
        bad_variable_index=int(info[5]),
        t_stop=float(info[6]),
        last_step=float(info[7]),
    )
