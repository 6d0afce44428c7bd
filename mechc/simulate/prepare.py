"""Compile ahead of a run what it will need, and say what that cost: the model's kernels and one driver.

A run needs the model's ``rhs`` and ``observe`` kernels (and ``events``, ``project`` and
the structure kernels when it uses them), compiled once per model (straight-line kernels
through LLVM IR, the others by numba: ``codegen/native.py``), and one
integrator driver, compiled once for every model. Both are cached on disk, so each is
paid once; :func:`prepare` does it before the run, so that a caller (the CLI) can show
what is being compiled and the time of the run stays the time of the run.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Prepared:
    """One thing :func:`prepare` compiled or loaded: ``what`` ("kernel `rhs`", "the rk4 driver")."""

    what: str
    seconds: float
    from_cache: bool
    per_model: bool  # a model's kernel (once per model) or a driver (once for every model)


def kernels_for(compiled, integrator, *, projection: bool = False) -> tuple[str, ...]:
    """The names of the model's kernels a run of ``integrator`` calls."""
    kernels = compiled.kernels
    wanted = ["rhs", "observe", "events"]
    if projection:
        wanted.append("project")
    if getattr(integrator, "name", "") == "discrete_gradient":
        wanted += ["hamiltonian_gradient", "structure"]
    return tuple(name for name in wanted if kernels.has(name))


def prepare(compiled, integrator, *, projection: bool = False, report: Callable[[str], None] | None = None) -> list[Prepared]:
    """Compile (or load from numba's cache) every kernel and the driver a run of ``integrator`` needs.

    ``report(text)`` is told what comes next, before it starts (for a status line).
    """
    from .driver_module import is_driver_cached

    report = report or (lambda text: None)
    kernels = compiled.kernels
    done = []
    for name in kernels_for(compiled, integrator, projection=projection):
        if kernels.is_cached(name):
            continue
        how = "LLVM" if kernels.is_straight_line(name) else "numba"
        report(f"{how}: the model's kernel `{name}` (compiled once per model, then cached)")
        started = time.perf_counter()
        native = kernels.machine(name)
        done.append(Prepared(f"kernel `{name}`", time.perf_counter() - started, native.cache_hits > 0, True))
    cached = is_driver_cached(integrator.DRIVER)
    if not cached:
        report(f"numba: the {integrator.name} driver (compiled once for every model, then cached)")
    started = time.perf_counter()
    # A one-point run calls the driver once: it is compiled, or loaded from numba's cache, now.
    integrator.run(kernels, compiled.initial_state.copy(), compiled.parameters(), np.zeros(1), 1,
                   np.asarray(compiled.event_directions, dtype=np.int64), projection=projection, observe=True)  # fmt: skip
    done.append(Prepared(f"the {integrator.name} driver", time.perf_counter() - started, cached, False))
    return done


def summary(prepared: list[Prepared], cache_dir) -> str:
    """One line: what was compiled (with times) and what came from the cache."""
    compiled = [p for p in prepared if not p.from_cache]
    if not compiled:
        return f"kernels and driver loaded from the cache ({cache_dir})"
    parts = []
    model = [p for p in compiled if p.per_model]
    if model:
        listed = ", ".join(f"{p.what.removeprefix('kernel ')} {p.seconds:.2f} s" for p in model)
        parts.append(f"compiled the model's kernels {listed} (once per model)")
    drivers = [p for p in compiled if not p.per_model]
    if drivers:
        parts.append(", ".join(f"{p.what} {p.seconds:.2f} s" for p in drivers) + " (once for every model)")
    return "; ".join(parts) + f"; cached in {cache_dir}"
