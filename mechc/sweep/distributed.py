"""A sweep on a Dask cluster: chunks of runs to workers, one table back, the same as the local run.

``--dask ADDRESS`` connects to a running scheduler, ``--dask local`` starts a
``LocalCluster`` of worker processes on this machine. The sweep is cut into chunks of
consecutive runs; each task gets the ``CompiledModel`` (pickled as its model text and
content hash, rebuilt on the worker from the worker's cache, ``codegen/rebuild.py``), its
chunk's values and the summaries, runs the chunk with the local runner (threads on the
worker's cores) and returns the chunk's table. The tables are put together in run order:
every column but ``wall_time`` is bit-identical to the local run's, since every row is the
same ``simulate`` call at the same values.

Kept runs (``--trajectories``, ``--out-rrd``): the client picks them (``keep_runs``) before
submitting, each task gets the indices of its chunk's kept runs and returns their trajectories
with its table, and the client hands each one to ``keep`` as its chunk arrives, so the dataset
files and the recording are written by the client alone (atomically, as in a local sweep) and
hold the same numbers as a local sweep's.

Dask is an optional extra (``pip install mechc[dask]``); without it ``--dask`` is an error
that says so.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ..errors import SimulationError
from .plan import SweepPlan

TASKS_PER_WORKER = 4
"""Chunks per worker thread: enough to balance runs of unequal length, few enough to keep the overhead small."""


def client_for(address: str):
    """A ``distributed.Client`` of ``address`` (``local``: a new LocalCluster of processes)."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - depends on the installation
        raise SimulationError("--dask needs Dask: install it with `pip install mechc[dask]`") from None
    if address == "local":
        return Client(LocalCluster(processes=True, threads_per_worker=1, dashboard_address=None))
    try:
        return Client(address, timeout="10s")
    except OSError as error:
        raise SimulationError(f"cannot reach the Dask scheduler at `{address}`: {error}. "
                              "Start one (`dask scheduler`) or use --dask local") from None  # fmt: skip


def run_on_dask(client, compiled: Any, plan: SweepPlan, *, summaries: Any = None, options: dict | None = None,
                progress: Callable[[int, int], None] | None = None, chunk_runs: int | None = None,
                keep: Callable[[int, Any], None] | None = None, keep_runs: Callable[[int], bool] | None = None):  # fmt: skip
    """(table, interrupted): the sweep's rows computed in chunks on the workers of ``client``, in run order.

    ``keep(k, trajectory)`` is called here, in this process, for every run k that ``keep_runs`` selects
    (default: all), as its chunk comes back. Ctrl-C cancels the chunks not finished; the table then
    holds the rows of those that are, and only their runs were kept.
    """
    from distributed import as_completed

    from .table import concatenate

    workers = max(1, sum(client.nthreads().values()))
    size = chunk_runs or max(1, -(-plan.runs // (workers * TASKS_PER_WORKER)))
    shared = client.scatter(compiled, broadcast=True)
    selected = keep_runs or (lambda k: True)

    def kept(start: int) -> tuple[int, ...]:
        return tuple(k for k in range(start, min(start + size, plan.runs)) if selected(k)) if keep else ()

    futures = [client.submit(run_chunk, shared, plan.chunk(start, start + size), start, summaries, options or {},
                             kept(start), pure=False)  # fmt: skip
               for start in range(0, plan.runs, size)]
    tables, done, interrupted = [], 0, False
    try:
        for future in as_completed(futures):
            table, runs = future.result()
            for k in sorted(runs):
                keep(k, runs[k])
            tables.append(table)
            done += table.num_rows
            if progress is not None:
                progress(done, plan.runs)
    except KeyboardInterrupt:
        client.cancel(futures)
        interrupted = True
    except BaseException:
        client.cancel(futures)
        raise
    if not tables:
        from .runner import empty_result
        from .summaries import summary_function

        tables = [empty_result(plan.chunk(0, 0), summary_function(compiled, summaries)[0]).table()]
    return concatenate(tables), interrupted


def run_chunk(compiled: Any, chunk: SweepPlan, first_run: int, summaries: Any, options: dict,
              kept: tuple[int, ...] = ()):  # fmt: skip
    """On a worker: (the table of one chunk (runs ``first_run`` ...), {k: trajectory} of its runs in ``kept``),
    with the worker's threads."""
    from .summaries import summary_function
    from .runner import SweepRunner

    names, summarize, observed = summary_function(compiled, summaries)
    options = {"observe": observed or bool(kept), **options}
    runs: dict[int, Any] = {}
    wanted = frozenset(kept)
    if wanted:
        options.update(keep=runs.__setitem__, keep_runs=wanted.__contains__)
    runner = SweepRunner(compiled, chunk, summaries=summarize, summary_names=names, first_run=first_run, **options)
    return runner.run().table(), runs
