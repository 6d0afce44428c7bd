"""A sweep's rows as one pyarrow table, and its Parquet file (written atomically).

Columns, in this order: ``run`` (the run's index in the sweep), the swept names (their
values in the run), the summaries, then ``outcome`` (an ``Outcome`` name, or
``refused``), ``outcome_detail``, ``end_time`` (where the run ended), ``steps`` and
``wall_time`` (seconds in the time loop; the one column that differs between two runs
of the same sweep). The schema metadata holds the model's name and content hash, the
sweep's seed and its mechc version.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from .runner import OUTCOMES, SweepResult

RESERVED = ("run", "outcome", "outcome_detail", "end_time", "steps", "wall_time")
"""Column names a sweep always has; no swept name or summary may take them."""


def result_table(result: SweepResult, *, finished_only: bool = True, metadata: dict[str, str] | None = None):
    import pyarrow as pa

    rows = np.flatnonzero(result.finished) if finished_only else np.arange(result.runs)
    columns: dict[str, Any] = {"run": pa.array(rows + result.first_run, type=pa.int64())}
    for name, values in result.plan.values.items():
        columns[name] = pa.array(values[rows], type=pa.float64())
    for index, name in enumerate(result.summary_names):
        columns[name] = pa.array(result.summaries[rows, index], type=pa.float64())
    outcome_names = pa.array(list(OUTCOMES), type=pa.string())
    columns["outcome"] = pa.DictionaryArray.from_arrays(pa.array(result.outcome[rows], type=pa.int8()), outcome_names)
    columns["outcome_detail"] = pa.array([result.detail[k] for k in rows], type=pa.string())
    columns["end_time"] = pa.array(result.end_time[rows], type=pa.float64())
    columns["steps"] = pa.array(result.steps[rows], type=pa.int64())
    columns["wall_time"] = pa.array(result.wall_time[rows], type=pa.float64())
    table = pa.table(columns)
    return table.replace_schema_metadata(metadata) if metadata else table


def concatenate(tables: list):
    """The tables of a sweep's chunks as one, in run order (the chunks' dictionaries unified)."""
    import pyarrow as pa

    table = pa.concat_tables(tables).unify_dictionaries().combine_chunks()
    return table.sort_by("run")


def write_table(table, path: str | Path) -> Path:
    """Write ``table`` to the Parquet file ``path`` atomically (a temporary file, then a rename)."""
    import pyarrow.parquet as pq

    from ..log.atomic import atomic_path

    with atomic_path(path) as temporary:
        pq.write_table(table, temporary)
    return Path(path)
