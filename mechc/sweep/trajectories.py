"""Kept runs of a sweep as a partitioned Parquet dataset, written in chunks while the sweep runs.

``DIR/block=<b>/part-<first run>.parquet``: each file holds whole runs (column ``run``, then
the run's table columns as ``mechc.log.table`` names them: ``t``, the state, the observed
quantities), at most :data:`ROWS_PER_FILE` rows; block b holds runs b·BLOCK_RUNS to
(b+1)·BLOCK_RUNS − 1. A worker thread that finishes a run adds it to the pending rows and,
once they reach a file's worth, writes them (pyarrow releases the GIL), so memory stays at
about one file per thread whatever the number of runs. Every file is written atomically;
an interrupted sweep leaves whole files only. ``pyarrow.dataset.dataset(DIR,
partitioning="hive")`` reads it back.
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

ROWS_PER_FILE = 1_000_000
"""Rows of one file (8 MB per float64 column): large files for readers, bounded memory for the writer."""
BLOCK_RUNS = 1000


class TrajectoryDataset:
    """Collects kept runs from worker threads and writes them as files of the dataset at ``directory``."""

    def __init__(self, directory: str | Path, *, model: Any = None, rows_per_file: int = ROWS_PER_FILE):
        self.directory = Path(directory)
        self.model = model
        self.rows_per_file = rows_per_file
        self._pending: list[tuple[int, dict]] = []
        self._rows = 0
        self._lock = threading.Lock()
        self.files: list[Path] = []
        self.directory.mkdir(parents=True, exist_ok=True)

    def keep(self, run_index: int, trajectory: Any) -> None:
        """Add one finished run (called from the worker threads)."""
        from ..log.table import table_columns

        columns = table_columns(trajectory, model=self.model, body_columns=False)
        with self._lock:
            self._pending.append((run_index, columns))
            self._rows += len(trajectory.times)
            if self._rows < self.rows_per_file:
                return
            batch, self._pending, self._rows = self._pending, [], 0
        self._write(batch)

    def close(self) -> list[Path]:
        """Write what is pending; the files written."""
        with self._lock:
            batch, self._pending, self._rows = self._pending, [], 0
        if batch:
            self._write(batch)
        return self.files

    def _write(self, batch: list[tuple[int, dict]]) -> None:
        import numpy as np
        import pyarrow as pa
        import pyarrow.parquet as pq

        from ..log.atomic import atomic_path

        batch.sort(key=lambda item: item[0])
        for block, members in _by_block(batch):
            names = list(members[0][1])
            table = pa.table({"run": pa.array(np.concatenate([np.full(len(c[names[0]]), k, np.int64) for k, c in members])),
                              **{name: pa.array(np.concatenate([c[name] for _, c in members])) for name in names}})  # fmt: skip
            folder = self.directory / f"block={block}"
            folder.mkdir(exist_ok=True)
            path = folder / f"part-{members[0][0]:09d}.parquet"
            with atomic_path(path) as temporary:
                pq.write_table(table, temporary)
            with self._lock:
                self.files.append(path)


def _by_block(batch: list[tuple[int, dict]]):
    groups: dict[int, list] = {}
    for k, columns in batch:
        groups.setdefault(k // BLOCK_RUNS, []).append((k, columns))
    return sorted(groups.items())
