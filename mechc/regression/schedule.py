"""Which model a worker of ``mechc check -j N`` runs next: the drivers first, then longest first.

On an empty cache most of a ``mechc check`` is numba compiling the integrator drivers, once
per installation each (dopri5, rk4, implicit midpoint, Störmer-Verlet, discrete gradient:
3-6 s of CPU apiece, 24 of the 36 CPU seconds of the 33 shipped models); the models' own
kernels take 0.1-2.3 s each. A driver is compiled by one process at a time (the lock in
``mechc.simulate.driver_module``): a second process that needs it waits, then loads it. So:

1. **Drivers first.** For each integrator, the cheapest of its models (by the estimate below)
   comes first: it compiles that driver (or loads it, on a warm cache) and little else. The
   integrators used by more models come first: their models wait on them.
2. **Then longest first** (the classical LPT rule: the long ones do not end up alone at the
   end), by :func:`estimate`, a function of the model file alone (never of earlier timings,
   so the order is the same on every machine and run).
3. **Never wait while there is work.** A worker that comes free takes the first model of that
   order whose driver is *ready* (a model of its integrator has finished) or *unclaimed*;
   only when every model left waits on a driver being compiled does it take the first of
   them (it compiles its own kernels meanwhile, then waits on the lock).

The order only decides when each model runs: every model runs alone in its process with the
same inputs, and the results are printed and written in the order of the files.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

_COMMENT = re.compile(r"#[^\n]*")


@dataclass(frozen=True)
class Job:
    index: int  # in the order of the files
    integrator: str | None  # None: the file does not read (the worker reports why)
    cost: float


def estimate(text: str) -> tuple[str | None, float]:
    """(integrator, cost) of the model in ``text``, read with a safe YAML loader (nothing validated).

    cost = characters outside comments and white space × (1 + number of bodies): a model's generated code
    grows with its expressions, and each body adds rotations composed down its chain (the
    shipped models' cold kernel compiles rank so, aircraft and spherical pendulum first).
    """
    import yaml

    from ..schema.integrators import DEFAULT

    try:
        data = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except yaml.YAMLError:
        return None, 0.0
    if not isinstance(data, dict):
        return None, 0.0
    simulate = data.get("simulate") if isinstance(data.get("simulate"), dict) else {}
    integrator = simulate.get("integrator", DEFAULT)
    bodies = data.get("bodies") if isinstance(data.get("bodies"), dict) else {}
    return str(integrator), float(len("".join(_COMMENT.sub("", text).split()))) * (1 + len(bodies))


def jobs(files: list[Path], integrator: str | None = None) -> list[Job]:
    """The files' jobs (``integrator``: the one ``--integrator`` imposes on every model)."""
    found = []
    for index, path in enumerate(files):
        try:
            name, cost = estimate(Path(path).read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError):
            name, cost = None, 0.0
        found.append(Job(index, (integrator or name) if name is not None else None, cost))
    return found


def order(found: list[Job]) -> list[Job]:
    """Rules 1 and 2: the cheapest model of each integrator (the most used first), then longest first."""
    users: dict[str, list[Job]] = {}
    for job in found:
        if job.integrator is not None:
            users.setdefault(job.integrator, []).append(job)
    firsts = [min(js, key=lambda j: (j.cost, j.index))
              for _, js in sorted(users.items(), key=lambda item: (-len(item[1]), item[0]))]  # fmt: skip
    chosen = {job.index for job in firsts}
    rest = sorted((j for j in found if j.index not in chosen), key=lambda j: (-j.cost, j.index))
    return firsts + rest


class Dispatcher:
    """Rule 3: hands out the jobs of :func:`order` as workers come free."""

    def __init__(self, found: list[Job]):
        self.waiting = order(found)
        self.claimed: set[str] = set()  # a model of this integrator has started
        self.ready: set[str] = set()  # ... and one has finished: its driver is in numba's cache

    def __bool__(self) -> bool:
        return bool(self.waiting)

    def next(self) -> Job:
        """The job to start now (there must be one left)."""
        pick = next((j for j in self.waiting if j.integrator is None or j.integrator in self.ready
                     or j.integrator not in self.claimed), self.waiting[0])  # fmt: skip
        self.waiting.remove(pick)
        if pick.integrator is not None:
            self.claimed.add(pick.integrator)
        return pick

    def finished(self, job: Job, ran: bool) -> None:
        """``job`` is done; ``ran``: its model compiled and ran (else its driver may still be uncompiled)."""
        if job.integrator is None:
            return
        if ran:
            self.ready.add(job.integrator)
        elif job.integrator not in self.ready:
            self.claimed.discard(job.integrator)
