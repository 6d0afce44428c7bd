"""Refuse a run that starts outside a table declared `outside: error` (``system/table_lookup.py``).

Such a table ends the run at the stop condition `<table>_outside`, (u − u_0)(u_{n−1} − u) falling
through zero where an input u leaves its grid; a start already outside would never cross it, so it
is reported at the table's input instead, with the value found.
"""

from __future__ import annotations

import numpy as np

from ..errors import Diagnostic, ModelError

STAGE = "checking the tables"


def check_table_ranges(compiled, parameters, state) -> None:
    model = getattr(compiled, "model", None)
    tables = {name: t for name, t in (getattr(model, "tables", None) or {}).items() if t.outside == "error"}
    names = tuple(getattr(compiled.module, "EVENT_NAMES", ()))
    if not tables or not any(n.endswith("_outside") for n in names):
        return
    values = np.zeros(len(names))
    compiled.kernels.events(0.0, np.asarray(state, dtype=np.float64), np.asarray(parameters, dtype=np.float64), values)
    diagnostics = []
    for name, table in tables.items():
        rows = [k for k, n in enumerate(names) if n == name + "_outside"]
        for axis, (k, expression, grid) in enumerate(zip(rows, table.inputs, table.grids)):
            if values[k] >= 0:
                continue
            loc = ("tables", name, "input") + ((axis,) if len(table.inputs) == 2 else ())
            diagnostics.append(Diagnostic(
                f"the run starts outside table `{name}`: its input `{expression.text}` is not in "
                f"[{grid[0]:g}, {grid[-1]:g}] at t = 0 (the table says `outside: error`)",
                model.location(loc),
                "start inside the table's grid, extend the grid, or declare `outside: clamp` or `extrapolate`",
            ))  # fmt: skip
    if diagnostics:
        raise ModelError(diagnostics).with_stage(STAGE)
