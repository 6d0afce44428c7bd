"""Which model a worker of ``mechc check -j N`` runs next: the drivers first, then longest first.

On an empty cache most of a ``mechc check`` is numba compiling the integrator drivers, once
per installation each (dopri5, rk4, implicit midpoint, Störmer-Verlet, discrete gradient:
1.4-2.8 s of CPU apiece alone, 10.4 of the 14-15 CPU seconds of the 33 shipped models); the
models' own kernels take 0.03-0.3 s each, about 1 s for a projection kernel with loops. A
driver is compiled by one process at a time (the lock in ``mechc.simulate.driver_module``):
a second process that needs it waits, then loads it. So:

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


# What the numba cfunc of a projection kernel costs (loops over four rows or more: with up to three of each
# kind it is written out straight, ``codegen/unrolled_projection.py``, and costs like any kernel), in the units
# of ``estimate``: about 1 s of CPU, where 5,000 units of straight-line kernels take 0.2-0.3 s (measured,
# cold, benchmarks/check_timeline.py).
PROJECTION_COST = 20_000.0
# What deriving an energy-shaping controller costs (``controller:``: sympy solves the matching conditions),
# likewise: 0.2-0.36 s for each of the three shipped models with one, the rest derive in 0.03-0.1 s.
CONTROLLER_COST = 6_000.0


def estimate(text: str) -> tuple[str | None, float]:
    """(integrator, cost) of the model in ``text``, read with a safe YAML loader (nothing validated).

    cost = characters outside comments and white space × (1 + number of bodies): a model's generated code
    grows with its expressions, and each body adds rotations composed down its chain (the
    shipped models' cold kernel compiles rank so, aircraft and spherical pendulum first); plus
    ``PROJECTION_COST`` when its run projects the state onto constraints after every step (a quaternion
    attitude, or ``constraint_projection: true``) with loops, which numba compiles, and ``CONTROLLER_COST``
    for an energy-shaping controller.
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
    cost = float(len("".join(_COMMENT.sub("", text).split()))) * (1 + len(bodies))
    cost += PROJECTION_COST if _projects(simulate, bodies, data) else 0.0
    return str(integrator), cost + (CONTROLLER_COST if data.get("controller") else 0.0)


def _projects(simulate: dict, bodies: dict, data: dict) -> bool:
    """Whether a run of the model projects its state after every step (``simulate.run``: a quaternion attitude,
    i.e. a `spherical` joint or a `free` one with three coordinates or `attitude: quaternion`, or constraints
    and ``constraint_projection: true``) with the loops of the general kernel: more rows of a kind than
    ``MOST_ROWS`` (a position row per unit quaternion and per holonomic constraint, a velocity row per
    constraint; counted here as one per quaternion and per constraint, which overstates only nonholonomic
    constraints beside quaternions)."""
    from ..codegen.unrolled_projection import MOST_ROWS

    quaternions = sum(map(_quaternion, bodies.values()))
    constraints = len(data.get("constraints") or []) if isinstance(data.get("constraints"), list) else 0
    projects = quaternions > 0 or (simulate.get("constraint_projection") is True and constraints > 0)
    return projects and quaternions + constraints > MOST_ROWS


def _quaternion(body) -> bool:
    joint = body.get("joint") if isinstance(body, dict) else None
    if not isinstance(joint, dict):
        return False
    coordinates = joint.get("coordinates")
    free_quaternion = joint.get("attitude") == "quaternion" or (joint.get("attitude") is None and
                                                                 isinstance(coordinates, list) and len(coordinates) == 3)  # fmt: skip
    return joint.get("type") == "spherical" or (joint.get("type") == "free" and free_quaternion)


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
