"""Tables as symbolic expressions: linear and bilinear interpolation as a balanced Piecewise tree.

For a grid x_0 < … < x_{n−1} with values y_k, the interpolant on segment k is

    y(x) = y_k + (y_{k+1} − y_k) (x − x_k) / (x_{k+1} − x_k),      x_k ≤ x < x_{k+1},

and the segment is chosen by a binary search written as nested conditionals
Piecewise((left, x < x_mid), (right, True)): ⌈log₂ n⌉ comparisons per evaluation and O(n)
code, all constants in the generated kernel (no arrays, no calls, nothing for numba to look
up). Beyond the grid (``outside``): ``extrapolate`` continues the end segments' lines; ``clamp``
holds the end values; ``error`` extrapolates up to the stop condition ``<table>_outside``
that ends the run where the input leaves the grid. Bilinear interpolation (2-D) interpolates
along x between the 1-D interpolants of the two neighbouring rows in y:
z = z_i(y) + (z_{i+1}(y) − z_i(y)) (x − x_i)/(x_{i+1} − x_i); CSE shares each row's z_i(y).
The derivatives of these expressions are again Piecewise (slopes), so a table may be used
anywhere an expression may. A table of more than ``PIECEWISE_MAX_VALUES`` values is a call to a
compiled helper instead (``codegen/table_helpers.py``): numba's compile time of the conditionals
grows faster than n (0.5 s at 10 points, 5 s at 100, 270 s at 1000, ``benchmarks/tables.py``).
Such a call has no derivative: a large table may be used in forces, inputs, loads, outputs and
stop conditions, not in energies, positions or constraints.
"""

from __future__ import annotations

from fractions import Fraction

import symengine as se

from .mechanical_system import StopExpression

OUTSIDE_SUFFIX = "_outside"


def exact(value: float):
    """The float ``value`` as an exact rational (the printer writes it back as the same float)."""
    f = Fraction(value)
    return se.Rational(f.numerator, f.denominator) if f.denominator != 1 else se.Integer(f.numerator)


def interpolate_1d(x, grid, values, outside: str):
    """The linear interpolant of (grid, values) at the expression ``x`` (module docstring)."""
    g = [exact(v) for v in grid]
    pieces = []  # (lower bound or None, expression) in increasing order
    for k in range(len(g) - 1):
        y0, y1 = values[k], values[k + 1]
        pieces.append((g[k] if k else None, y0 + (y1 - y0) * (x - g[k]) / (g[k + 1] - g[k])))
    if outside == "clamp":
        pieces = [(None, values[0])] + [(g[0], pieces[0][1])] + pieces[1:] + [(g[-1], values[-1])]
    return _search(x, pieces)


def _search(x, pieces):
    if len(pieces) == 1:
        return pieces[0][1]
    middle = len(pieces) // 2
    return se.Piecewise((_search(x, pieces[:middle]), se.Lt(x, pieces[middle][0])), (_search(x, pieces[middle:]), True))


PIECEWISE_MAX_VALUES = 32
"""Tables up to this many values become conditionals; larger ones a call to a compiled helper."""
HELPER_PREFIX = "mechc_table_"


def is_helper(table) -> bool:
    """Whether ``table`` is looked up by a compiled helper (``codegen/table_helpers.py``) instead of conditionals."""
    count = len(table.values) * (len(table.grids[1]) if len(table.grids) == 2 else 1)
    return count > PIECEWISE_MAX_VALUES


def helper_tables(tables) -> tuple:
    """(name, grids, values, outside) of the tables that need a helper in the generated module."""
    return tuple((t.name, t.grids, t.values, t.outside) for t in tables.values() if is_helper(t))


def table_expression(table, symbols):
    """The interpolation of ``table`` (a ``schema.tables.Table``) at its inputs built with ``symbols``.

    A large table is the opaque call ``mechc_table_<name>(inputs)``, printed as its helper; it has no
    derivative (the printer refuses one, naming the table)."""
    from ..expr.symbolic import to_symengine

    inputs = [to_symengine(e, symbols) for e in table.inputs]
    if is_helper(table):
        return se.Function(HELPER_PREFIX + table.name)(*inputs)
    if len(inputs) == 1:
        return interpolate_1d(inputs[0], table.grids[0], [exact(v) for v in table.values], table.outside)
    rows = [interpolate_1d(inputs[1], table.grids[1], [exact(v) for v in row], table.outside) for row in table.values]
    return interpolate_1d(inputs[0], table.grids[0], rows, table.outside)


def outside_stops(table, symbols) -> tuple[StopExpression, ...]:
    """For ``outside: error``: (u − u_0)(u_{n−1} − u) per input u, falling through 0 where u leaves its grid."""
    if table.outside != "error":
        return ()
    from ..expr.symbolic import to_symengine

    stops = []
    for expression, grid in zip(table.inputs, table.grids):
        u = to_symengine(expression, symbols)
        stops.append(StopExpression(table.name + OUTSIDE_SUFFIX, (u - exact(grid[0])) * (exact(grid[-1]) - u), -1))
    return tuple(stops)
