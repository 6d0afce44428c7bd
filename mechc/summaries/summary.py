"""A summary: a quantity of a run reduced to a number (or taken at every row).

The *quantity* is a column of the run (a coordinate, a rate, ``T``, ``V``, ``E``, ``H``,
``power_residual``, a constraint force, an input, an output, a point or body column) or
an expression of the columns, ``t`` and the parameters in mechc's expression language
(parsed, never executed). Where a parameter and a column share a name (a parameter
``T`` as a period), the name means the column.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..expr import Expression
from .array_evaluate import evaluate_array
from .reductions import Reduction
from .run_data import RunData


@dataclass(frozen=True)
class Quantity:
    """A column by name, or an expression of columns, ``t`` and parameters."""

    text: str
    expression: Expression | None = None  # None: the column named ``text`` (also a dotted body column)

    def values(self, run: RunData) -> np.ndarray:
        """The quantity at every row of ``run``."""
        if self.expression is None:
            return np.asarray(run.columns[self.text], dtype=float)
        values = {**run.parameters, **run.columns}
        result = evaluate_array(self.expression, values)
        return np.broadcast_to(result, run.times.shape).astype(float)


@dataclass(frozen=True)
class Summary:
    """``reduction(quantity)`` over a run; without a reduction, the quantity at every row.

    ``argument`` is the time of ``at`` (an expression of the parameters) or the stop
    condition name of ``time_of``; ``loc`` is where the summary stands in the model file.
    """

    name: str
    quantity: Quantity | None
    reduction: Reduction | None = None
    argument: Expression | str | None = None
    loc: tuple = ()

    @property
    def label(self) -> str:
        """How reports show it: ``drift(E)``, ``at(theta, 2.5)``, ``time_of(swung_up)``, ``theta``."""
        if self.reduction is None:
            return self.quantity.text if self.quantity else self.name
        if self.reduction.argument == "stop":
            return f"{self.reduction.name}({self.argument})"
        inner = self.quantity.text if self.quantity else ""
        if self.reduction.argument == "time":
            inner += f", {self.argument.text if isinstance(self.argument, Expression) else self.argument}"
        return f"{self.reduction.name}({inner})"

    @property
    def every_row(self) -> bool:
        return self.reduction is None

    def evaluate(self, run: RunData) -> float | np.ndarray:
        """The summary's value on ``run``: a float, or an array of one value per row without a reduction."""
        values = self.quantity.values(run) if self.quantity is not None else run.times
        if self.reduction is None:
            return values
        argument: object = self.argument
        if isinstance(argument, Expression):
            argument = float(evaluate_array(argument, dict(run.parameters)))
        return self.reduction.apply(values, run, argument)
