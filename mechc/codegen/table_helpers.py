"""Compiled lookups of large tables: constant arrays and a binary search, as source text.

A table with more than ``table_lookup.PIECEWISE_MAX_VALUES`` values is not written out as
conditionals (numba's compile time grows faster than the table: 5 s at 100 points, 270 s at
1000, ``benchmarks/tables.py``) but reaches the kernels as a call ``_table_<name>(u)`` to a
jitted helper over module constants ``_TABLE_<name>_X`` (and ``_Y``, ``_V``): the same linear
(bilinear) interpolation and end behaviour, O(log n) per call, a compile time that does not
depend on n. ``_table_<name>_array`` maps it over arrays for the numpy kernels.
"""

from __future__ import annotations

from .solve_helpers import KERNEL_DECORATOR

SEARCH = f'''{KERNEL_DECORATOR}
def _table_segment(xs, u):
    lo = 0
    hi = xs.shape[0] - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if u < xs[mid]:
            hi = mid
        else:
            lo = mid
    return lo


{KERNEL_DECORATOR}
def _table_weight(xs, k, u, clamp):
    if clamp:
        u = min(max(u, xs[0]), xs[xs.shape[0] - 1])
    return (u - xs[k]) / (xs[k + 1] - xs[k])
'''


def _array(values) -> str:
    return "np.array([" + ", ".join(repr(float(v)) for v in values) + "])"


def table_helper_sources(tables) -> str:
    """The helpers of ``tables``: (name, grids, values, outside) of the tables looked up by a helper."""
    if not tables:
        return ""
    parts = [SEARCH]
    for name, grids, values, outside in tables:
        clamp = outside == "clamp"
        x = f"_TABLE_{name}_X"
        parts.append(f"{x} = {_array(grids[0])}")
        if len(grids) == 1:
            v = f"_TABLE_{name}_V"
            parts.append(f"{v} = {_array(values)}")
            parts.append(f'''{KERNEL_DECORATOR}
def _table_{name}(u):
    k = _table_segment({x}, u)
    w = _table_weight({x}, k, u, {clamp})
    return {v}[k] + w * ({v}[k + 1] - {v}[k])


_table_{name}_array = np.vectorize(_table_{name}, otypes=[np.float64])
''')
            continue
        y, v = f"_TABLE_{name}_Y", f"_TABLE_{name}_V"
        parts.append(f"{y} = {_array(grids[1])}")
        parts.append(f"{v} = np.array([{', '.join(_array(row) for row in values)}])")
        parts.append(f'''{KERNEL_DECORATOR}
def _table_{name}(u, w):
    i = _table_segment({x}, u)
    j = _table_segment({y}, w)
    a = _table_weight({x}, i, u, {clamp})
    b = _table_weight({y}, j, w, {clamp})
    low = {v}[i, j] + b * ({v}[i, j + 1] - {v}[i, j])
    high = {v}[i + 1, j] + b * ({v}[i + 1, j + 1] - {v}[i + 1, j])
    return low + a * (high - low)


_table_{name}_array = np.vectorize(_table_{name}, otypes=[np.float64])
''')
    return "\n\n".join(parts)
