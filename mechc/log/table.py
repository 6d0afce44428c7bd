"""Tables of a trajectory: CSV (exact decimal floats) and Parquet (with run metadata).

The columns are ``trajectory.names`` (``t``, the state, the observed quantities), with the multiplier λ
of each constraint named ``lambda_<constraint>``; given the compiled ``model`` of a model with bodies,
then each body's pose and angular velocity (``body_columns``): by default for up to
``DEFAULT_BODY_LIMIT`` bodies, on request (``body_columns=True``) for more.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ..schema.dynamics import constraints_of
from ..simulate.trajectory import Trajectory
from ._run_info import mechc_version, run_summary
from .atomic import STANDARD_OUTPUT, atomic_output, atomic_path
from .body_columns import DEFAULT_BODY_LIMIT
from .body_columns import body_columns as body_pose_columns
from .series_layout import ModelFacts, constraint_names, lambda_label

# 17 significant digits make every float64 round-trip exactly (IEEE 754 binary64).
_EXACT_FLOAT = "%.17g"
_CSV_BLOCK_ROWS = 16384


def table_columns(
    trajectory: Trajectory, *, model: Any = None, body_columns: bool | None = None
) -> dict[str, np.ndarray]:
    """Column name -> float64 values, in table order (see the module docstring)."""
    return {name: np.ascontiguousarray(values, dtype=np.float64)
            for name, values in _column_views(trajectory, model, body_columns).items()}  # fmt: skip


def _column_views(trajectory: Trajectory, model: Any, body_columns: bool | None) -> dict[str, np.ndarray]:
    """The columns of :func:`table_columns`, as views of the trajectory where they can be (no copy)."""
    compiled_model = getattr(model, "model", None)
    constraints = tuple(c.name for c in constraints_of(compiled_model.dynamics)) if compiled_model is not None else ()
    multipliers = set(constraint_names(trajectory.observed_names,
                                       ModelFacts(constraints=constraints) if model is not None else ModelFacts()))  # fmt: skip
    # Validation refuses a declared `lambda_<constraint>`, so the renamed columns are new names.
    columns = {(lambda_label(name) if name in multipliers else name): trajectory.column(name)
               for name in trajectory.names}  # fmt: skip
    if model is not None and body_columns is not False:
        bodies = tuple(getattr(model.module, "BODY_NAMES", ()))
        if body_columns or len(bodies) <= DEFAULT_BODY_LIMIT:
            columns.update(body_pose_columns(model, trajectory))  # `<body>.x`: a dot no declared name has
    if model is not None:
        from .navigation import navigation_columns

        columns.update(navigation_columns(model, trajectory))  # `<body>.latitude` ... with a geodetic origin
    return columns


def write_csv(
    trajectory: Trajectory, path: str | os.PathLike[str], *, model: Any = None, body_columns: bool | None = None
) -> Path:
    """Write one row per time, with the columns of :func:`table_columns`; floats read back bit-identical.

    ``path`` ``"-"`` writes to standard output. The table is formatted a block of rows at
    a time, so writing holds no second copy of a long run.
    """
    columns = _column_views(trajectory, model, body_columns)
    if str(path) == STANDARD_OUTPUT:
        _write_csv_rows(sys.stdout, trajectory, columns)
        sys.stdout.flush()
        return Path(STANDARD_OUTPUT)
    target = Path(path)
    with atomic_output(target, "w", encoding="utf-8", newline="") as file:
        _write_csv_rows(file, trajectory, columns)
    return target


def _write_csv_rows(file, trajectory: Trajectory, columns: dict[str, np.ndarray]) -> None:
    file.write(",".join(columns) + "\n")
    for start in range(0, trajectory.times.shape[0], _CSV_BLOCK_ROWS):
        rows = slice(start, start + _CSV_BLOCK_ROWS)
        block = np.column_stack([values[rows] for values in columns.values()])
        np.savetxt(file, block, fmt=_EXACT_FLOAT, delimiter=",", newline="\n")


def write_parquet(
    trajectory: Trajectory, path: str | os.PathLike[str], *, model: Any = None, body_columns: bool | None = None
) -> Path:
    """Write one float64 column per name of :func:`table_columns`; the schema metadata records the run.

    Metadata keys (UTF-8 strings): ``mechc.model``, ``mechc.integrator``,
    ``mechc.version``, ``mechc.outcome`` (the :class:`Outcome` member name),
    ``mechc.run`` (JSON of the whole run summary), ``mechc.parameters`` and
    ``mechc.units`` (JSON objects).
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    target = Path(path)
    columns = table_columns(trajectory, model=model, body_columns=body_columns)
    table = pa.table({name: pa.array(values) for name, values in columns.items()})
    table = table.replace_schema_metadata(parquet_metadata(trajectory, model=model))
    with atomic_path(target) as temporary:
        pq.write_table(table, temporary)
    return target


def parquet_metadata(trajectory: Trajectory, *, model: Any = None) -> dict[str, str]:
    """The schema metadata :func:`write_parquet` attaches (units: the run's, and the outputs' declared ones)."""
    summary = run_summary(trajectory)
    return {
        "mechc.model": trajectory.model_name,
        "mechc.integrator": str(summary["integrator"]),
        "mechc.version": mechc_version(trajectory),
        "mechc.outcome": trajectory.outcome.name,
        "mechc.run": json.dumps(summary),
        "mechc.parameters": json.dumps({k: float(v) for k, v in trajectory.parameters.items()}),
        "mechc.units": json.dumps({**trajectory.units, **getattr(getattr(model, "model", None), "output_units", {})}),
    }
