"""The sweep of ``mechc sweep``: a file of its own, the command line's ``--grid``/``--draw``, or the model's section.

``--grid NAME=FORM:ARGS`` adds a grid (``l2=linspace:0.5,2,100``, ``l2=logspace:0.1,10,5``,
``m1=values:1,2,3``); the grids are crossed (``product``), or zipped with ``--zip``.
``--draw NAME=DIST:ARGS`` (``g=normal:9.81,0.01``) draws ``--runs`` values, independently
or as a Latin hypercube (``--latin-hypercube``); the draws are zipped together and crossed
with the grids. Either replaces the model's ``sweep:`` section, as a SWEEP file does.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from ..errors import ModelError, SimulationError


def description_from_options(grids: list[str], draws: list[str], *, runs: int | None, seed: int | None,
                             latin_hypercube: bool, zipped: bool) -> dict[str, Any] | None:  # fmt: skip
    """The sweep the options describe, or None when they describe none (then ``--runs`` etc. must be absent)."""
    if not grids and not draws:
        if runs is not None or latin_hypercube:
            raise SimulationError("--runs and --latin-hypercube apply to --draw: add e.g. --draw g=normal:9.81,0.01")
        return None
    entries: dict[str, Any] = {}
    for text in grids:
        name, form, arguments = _split("--grid", text, "l2=linspace:0.5,2.0,100")
        if form not in ("linspace", "logspace", "values"):
            raise SimulationError(f"--grid {text}: unknown grid `{form}`; use linspace, logspace or values, "
                                  "e.g. --grid l2=linspace:0.5,2.0,100")  # fmt: skip
        if form != "values" and len(arguments) == 3 and float(arguments[2]).is_integer():
            arguments[2] = int(arguments[2])
        entries[name] = {form: arguments}
    if draws:
        if runs is None:
            raise SimulationError("--draw needs --runs, the number of draws, e.g. --runs 1000")
        block: dict[str, Any] = {"runs": runs}
        for text in draws:
            name, form, arguments = _split("--draw", text, "g=normal:9.81,0.01")
            block[name] = {form: arguments}
        entries["latin_hypercube" if latin_hypercube else "random"] = block
    description: dict[str, Any] = {"zip" if zipped else "product": entries}
    if seed is not None:
        description["seed"] = seed
    return description


def summaries_from_options(texts: list[str]) -> list[dict[str, Any]]:
    """``--summary E_drift=drift:E`` -> ``[{"name": "E_drift", "quantity": "E", "reduction": "drift"}]``."""
    items = []
    for text in texts:
        name, equals, rest = text.partition("=")
        reduction, colon, quantity = rest.partition(":")
        if not equals or not colon or not name.strip() or not quantity.strip():
            raise SimulationError(f"--summary expects NAME=REDUCTION:QUANTITY; got `{text}`. Example: --summary E_drift=drift:E")
        items.append({"name": name.strip(), "quantity": quantity.strip(), "reduction": reduction.strip()})
    return items


def load_sweep_file(path: Path, names: tuple[str, ...], row_bytes: int | None, trajectories: bool) -> dict[str, Any]:
    """A sweep file (the keys of a ``sweep:`` section at its top level), checked with located errors."""
    from ..source import load_source
    from ..sweep.description import check_sweep

    source = load_source(path)
    problems = check_sweep(source.data, names, lambda loc, key: source.key_span(loc) if key else source.span(loc),
                           row_bytes=row_bytes, trajectories=trajectories)  # fmt: skip
    if problems:
        raise ModelError(problems)
    return source.data


def _split(option: str, text: str, example: str) -> tuple[str, str, list[float]]:
    name, equals, rest = text.partition("=")
    form, colon, values = rest.partition(":")
    if not equals or not colon or not name.strip():
        raise SimulationError(f"{option} expects NAME=FORM:ARGS; got `{text}`. Example: {option} {example}")
    numbers = []
    for value in values.split(","):
        try:
            number = float(value)
        except ValueError:
            number = math.nan
        if not math.isfinite(number):
            raise SimulationError(f"{option} {text}: `{value.strip()}` is not a finite number. Example: {option} {example}")
        numbers.append(number)
    return name.strip(), form.strip(), numbers
