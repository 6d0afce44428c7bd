"""Tables of a trajectory: CSV (exact decimal floats) and Parquet (with run metadata)."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import numpy as np

from ..simulate.trajectory import Trajectory
from ._run_info import mechc_version, run_summary
from .atomic import STANDARD_OUTPUT, atomic_output, atomic_path

# 17 significant digits make every float64 round-trip exactly (IEEE 754 binary64).
_EXACT_FLOAT = "%.17g"
_CSV_BLOCK_ROWS = 16384


def write_csv(trajectory: Trajectory, path: str | os.PathLike[str]) -> Path:
    """Write one row per time, columns ``trajectory.names``; floats read back bit-identical.

    ``path`` ``"-"`` writes to standard output. The table is formatted a block of rows at
    a time, so writing holds no second copy of a long run.
    """
    if str(path) == STANDARD_OUTPUT:
        _write_csv_rows(sys.stdout, trajectory)
        sys.stdout.flush()
        return Path(STANDARD_OUTPUT)
    target = Path(path)
    with atomic_output(target, "w", encoding="utf-8", newline="") as file:
        _write_csv_rows(file, trajectory)
    return target


def _write_csv_rows(file, trajectory: Trajectory) -> None:
    file.write(",".join(trajectory.names) + "\n")
    for start in range(0, trajectory.times.shape[0], _CSV_BLOCK_ROWS):
        rows = slice(start, start + _CSV_BLOCK_ROWS)
        block = np.column_stack([trajectory.times[rows], trajectory.states[rows], trajectory.observed[rows]])
        np.savetxt(file, block, fmt=_EXACT_FLOAT, delimiter=",", newline="\n")


def write_parquet(trajectory: Trajectory, path: str | os.PathLike[str]) -> Path:
    """Write one float64 column per name; the schema metadata records the run.

    Metadata keys (UTF-8 strings): ``mechc.model``, ``mechc.integrator``,
    ``mechc.version``, ``mechc.outcome`` (the :class:`Outcome` member name),
    ``mechc.run`` (JSON of the whole run summary), ``mechc.parameters`` and
    ``mechc.units`` (JSON objects).
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    target = Path(path)
    table = pa.table(
        {name: pa.array(np.ascontiguousarray(trajectory.column(name), dtype=np.float64))
         for name in trajectory.names}
    )
    table = table.replace_schema_metadata(parquet_metadata(trajectory))
    with atomic_path(target) as temporary:
        pq.write_table(table, temporary)
    return target


def parquet_metadata(trajectory: Trajectory) -> dict[str, str]:
    """The schema metadata :func:`write_parquet` attaches."""
    summary = run_summary(trajectory)
    return {
        "mechc.model": trajectory.model_name,
        "mechc.integrator": str(summary["integrator"]),
        "mechc.version": mechc_version(trajectory),
        "mechc.outcome": trajectory.outcome.name,
        "mechc.run": json.dumps(summary),
        "mechc.parameters": json.dumps({k: float(v) for k, v in trajectory.parameters.items()}),
        "mechc.units": json.dumps(dict(trajectory.units)),
    }
