"""A sweep's rerun recording: chosen runs overlaid, each summary against each swept value, histograms.

- ``runs/<column>/run_<k>``: the column of run k against ``sim_time``, one line per chosen
  run in one panel per column (the state variables);
- ``summaries/<summary>/vs_<name>``: the summary of every finished run as points against
  the swept value of ``name``, on a timeline called ``<name>`` whose position is the value
  (rerun's timelines are integers or times: it is a duration of ``value`` seconds, exact
  to a nanosecond);
- ``histograms/<summary>``: a bar chart of the summary over the finished runs (Monte
  Carlo), :data:`BINS` bins between its smallest and largest finite value.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

BINS = 40


def write_sweep_rrd(path: str | Path, table: Any, runs: dict[int, Any], *, model_name: str,
                    summary_names: tuple[str, ...], swept_names: tuple[str, ...]) -> Path:  # fmt: skip
    """Write the recording (atomically) and return its path."""
    import rerun as rr

    from ..errors import OutputError
    from ..log.atomic import atomic_path

    target = Path(path)
    rec = rr.RecordingStream("mechc", recording_id=f"sweep-{model_name}")
    if not rec.is_enabled():
        raise OutputError(f"cannot write `{target}`: rerun logging is disabled (RERUN=off); unset RERUN")
    with atomic_path(target) as temporary:
        try:
            rec.save(temporary)
            rec.send_recording_name(f"{model_name} sweep ({table.num_rows} runs)")
            _log_runs(rec, runs)
            _log_summaries(rec, table, summary_names, swept_names)
        finally:
            rec.disconnect()
    return target


def _log_runs(rec: Any, runs: dict[int, Any]) -> None:
    import rerun as rr

    for k, run in sorted(runs.items()):
        nanoseconds = np.round(np.asarray(run.times) * 1e9).astype(np.int64).astype("timedelta64[ns]")
        times = [rr.TimeColumn("sim_time", duration=nanoseconds)]
        for name in run.state_names:
            entity = rr.new_entity_path(["runs", name, f"run_{k}"])
            rec.log(entity, rr.SeriesLines(names=f"run {k}"), static=True)
            rec.send_columns(entity, indexes=times, columns=rr.Scalars.columns(scalars=run.column(name)))


def _log_summaries(rec: Any, table: Any, summary_names: tuple[str, ...], swept_names: tuple[str, ...]) -> None:
    import rerun as rr

    for summary in summary_names:
        values = np.asarray(table.column(summary).to_numpy(zero_copy_only=False), dtype=np.float64)
        for name in swept_names:
            swept = np.asarray(table.column(name).to_numpy(zero_copy_only=False), dtype=np.float64)
            order = np.argsort(swept, kind="stable")
            entity = rr.new_entity_path(["summaries", summary, f"vs_{name}"])
            rec.log(entity, rr.SeriesPoints(names=f"{summary} vs {name}"), static=True)
            nanoseconds = np.round(swept[order] * 1e9).astype(np.int64).astype("timedelta64[ns]")
            rec.send_columns(entity, indexes=[rr.TimeColumn(name, duration=nanoseconds)],
                             columns=rr.Scalars.columns(scalars=values[order]))  # fmt: skip
        finite = values[np.isfinite(values)]
        if finite.size:
            counts, edges = np.histogram(finite, bins=BINS)
            rec.log(rr.new_entity_path(["histograms", summary]), rr.BarChart(counts.astype(np.float64)), static=True)
            rec.log(rr.new_entity_path(["histograms", summary, "bins"]),
                    rr.TextDocument(f"{BINS} bins from {edges[0]:.6g} to {edges[-1]:.6g} (width {edges[1] - edges[0]:.3g})"),
                    static=True)  # fmt: skip
