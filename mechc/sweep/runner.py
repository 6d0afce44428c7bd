"""Many runs of one compiled model on every core: nogil drivers on Python threads.

Each run is exactly :func:`mechc.simulate.simulate` at its swept values (so a sweep's row
is bit for bit the single run's), called from one of ``threads`` worker threads. The
drivers and kernels are compiled ``nogil=True``, so the time loops of the threads run in
parallel; only each run's Python prologue (overrides, initial state, checks at its
numbers, buffers: about 0.2 ms of a 5 ms double-pendulum run, measured) holds the GIL,
which bounds two threads at 1 / (0.04 + 0.96/2) = 1.92×. A numba ``prange`` batch driver
could save at most that 4 %, but it would need every summary inside numba and a second
prologue beside ``simulate``'s; threads reuse both (see benchmarks/sweep.py).

Threads take the runs in chunks of :data:`CHUNK` from a shared counter and write each
row at its run's index, so the result does not depend on the order the threads finish
in. A run that blows up is a row with its outcome; a run refused at its numbers (a
negative mass, an initial state off the constraints) is a row with outcome ``refused``
and the reason. :meth:`SweepRunner.stop` (Ctrl-C in the CLI) lets every running run
finish and starts no other: every finished row is kept, ``finished`` says which.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import MechcError
from .plan import SweepPlan

CHUNK = 8
"""Runs a thread takes at once: few enough that Ctrl-C waits for at most a few runs per thread."""

OUTCOMES = ("finished", "stop_condition", "max_steps_reached", "non_finite_state", "step_size_underflow",
            "singular_mass_matrix", "singular_constraints", "no_hamiltonian_structure", "newton_not_converged",
            "interrupted", "refused")  # fmt: skip
"""The outcome column's values: ``Outcome`` names by code, then ``refused`` (the run's numbers were refused)."""
REFUSED = OUTCOMES.index("refused")

Summaries = Callable[[Any], Mapping[str, float]]
"""What a row reports about its run: trajectory -> {summary name: value} (the same names for every run)."""
Keep = Callable[[int, Any], None]
"""Called with (run index, trajectory) for every finished run whose trajectory is kept (from worker threads)."""


@dataclass
class SweepResult:
    """One row per run: the swept inputs, the summaries, the outcome, steps and wall time."""

    plan: SweepPlan
    summary_names: tuple[str, ...]
    summaries: np.ndarray  # (runs, len(summary_names)), NaN where a run has none
    outcome: np.ndarray  # int8 index into OUTCOMES
    detail: list[str]
    end_time: np.ndarray
    steps: np.ndarray
    wall_time: np.ndarray
    finished: np.ndarray  # bool: the run ended (any outcome) and its row is filled
    first_run: int = 0  # the index of run 0 of this result in the whole sweep (a worker's chunk)
    extra: dict = field(default_factory=dict)

    @property
    def runs(self) -> int:
        return self.plan.runs

    def table(self, *, finished_only: bool = True):
        """The rows as a pyarrow table (only finished runs unless ``finished_only`` is False)."""
        from .table import result_table

        return result_table(self, finished_only=finished_only)


def empty_result(plan: SweepPlan, summary_names: tuple[str, ...], first_run: int = 0) -> SweepResult:
    n = plan.runs
    return SweepResult(plan, summary_names, np.full((n, len(summary_names)), np.nan), np.zeros(n, dtype=np.int8),
                       [""] * n, np.full(n, np.nan), np.zeros(n, dtype=np.int64), np.zeros(n), np.zeros(n, dtype=bool),
                       first_run)  # fmt: skip


class SweepRunner:
    """Runs ``plan`` on ``compiled``; ``run()`` in the calling thread waits for the worker threads."""

    def __init__(self, compiled: Any, plan: SweepPlan, *, summaries: Summaries | None = None,
                 summary_names: tuple[str, ...] = (), threads: int | None = None, keep: Keep | None = None,
                 keep_runs: Callable[[int], bool] | None = None, first_run: int = 0, **options: Any):  # fmt: skip
        self.compiled = compiled
        self.plan = plan
        self.summarize = summaries
        self.keep = keep
        self.keep_runs = keep_runs or (lambda k: True)
        self.options = options
        self.threads = max(1, int(threads or os.cpu_count() or 1))
        self.result = empty_result(plan, tuple(summary_names), first_run)
        self.parameter_names, self.state_names = split_names(compiled, plan.names)
        self._next = 0
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._failures: list[BaseException] = []
        self.done = 0

    def stop(self) -> None:
        """Start no further run; the running ones finish and keep their rows."""
        self._stop.set()

    @property
    def stopped(self) -> bool:
        return self._stop.is_set()

    def run(self, progress: Callable[[int, int], None] | None = None, *, poll_seconds: float = 0.1) -> SweepResult:
        """Run every run (or until :meth:`stop`); ``progress(done, total)`` is called from this thread."""
        workers = [threading.Thread(target=self._work, name=f"mechc-sweep-{i}", daemon=True)
                   for i in range(min(self.threads, max(1, self.plan.runs)))]  # fmt: skip
        for worker in workers:
            worker.start()
        try:
            while any(worker.is_alive() for worker in workers):
                workers[0].join(poll_seconds) if len(workers) == 1 else time.sleep(poll_seconds)
                if progress is not None:
                    progress(self.done, self.plan.runs)
        except BaseException:
            self.stop()
            for worker in workers:
                worker.join()
            raise
        finally:
            if progress is not None:
                progress(self.done, self.plan.runs)
        if self._failures:
            raise self._failures[0]
        return self.result

    def _claim(self) -> range:
        with self._lock:
            start = self._next
            self._next = min(self.plan.runs, start + CHUNK)
        return range(start, self._next)

    def _work(self) -> None:
        try:
            while not self._stop.is_set():
                claimed = self._claim()
                if not claimed:
                    return
                for k in claimed:
                    if self._stop.is_set():
                        return
                    self._run_one(k)
                    with self._lock:
                        self.done += 1
        except BaseException as error:  # a bug, not a run's outcome: stop the sweep and re-raise in run()
            self._failures.append(error)
            self._stop.set()

    def _run_one(self, k: int) -> None:
        from ..simulate import simulate

        result, plan = self.result, self.plan
        parameters = {name: float(plan.values[name][k]) for name in self.parameter_names}
        initial = {name: float(plan.values[name][k]) for name in self.state_names}
        started = time.perf_counter()
        try:
            run = simulate(self.compiled, parameters=parameters, initial_state=initial or None, **self.options)
        except MechcError as error:  # refused at this run's numbers: a row, not an abort
            result.outcome[k] = REFUSED
            result.detail[k] = str(error).splitlines()[0] if str(error) else type(error).__name__
            result.wall_time[k] = time.perf_counter() - started
            result.finished[k] = True
            return
        result.outcome[k] = run.outcome.code
        result.detail[k] = run.outcome_detail
        result.end_time[k] = run.outcome_time
        result.steps[k] = run.steps
        result.wall_time[k] = run.wall_time
        if self.summarize is not None:
            values = self.summarize(run)
            result.summaries[k] = [values[name] for name in result.summary_names]
        if self.keep is not None and self.keep_runs(result.first_run + k):
            self.keep(result.first_run + k, run)
        result.finished[k] = True


def split_names(compiled: Any, names: tuple[str, ...]) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The swept names that are parameters, and those that are initial states (coordinates, rates)."""
    import difflib

    from ..errors import SimulationError
    from ..simulate.legendre_initial_state import legendre_rate_names

    states = tuple(compiled.state_names) + tuple(legendre_rate_names(compiled))  # (q, p) models: q̇0 sets p0
    known = tuple(compiled.parameter_names) + states
    for name in names:
        if name not in known:
            close = difflib.get_close_matches(name, list(known), n=1, cutoff=0.5)
            hint = f" Did you mean `{close[0]}`?" if close else ""
            raise SimulationError(f"cannot sweep `{name}`: it is no parameter, coordinate or rate of the model.{hint} "
                                  f"Known names: {', '.join(known)}.")  # fmt: skip
    return (tuple(n for n in names if n in compiled.parameter_names),
            tuple(n for n in names if n not in compiled.parameter_names))  # fmt: skip
