"""The model format's ``tables`` section (pydantic): tabulated data and how it is interpolated.

Grid and value lists are typed loosely here; their lengths, order and finiteness are checked
by ``tables.py`` with located messages (an inline value at its list item, a CSV value at its
line and column of the file).
"""

from __future__ import annotations

from typing import Any, Literal, Union

from pydantic import Field

from .field_types import Description, Expression, _Spec


class TableSpec(_Spec):
    """A 1-D or 2-D table, linearly interpolated at its `input`(s); usable by name in expressions."""

    input: Union[Expression, list[Expression]] = Field(
        description="Where the table is read: one expression (1-D) or two [x, y] (2-D, bilinear), of `t`, "
        "parameters, coordinates, rates, definitions and inputs."
    )
    outside: Literal["clamp", "extrapolate", "error"] = Field(
        description="Beyond the grid: `clamp` (the end value), `extrapolate` (the end segment's line), or `error` "
        "(the run stops at the stop condition `<table>_outside`, and a start outside is refused)."
    )
    x: list[Any] | None = Field(None, description="Grid of the (first) input, strictly increasing.")
    y: list[Any] | None = Field(None, description="Grid of the second input of a 2-D table, strictly increasing.")
    values: list[Any] | None = Field(
        None, description="The tabulated values: one per x (1-D), or one row of len(y) per x (2-D)."
    )
    file: str | None = Field(
        None, description="A CSV file beside the model (relative path inside the model's folder) instead of "
        "`x`, `y`, `values`: with `columns: [x, value]` two columns by header name; without, a 2-D grid whose "
        "first row holds the y grid (after a corner cell) and whose rows start with their x."
    )
    columns: list[str] | None = Field(None, description="The header names of the x and value columns of `file`.")
    description: Description = None
