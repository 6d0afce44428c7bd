"""The value types of the model format's fields, and the base of every section's pydantic model.

An expression is text or a finite number; an initial value is a number or a constant expression
of the parameters; numbers are strict and finite. A field with a long (mapping) form and a short
form picks its branch by ``_form``, so errors come from one branch only.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Union

from pydantic import BaseModel, ConfigDict, Field, PlainValidator, WithJsonSchema
from pydantic_core import PydanticCustomError

NAMES_IN_EXPRESSIONS = (
    "Names: parameters, coordinates `q` and their rates `q_dot`, definitions, inputs, "
    "the time `t` and the constants `pi` and `e`."
)


def _expression(value: Any) -> str | float | int:
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise PydanticCustomError("expression_type", "expected an expression (text or a number)")
    if isinstance(value, float) and not math.isfinite(value):
        raise PydanticCustomError("finite_number", "expected a finite number")
    return value


def _initial_value(value: Any) -> str | float | int:
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise PydanticCustomError("initial_value_type", "expected a number or an expression of the parameters")
    if isinstance(value, float) and not math.isfinite(value):
        raise PydanticCustomError("finite_number", "expected a finite number")
    return value


def _form(value: Any) -> str:
    """Pick the long (mapping) form or the short form, so errors come from one branch only."""
    return "mapping" if isinstance(value, dict) else "short"


Expression = Annotated[
    Union[str, float],
    PlainValidator(_expression),
    WithJsonSchema({"type": ["string", "number"]}),
]
InitialValue = Annotated[
    Union[str, float],
    PlainValidator(_initial_value),
    WithJsonSchema({"type": ["string", "number"]}),
]
"""A number, or a constant expression of the parameters and `pi`, `e` (evaluated per run)."""
Number = Annotated[float, Field(strict=True, allow_inf_nan=False)]
Positive = Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0)]
Unit = Annotated[str | None, Field(description="Unit, for plots and logs only (e.g. `m`, `rad/s`); not checked.")]
Description = Annotated[str | None, Field(description="Free text for people reading the model.")]
Matrix = Annotated[
    list[list[Expression]],
    Field(description="A matrix as a list of rows, each a list of expressions."),
]


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
