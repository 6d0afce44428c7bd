"""Cross-reference pass of the ``tables`` section: each table's grid, values and input, checked.

A table is a name whose value is the linear (1-D) or bilinear (2-D) interpolation of tabulated
values at its input expression(s), with a declared behaviour beyond the grid (``outside``).
Data comes inline (``x``, ``y``, ``values``) or from a CSV file beside the model, read at
validation (``source/table_file.py``). Refused, each where it is written (the list item, or
the line and column of the CSV file): a grid that is not strictly increasing or has fewer than
two points, a value that is not a finite number, a row of the wrong length, a header column
that does not exist; and an input that uses another table (directly or through definitions
and inputs), which could form a loop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import Diagnostic, ModelError, SourceSpan
from ..expr import Expression
from .expressions import ExpressionReader

MAX_TABLE_POINTS = 100_000
"""Values in one table: bounds validation, code size and compile time."""


@dataclass(frozen=True)
class Table:
    """A validated table: ``grids`` (one per input) and ``values`` (a tuple, or a tuple of rows for 2-D)."""

    name: str
    inputs: tuple[Expression, ...]
    grids: tuple[tuple[float, ...], ...]
    values: tuple
    outside: str

    @property
    def names(self) -> frozenset[str]:
        """The names its inputs use (for ordering it among definitions and inputs)."""
        return frozenset().union(*(e.names for e in self.inputs))

    def canonical(self) -> dict:
        """The data as plain lists, for the cache key (a CSV file's content shapes the generated code)."""
        return {"grids": [list(g) for g in self.grids],
                "values": [list(r) for r in self.values] if len(self.grids) == 2 else list(self.values)}  # fmt: skip


class _Problem(Exception):
    def __init__(self, span: SourceSpan | None, message: str, hint: str | None = None):
        super().__init__(message)
        self.diagnostic = Diagnostic(message, span, hint)


def read_tables(reader: ExpressionReader, names: dict[str, set[str]], signals: set[str],
                table_users: dict[str, set[str]]) -> dict[str, Table]:  # fmt: skip
    """The valid tables of the file (problems appended to ``reader.diagnostics``).

    ``table_users`` maps each definition and input to the tables it uses, directly or through others.
    """
    data = reader.source.data.get("tables")
    if not isinstance(data, dict):
        return {}
    tables = {}
    for name, spec in data.items():
        if not isinstance(spec, dict):
            continue  # pydantic reports it
        try:
            table = _table(reader, name, spec, signals, names.get("tables", set()), table_users)
        except _Problem as problem:
            reader.diagnostics.append(problem.diagnostic)
            continue
        except ModelError as error:  # the CSV file cannot be read
            reader.diagnostics.extend(d if d.span else Diagnostic(d.message, reader.source.span(("tables", name, "file")),
                                                                  d.hint) for d in error.diagnostics)  # fmt: skip
            continue
        if table is not None:
            tables[name] = table
    return tables


def _table(reader, name, spec, signals, table_names, table_users) -> Table | None:
    loc = ("tables", name)
    source = reader.source
    raw_inputs = spec.get("input")
    inputs_loc = [loc + ("input",)] if not isinstance(raw_inputs, list) else [loc + ("input", k) for k in range(len(raw_inputs))]
    raw_list = raw_inputs if isinstance(raw_inputs, list) else [raw_inputs]
    if not 1 <= len(raw_list) <= 2:
        raise _Problem(source.span(loc + ("input",)), f"a table has one or two inputs, got {len(raw_list)}",
                       "write `input: alpha` (1-D) or `input: [mach, alpha]` (2-D)")
    inputs = []
    for at, value in zip(inputs_loc, raw_list):
        expression = reader.read(at, value, signals)
        if expression is None:
            return None
        used = sorted((expression.names & table_names) | {t for n in expression.names for t in table_users.get(n, ())})
        if used:
            raise _Problem(source.span(at), f"the input of table `{name}` uses the table `{used[0]}`",
                           "a table is read at inputs of the state, parameters and other signals, not of tables")
        inputs.append(expression)
    has_inline = any(spec.get(k) is not None for k in ("x", "y", "values"))
    if spec.get("file") is not None and has_inline:
        raise _Problem(source.span(loc + ("file",)), "give a table's data inline (`x`, `values`) or as a `file`, "
                       "not both", "remove `file`, or `x`, `y` and `values`")
    if spec.get("file") is not None:
        grids, values = _from_file(reader, loc, spec, len(inputs))
    else:
        grids, values = _inline(reader, loc, spec, len(inputs))
    return Table(name, tuple(inputs), grids, values, spec.get("outside"))


def _inline(reader, loc, spec, dimension):
    source = reader.source
    for key in ("x", "values") + (("y",) if dimension == 2 else ()):
        if spec.get(key) is None:
            raise _Problem(source.key_span(loc), f"table `{loc[1]}` needs `{key}` (or a `file`)",
                           "e.g. `x: [0, 1, 2]` and `values: [0.0, 0.5, 0.7]`")
    if dimension == 1 and spec.get("y") is not None:
        raise _Problem(source.span(loc + ("y",)), "a 1-D table has no `y` grid",
                       "give two inputs, `input: [x_expression, y_expression]`, for a 2-D table")
    x = _grid(lambda k: source.span(loc + ("x", k)), spec["x"], "x", source.span(loc + ("x",)))
    grids = (x,)
    if dimension == 2:
        grids += (_grid(lambda k: source.span(loc + ("y", k)), spec["y"], "y", source.span(loc + ("y",))),)
    rows = spec["values"]
    if not isinstance(rows, list) or len(rows) != len(x):
        got = len(rows) if isinstance(rows, list) else "no list"
        raise _Problem(source.span(loc + ("values",)), f"`values` needs one entry per x ({len(x)}), got {got}",
                       "give one value (1-D) or one row (2-D) for each point of `x`")
    if dimension == 1:
        return grids, tuple(_number(source.span(loc + ("values", k)), v) for k, v in enumerate(rows))
    out = []
    for i, row in enumerate(rows):
        if not isinstance(row, list) or len(row) != len(grids[1]):
            got = len(row) if isinstance(row, list) else "not a list"
            raise _Problem(source.span(loc + ("values", i)), f"row {i + 1} of `values` needs {len(grids[1])} "
                           f"values (one per y), got {got}", "a 2-D table's rows all have one value per point of `y`")
        out.append(tuple(_number(source.span(loc + ("values", i, j)), v) for j, v in enumerate(row)))
    _check_size(source.span(loc + ("values",)), len(x) * len(grids[1]))
    return grids, tuple(out)


def _from_file(reader, loc, spec, dimension):
    from ..source.table_file import read_csv_cells, table_path

    source = reader.source
    file = spec["file"]
    path, refused = table_path(source.file, file)
    if refused:
        raise _Problem(source.span(loc + ("file",)), f"cannot read the table file `{file}`: {refused}",
                       "put the CSV file in the model's folder (or below it) and name it relative to the model")
    rows = read_csv_cells(path)
    where = source.span(loc + ("file",))
    if len(rows) < 3:
        raise _Problem(where, f"the table file `{file}` needs a header row and at least two rows of data",
                       "a table interpolates between at least two points")
    if dimension == 1:
        columns = spec.get("columns")
        if not isinstance(columns, list) or len(columns) != 2:
            raise _Problem(where, "a 1-D table from a file needs `columns: [x_column, value_column]`",
                           "name the header of the grid column and of the value column")
        header = [c.text for c in rows[0]]
        index = []
        for k, column in enumerate(columns):
            if column not in header:
                raise _Problem(source.span(loc + ("columns", k)), f"the table file `{file}` has no column `{column}`",
                               "its columns are " + ", ".join(f"`{h}`" for h in header))
            index.append(header.index(column))
        for row in rows[1:]:
            if len(row) != len(header):
                raise _Problem(row[-1].span, f"this row has {len(row)} cells, the header {len(header)}",
                               "every row of a table file has one cell per header column")
        x = _grid(lambda k: rows[k + 1][index[0]].span, [r[index[0]].text for r in rows[1:]], "x", where)
        values = tuple(_number(r[index[1]].span, r[index[1]].text) for r in rows[1:])
        return (x,), values
    if spec.get("columns") is not None:
        raise _Problem(source.span(loc + ("columns",)), "a 2-D table file is a grid and has no `columns`",
                       "its first row holds the y grid after a corner cell, each further row its x and the values")
    header = rows[0]
    y = _grid(lambda k: header[k + 1].span, [c.text for c in header[1:]], "y", header[0].span)
    x = _grid(lambda k: rows[k + 1][0].span, [r[0].text for r in rows[1:]], "x", where)
    values = []
    for row in rows[1:]:
        if len(row) != len(header):
            raise _Problem(row[-1].span, f"this row has {len(row)} cells, the header {len(header)}",
                           "every row of a grid file holds its x and one value per y of the first row")
        values.append(tuple(_number(c.span, c.text) for c in row[1:]))
    _check_size(where, len(x) * len(y))
    return (x, y), tuple(values)


def _number(span: SourceSpan, value) -> float:
    """A finite float from a YAML number or CSV text; anything else is a located problem."""
    number = None
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        number = float(value)
    elif isinstance(value, str):
        try:
            number = float(value)
        except ValueError:
            raise _Problem(span, f"the table value `{value}` is not a number", "write a decimal number") from None
    if number is None:
        raise _Problem(span, f"the table value `{value}` is not a number", "write a decimal number")
    if not math.isfinite(number):
        raise _Problem(span, f"the table value `{value}` is not finite", "a table holds finite numbers only")
    return number


def _grid(span_of, values, axis: str, whole: SourceSpan) -> tuple[float, ...]:
    if not isinstance(values, list) or len(values) < 2:
        raise _Problem(whole, f"the `{axis}` grid needs at least two points",
                       "linear interpolation needs two points or more")
    _check_size(whole, len(values))
    grid = tuple(_number(span_of(k), v) for k, v in enumerate(values))
    for k in range(1, len(grid)):
        if not grid[k] > grid[k - 1]:
            raise _Problem(span_of(k), f"the `{axis}` grid is not strictly increasing: {grid[k]:g} after "
                           f"{grid[k - 1]:g}", "sort the rows by the grid and remove repeated points")
    return grid


def _check_size(span: SourceSpan, count: int) -> None:
    if count > MAX_TABLE_POINTS:
        raise _Problem(span, f"the table has {count:,} values; the limit is {MAX_TABLE_POINTS:,}",
                       "resample the data onto a coarser grid")
