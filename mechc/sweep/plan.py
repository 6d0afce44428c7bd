"""A checked sweep description as numbers: one array of values per swept name, one entry per run.

Rules (``mechc.sweep.description`` has the grammar):

- ``product`` of entries with n_1, ..., n_k values has n_1 ⋯ n_k runs, the first entry
  varying slowest (the order of ``itertools.product``);
- ``zip`` of entries of n values each has n runs;
- ``random`` draws ``runs`` values of each name independently, x = F⁻¹(u) with u uniform;
- ``latin_hypercube`` with N runs: for each name a random permutation π of 0..N−1 and
  u_k = (π_k + v_k) / N with v_k uniform, x_k = F⁻¹(u_k): every stratum [j/N, (j+1)/N)
  of every name's probability is hit exactly once.

Random numbers: block b (the random and Latin-hypercube groups numbered in the order
of the file, from 0) draws from PCG64 seeded by ``SeedSequence(seed, spawn_key=(b,))``,
so a seed reproduces every run, and adding a block never changes another's draws. The
uniform numbers are (k + ½) / 2⁵³ with k a random 53-bit integer: strictly inside (0, 1),
so a quantile is never infinite.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from .description import GROUPS
from .distributions import quantile

_FRACTION_BITS = 53


@dataclass(frozen=True)
class SweepPlan:
    """The runs of a sweep: ``values[name][k]`` is ``name`` in run k; every array has ``runs`` entries."""

    values: dict[str, np.ndarray]
    runs: int

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.values)

    def run_inputs(self, k: int) -> dict[str, float]:
        """The swept values of run ``k``."""
        return {name: float(column[k]) for name, column in self.values.items()}

    def chunk(self, start: int, stop: int) -> "SweepPlan":
        """Runs ``start`` to ``stop`` − 1 (for workers: a chunk carries its own values)."""
        return SweepPlan({name: column[start:stop] for name, column in self.values.items()}, max(0, min(stop, self.runs) - start))


def plan_sweep(description: Mapping[str, Any]) -> SweepPlan:
    """The values of every run of a checked sweep description (``check_sweep`` found nothing)."""
    seed = int(description.get("seed", 0))
    kind = next(key for key in description if key in GROUPS)
    counter = [0]
    columns = _group(kind, description[kind], seed, counter)
    runs = len(next(iter(columns.values()))) if columns else 0
    return SweepPlan({name: np.ascontiguousarray(column, dtype=np.float64) for name, column in columns.items()}, runs)


def from_columns(values: Mapping[str, Any]) -> SweepPlan:
    """A plan from explicit values (the Python API): ``{"l2": [0.5, 1.0], "m1": [1, 2]}`` zipped, equal lengths."""
    columns = {name: np.atleast_1d(np.asarray(column, dtype=np.float64)).ravel() for name, column in values.items()}
    lengths = {len(column) for column in columns.values()}
    if len(lengths) > 1:
        from ..errors import SimulationError

        shown = ", ".join(f"{name}: {len(column)}" for name, column in columns.items())
        raise SimulationError(f"the swept values have different lengths ({shown}); give every name one value per run")
    return SweepPlan(columns, lengths.pop() if lengths else 0)


def _group(kind: str, value: Any, seed: int, counter: list[int]) -> dict[str, np.ndarray]:
    if kind in ("random", "latin_hypercube"):
        block = counter[0]
        counter[0] += 1
        return _draws(kind, value, np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(block,)))))
    parts: list[dict[str, np.ndarray]] = []
    for mapping in value if isinstance(value, list) else [value]:
        for key, entry in mapping.items():
            parts.append(_group(key, entry, seed, counter) if key in GROUPS else {key: _axis(entry)})
    if kind == "zip":
        return {name: column for part in parts for name, column in part.items()}
    return _product(parts)


def _product(parts: list[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """Every combination of the parts' runs, the first part varying slowest."""
    sizes = [len(next(iter(part.values()))) for part in parts]
    total = int(np.prod(sizes, dtype=np.int64))
    result: dict[str, np.ndarray] = {}
    repeat_each = total
    for part, size in zip(parts, sizes):
        repeat_each //= size
        index = np.tile(np.repeat(np.arange(size), repeat_each), total // (size * repeat_each))
        for name, column in part.items():
            result[name] = column[index]
    return result


def _axis(entry: Any) -> np.ndarray:
    if isinstance(entry, list):
        return np.asarray(entry, dtype=np.float64)
    form, arguments = next(iter(entry.items()))
    if form == "values":
        return np.asarray(arguments, dtype=np.float64)
    start, stop, count = arguments
    if form == "linspace":
        return np.linspace(float(start), float(stop), int(count))
    return np.geomspace(float(start), float(stop), int(count))


def _draws(kind: str, value: Mapping[str, Any], rng: np.random.Generator) -> dict[str, np.ndarray]:
    runs = int(value["runs"])
    columns = {}
    for name, distribution in value.items():
        if name == "runs":
            continue
        (form, arguments), = distribution.items()
        u = _uniform(rng, runs)
        if kind == "latin_hypercube":
            u = (rng.permutation(runs) + u) / runs
        columns[name] = quantile(form, [float(a) for a in arguments], u)
    return columns


def _uniform(rng: np.random.Generator, n: int) -> np.ndarray:
    """n numbers uniform strictly inside (0, 1): (k + 1/2) / 2**53."""
    return (rng.integers(0, 2**_FRACTION_BITS, size=n, dtype=np.int64) + 0.5) / 2.0**_FRACTION_BITS
