"""The model format of one summary (pydantic, for the JSON Schema and the structure).

Names, expressions and the reduction's form are checked by :func:`.read.read_summary`,
which gives located messages with *did you mean* hints; pydantic only checks the types
here (so one mistake gets one message).
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import Field, WithJsonSchema

from ..schema.field_types import Expression, _Spec
from .reductions import reduction_schema

Reduction = Annotated[Any, WithJsonSchema(reduction_schema())]


class SummarySpec(_Spec):
    """A quantity of the run reduced to a number (or, without a reduction, taken at every row)."""

    name: str = Field(description="Name of the summary: a letter, then letters, digits or `_`; unique.")
    quantity: Expression | None = Field(
        None,
        description="A column of the run (coordinate, rate, `T`, `V`, `E`, `H`, `power_residual`, a constraint "
        "force, input, output, point or body column) or an expression of columns, `t` and parameters.",
    )
    reduction: Reduction = Field(
        None,
        description="`final`, `initial`, `{at: <time>}`, `max`, `min`, `max_abs`, `mean`, `rms` (time averages, "
        "trapezoidal rule), `drift` (max |x - x(0)|), `{time_of: <stop condition>}`; none: every row.",
    )
