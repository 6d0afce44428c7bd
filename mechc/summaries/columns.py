"""Every column a run has, by name, for the summaries of checks and sweeps alike.

    t                      the output times
    <state>                the coordinates and their rates (or momenta)
    <observed>             T, V, E, H, power_residual, the constraint forces λ, inputs, outputs, points
    lambda_<c>             the constraint force of constraint ``c`` again, under the name the notes use
    <body>.<suffix>        the body pose and angular-velocity columns (``mechc.log.body_columns``)

The first three come with every run; the ``lambda_`` aliases and the body columns are
computed from a finished run only when a summary reads one (the body columns cost a
kernel call and numpy work per row).
"""

from __future__ import annotations

from collections.abc import Collection, Iterable
from typing import Any


def run_columns(compiled: Any) -> tuple[str, ...]:
    """Every column a summary may name: ``t``, the state, the observed quantities, ``lambda_<c>``, body columns."""
    from ..log.body_columns import body_column_names

    names = ("t",) + tuple(compiled.state_names) + tuple(compiled.observed_names)
    names += tuple(lambda_aliases(compiled))
    rates = any(name.endswith("_dot") for name in compiled.state_names)
    for body in getattr(compiled.module, "BODY_NAMES", ()):
        names += body_column_names(body, rates=rates)
    return names


def lambda_aliases(compiled: Any) -> dict[str, str]:
    """``lambda_<c>`` -> ``c`` for each constraint whose force is an observed column."""
    from ..schema.dynamics import constraints_of

    return {f"lambda_{c.name}": c.name for c in constraints_of(compiled.model.dynamics)
            if c.name in compiled.observed_names}  # fmt: skip


def columns_read(quantities: Iterable[Any]) -> set[str]:
    """The column names that ``quantities`` (:class:`~mechc.summaries.Quantity`, or None) read."""
    names: set[str] = set()
    for quantity in quantities:
        if quantity is not None:
            names |= {quantity.text} if quantity.expression is None else set(quantity.expression.names)
    return names


def extra_columns(compiled: Any, run: Any, wanted: Collection[str]) -> dict:
    """The ``lambda_`` aliases, and the body columns when ``wanted`` names one, of the finished ``run``."""
    extra = {alias: run.column(name) for alias, name in lambda_aliases(compiled).items() if name in run.names}
    if any("." in name for name in wanted):
        from ..log.body_columns import body_columns

        bodies = body_columns(compiled, run)
        if not bodies and len(run.times) == 0:  # a run without rows: empty columns, so that reductions give NaN
            import numpy as np

            bodies = {name: np.empty(0) for name in run_columns(compiled) if "." in name}
        extra.update(bodies)
    return extra


def columns_hint(columns: Collection[str]) -> str:
    """The columns there are, as a hint: each body's columns once, as ``<body>.x, .y, ...``."""
    plain = [c for c in columns if "." not in c and c != "t"]
    bodies: dict[str, list[str]] = {}
    for column in columns:
        if "." in column:
            body, suffix = column.split(".", 1)
            bodies.setdefault(body, []).append(suffix)
    parts = [", ".join(f"`{c}`" for c in plain)] if plain else []
    if bodies:
        suffixes = next(iter(bodies.values()))
        shown = ", ".join(f"`{b}`" for b in bodies)
        parts.append(f"for each body ({shown}): " + ", ".join(f"`.{s}`" for s in suffixes))
    return "the columns are: " + "; ".join(parts) if parts else "the run has no columns"
