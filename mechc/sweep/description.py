"""The sweep description: its grammar and its located checks (pure Python, no numpy).

A sweep is the ``sweep:`` section of a model, or a file of its own holding the same keys::

    seed: 42                        # random draws and Latin hypercubes (default 0)
    product:                        # the top-level group: product, zip, random or latin_hypercube
      l2: {linspace: [0.5, 2.0, 100]}
      m1: [1.0, 2.0]                # a list of values
      zip: {theta1: [0.1, 0.2], theta2: {values: [0.3, 0.4]}}
      random: {runs: 10, g: {normal: [9.81, 0.01]}}
    summaries: {...}                # what each row reports (mechc.summaries)

Groups (the value of ``product``/``zip`` is a mapping of entries, or a list of such mappings):

- ``product``: every combination of its entries, the first varying slowest;
- ``zip``: its entries side by side (equal lengths);
- ``random: {runs: N, name: distribution, ...}``: N independent draws of each name;
- ``latin_hypercube: {runs: N, name: distribution, ...}``: N draws with each name's
  range cut into N strata of equal probability, each stratum hit exactly once.

An entry is ``name: axis`` or a nested group (its key is the group's kind). A name is a
parameter, a coordinate (its initial value) or a coordinate's rate ``q_dot``. An axis is
a list of numbers, ``{values: [...]}``, ``{linspace: [start, stop, n]}`` or
``{logspace: [start, stop, n]}`` (geometric, start and stop > 0). A distribution is one
of :data:`~mechc.sweep.distributions.DISTRIBUTIONS`, e.g. ``{normal: [mean, std]}``.

:func:`check_sweep` returns every problem as a located :class:`~mechc.errors.Diagnostic`;
:mod:`mechc.sweep.plan` turns a checked description into the runs' values.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Collection, Mapping
from typing import Any

from ..errors import Diagnostic, SourceSpan
from .distributions import DISTRIBUTIONS, argument_problem, is_finite_number

GROUPS = ("product", "zip", "random", "latin_hypercube")
AXES = ("values", "linspace", "logspace")
SETTINGS = ("seed", "summaries", "trajectories")
MAX_RUNS = 100_000_000
"""Most runs of one sweep: the inputs alone of more would take gigabytes before anything ran."""

Locate = Callable[[tuple, bool], SourceSpan | None]
"""``locate(loc, key)``: the span of the value (or, with ``key``, of the mapping key) at ``loc``."""


def check_sweep(data: Any, names: Collection[str], locate: Locate, prefix: tuple = (), *,
                row_bytes: int | None = None, trajectories: bool = False) -> list[Diagnostic]:  # fmt: skip
    """Every problem of the sweep description ``data`` (at ``prefix`` in its file); ``names`` are the sweepable names.

    ``row_bytes``: bytes of one run's stored trajectory (rows × columns × 8, at least); with it,
    the kept trajectories (the ``trajectories:`` setting, or every run when ``trajectories``
    is asked for on the command line) are refused beyond their ``max_size``.
    """
    checker = _Checker(names, locate)
    size = checker.sweep(data, prefix)
    if size is not None and row_bytes is not None and isinstance(data, Mapping):
        checker.trajectory_size(data.get("trajectories"), (*prefix, "trajectories"), size, row_bytes, trajectories)
    return checker.diagnostics


DEFAULT_TRAJECTORY_SIZE = 4 * 1024**3
"""Bytes of kept trajectories a sweep may write unless its ``trajectories: {max_size: ...}`` says otherwise."""


def parse_size(value: Any) -> int | None:
    """``"4GB"``, ``"512MiB"``, ``1e9`` -> bytes; None if it is not a size."""
    import re

    units = {"": 1, "b": 1, "kb": 10**3, "mb": 10**6, "gb": 10**9, "tb": 10**12, "kib": 2**10, "mib": 2**20,
             "gib": 2**30, "tib": 2**40}  # fmt: skip
    if is_finite_number(value):
        return int(value) if value > 0 else None
    match = re.fullmatch(r"\s*([0-9]+(?:\.[0-9]*)?(?:e[+-]?[0-9]+)?)\s*([a-z]*)\s*", str(value), re.IGNORECASE)
    if not match or match.group(2).lower() not in units or not float(match.group(1)) > 0:
        return None
    return int(float(match.group(1)) * units[match.group(2).lower()])


def kept_runs(setting: Any, runs: int) -> int:
    """How many runs keep their trajectory under a checked ``trajectories:`` setting."""
    chosen = setting.get("runs", "all") if isinstance(setting, Mapping) else "all"
    return runs if chosen == "all" else len(set(chosen))


class _Checker:
    def __init__(self, names: Collection[str], locate: Locate):
        self.names = tuple(names)
        self.locate = locate
        self.diagnostics: list[Diagnostic] = []
        self.seen: dict[str, tuple] = {}

    def error(self, loc: tuple, message: str, hint: str | None = None, *, key: bool = False) -> None:
        self.diagnostics.append(Diagnostic(message, self.locate(loc, key), hint))

    def sweep(self, data: Any, loc: tuple) -> int | None:
        """Check the whole description; its number of runs, or None when it is invalid."""
        if not isinstance(data, Mapping):
            self.error(loc, "a sweep must be a mapping", "write e.g. `product: {l2: {linspace: [0.5, 2.0, 100]}}`")
            return None
        groups = [key for key in data if key in GROUPS]
        for key in data:
            if key not in GROUPS and key not in SETTINGS:
                close = difflib.get_close_matches(str(key), GROUPS + SETTINGS, n=1)
                hint = f"did you mean `{close[0]}`?" if close else f"a sweep has {_listed(GROUPS + SETTINGS)}"
                self.error((*loc, key), f"unknown sweep field `{key}`", hint, key=True)
        if "seed" in data and not (isinstance(data["seed"], int) and not isinstance(data["seed"], bool)
                                   and data["seed"] >= 0):  # fmt: skip
            self.error((*loc, "seed"), f"the seed must be a whole number >= 0; got {data['seed']!r}", "write e.g. `seed: 42`")
        if len(groups) != 1:
            where = (*loc, groups[1]) if groups else loc
            self.error(where, f"a sweep has exactly one top-level group ({_listed(GROUPS)}); got {len(groups)}",
                       "put the groups inside one `product:` (every combination) or `zip:` (side by side)",
                       key=bool(groups))  # fmt: skip
            return None
        size = self.group(groups[0], data[groups[0]], (*loc, groups[0]))
        if size is not None and size > MAX_RUNS:
            self.error((*loc, groups[0]), f"the sweep has {size:,} runs, more than {MAX_RUNS:,}",
                       "split it into several sweeps (each a file of its own), or use random draws", key=True)  # fmt: skip
            return None
        if "trajectories" in data and not self.trajectory_setting(data["trajectories"], (*loc, "trajectories"), size):
            return None
        return size

    def trajectory_setting(self, value: Any, loc: tuple, size: int | None) -> bool:
        example = "write e.g. `trajectories: {runs: [0, 10, 20], max_size: 2GB}` (runs: `all` or run indices)"
        if not isinstance(value, Mapping) or set(value) - {"runs", "max_size"}:
            self.error(loc, "`trajectories` takes `runs` and `max_size`", example, key=True)
            return False
        runs = value.get("runs", "all")
        if runs != "all" and not (isinstance(runs, list) and runs and all(
                isinstance(k, int) and not isinstance(k, bool) and 0 <= k < (size or MAX_RUNS) for k in runs)):  # fmt: skip
            self.error((*loc, "runs"), f"`runs` must be `all` or a list of run indices from 0 to {(size or 1) - 1}; "
                       f"got {runs!r}", example)  # fmt: skip
            return False
        if "max_size" in value and parse_size(value["max_size"]) is None:
            self.error((*loc, "max_size"), f"`max_size` must be a size such as 2GB or 512MiB; got {value['max_size']!r}",
                       example)  # fmt: skip
            return False
        return True

    def trajectory_size(self, value: Any, loc: tuple, runs: int, row_bytes: int, asked: bool) -> None:
        if value is None and not asked:
            return
        kept = kept_runs(value, runs)
        bound = parse_size(value.get("max_size")) if isinstance(value, Mapping) and "max_size" in value else None
        bound = bound or DEFAULT_TRAJECTORY_SIZE
        needed = kept * row_bytes
        if needed > bound:
            self.error(loc if value is not None else loc[:-1], f"the kept trajectories of {kept:,} runs need at least "
                       f"{format_bytes(needed)}, more than max_size = {format_bytes(bound)}",
                       "keep fewer runs (`trajectories: {runs: [0, 10, 20]}`), log fewer rows (a larger dt), "
                       "or raise `trajectories: {max_size: ...}`", key=True)  # fmt: skip

    def group(self, kind: str, value: Any, loc: tuple) -> int | None:
        """Check group ``kind`` at ``loc``; its number of runs, or None when it is invalid."""
        if kind in ("random", "latin_hypercube"):
            return self.draws(kind, value, loc)
        parts = value if isinstance(value, list) else [value]
        sizes: list[int | None] = []
        for index, part in enumerate(parts):
            where = (*loc, index) if isinstance(value, list) else loc
            if not isinstance(part, Mapping) or not part:
                self.error(where, f"`{kind}` needs a non-empty mapping of names to values (or a list of them)",
                           f"write e.g. `{kind}: {{l2: [0.5, 1.0], m1: [1.0, 2.0]}}`", key=not isinstance(value, list))  # fmt: skip
                return None
            for key, entry in part.items():
                if key in GROUPS:
                    sizes.append(self.group(key, entry, (*where, key)))
                else:
                    sizes.append(self.axis(key, entry, (*where, key)))
        if any(size is None for size in sizes):
            return None
        if kind == "product":
            total = 1
            for size in sizes:
                total *= size  # type: ignore[operator]
            return total
        if len(set(sizes)) > 1:
            self.error(loc, f"the entries of `zip` have different lengths ({', '.join(map(str, sizes))})",
                       "give every entry of a `zip` the same number of values, or use `product`", key=True)  # fmt: skip
            return None
        return sizes[0]

    def name(self, key: Any, loc: tuple) -> bool:
        if key not in self.names:
            close = difflib.get_close_matches(str(key), self.names, n=1, cutoff=0.5)
            hint = f"did you mean `{close[0]}`?" if close else f"the sweepable names are {_listed(self.names)}"
            self.error(loc, f"`{key}` is not a parameter, coordinate or rate of the model", hint, key=True)
            return False
        if key in self.seen:
            self.error(loc, f"`{key}` is swept twice", "sweep each name once; combine values with `product` or `zip`",
                       key=True)  # fmt: skip
            return False
        self.seen[key] = loc
        return True

    def axis(self, key: Any, value: Any, loc: tuple) -> int | None:
        known = self.name(key, loc)
        if isinstance(value, Mapping) and len(value) == 1 and next(iter(value)) in AXES:
            form, arguments = next(iter(value.items()))
            loc = (*loc, form)
        elif isinstance(value, list):
            form, arguments = "values", value
        else:
            self.error(loc, f"`{key}` needs a list of values, `values`, `linspace` or `logspace`",
                       f"write e.g. `{key}: {{linspace: [0.5, 2.0, 100]}}` or `{key}: [1.0, 2.0]`"
                       + ("; random draws go in a `random:` or `latin_hypercube:` group" if
                          isinstance(value, Mapping) and set(value) & set(DISTRIBUTIONS) else ""))  # fmt: skip
            return None
        if not isinstance(arguments, list) or not arguments:
            self.error(loc, f"the grid of `{key}` is empty", f"give `{key}` at least one value, e.g. `[1.0]`")
            return None
        for index, number in enumerate(arguments):
            if not is_finite_number(number):
                self.error((*loc, index), f"`{number!r}` is not a finite number", "write a number such as `1.5`")
                return None
        if form == "values":
            return len(arguments) if known else None
        if len(arguments) != 3:
            self.error(loc, f"`{form}` takes [start, stop, n]; got {len(arguments)} values", f"write `{form}: [0.5, 2.0, 100]`")
            return None
        start, stop, count = arguments
        if not isinstance(count, int) or count < 1:
            message = "the grid is empty" if isinstance(count, int) else "the number of values must be a whole number"
            self.error((*loc, 2), f"{message} (n = {count!r})", f"write a whole number n >= 1, e.g. `{form}: [{start}, {stop}, 10]`")
            return None
        if form == "logspace" and not (start > 0 and stop > 0):
            self.error(loc, f"`logspace` needs start and stop > 0; got [{start}, {stop}]", "use `linspace` to cross zero")
            return None
        return count if known else None

    def draws(self, kind: str, value: Any, loc: tuple) -> int | None:
        example = f"write e.g. `{kind}: {{runs: 100, g: {{normal: [9.81, 0.01]}}}}`"
        if not isinstance(value, Mapping):
            self.error(loc, f"`{kind}` needs a mapping with `runs` and names to distributions", example, key=True)
            return None
        runs = value.get("runs")
        if not (isinstance(runs, int) and not isinstance(runs, bool) and runs >= 1):
            self.error((*loc, "runs") if "runs" in value else loc, f"`{kind}` needs `runs`, a whole number >= 1; got {runs!r}",
                       example, key="runs" not in value)  # fmt: skip
            runs = None
        entries = [key for key in value if key != "runs"]
        if not entries:
            self.error(loc, f"`{kind}` draws no name", example, key=True)
            return None
        valid = True
        for key in entries:
            valid = self.distribution(key, value[key], (*loc, key)) and valid
        return runs if valid else None

    def distribution(self, key: Any, value: Any, loc: tuple) -> bool:
        known = self.name(key, loc)
        if not (isinstance(value, Mapping) and len(value) == 1 and next(iter(value)) in DISTRIBUTIONS):
            given = next(iter(value), None) if isinstance(value, Mapping) else None
            close = difflib.get_close_matches(str(given), list(DISTRIBUTIONS), n=1) if given is not None else []
            hint = f"did you mean `{close[0]}`?" if close else f"the distributions are {_listed(DISTRIBUTIONS)}"
            what = f"unknown distribution `{given}`" if given is not None else f"`{key}` needs a distribution"
            self.error((*loc, given) if given is not None else loc, what, hint + f", e.g. `{key}: {{normal: [1.0, 0.1]}}`",
                       key=given is not None)  # fmt: skip
            return False
        name, arguments = next(iter(value.items()))
        loc = (*loc, name)
        if not isinstance(arguments, list) or not all(is_finite_number(a) for a in arguments):
            self.error(loc, f"the arguments of `{name}` must be a list of finite numbers",
                       f"write `{name}: [{', '.join(DISTRIBUTIONS[name])}]` with numbers")  # fmt: skip
            return False
        problem = argument_problem(name, arguments)
        if problem is not None:
            self.error(loc, f"invalid distribution: {problem}", f"write `{name}: [{', '.join(DISTRIBUTIONS[name])}]`")
            return False
        return known


def sweepable_names(data: Mapping[str, Any]) -> tuple[str, ...]:
    """The names a sweep may vary in the model ``data`` (plain data): parameters, coordinates, rates, other states."""
    names: list[str] = list(data.get("parameters") or {})
    coordinates = list(data.get("coordinates") or {})
    names += coordinates + [f"{q}_dot" for q in coordinates]
    for section, field in (("hamiltonian", "momenta"), ("port_hamiltonian", "states")):
        block = data.get(section)
        if isinstance(block, Mapping) and isinstance(block.get(field), Mapping):
            names += [str(name) for name in block[field]]
    return tuple(dict.fromkeys(str(name) for name in names))


def format_bytes(count: float) -> str:
    """``1.5 GiB``: a byte count for people."""
    for unit in ("bytes", "KiB", "MiB", "GiB", "TiB"):
        if count < 1024 or unit == "TiB":
            return f"{count:.3g} {unit}" if unit != "bytes" else f"{int(count)} bytes"
        count /= 1024
    raise AssertionError("unreachable")


def _listed(names) -> str:
    return ", ".join(f"`{name}`" for name in names)
