"""``mechc check --report DIR``: what a reviewer looks at when a model fails its checks.

For each failing model, ``DIR/<model file stem>.rrd`` holds, on the timeline ``sim_time``,
each compared signal of the reference (``/golden/<signal>``), of the new run (``/run/<signal>``),
their difference (``/deviation/<signal>`` = run − reference) and the tolerance tube around the
reference (``/band/<signal>/low``, ``/band/<signal>/high``), sampled at the reference's times;
a model without a reference gets its state under ``/run``. Every failing check is a text
log entry under ``/checks``. ``DIR/summary.md`` is a Markdown summary of all the models,
short enough for a pull-request comment.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..log.atomic import atomic_output, atomic_path
from .reports import counted


def write_review_recording(path: Path, name: str, data: Any, signals: tuple[str, ...], reference: Any,
                           settings: Any, failed: list) -> Path:  # fmt: skip
    """The overlay recording of one model (see the module docstring)."""
    import rerun as rr

    from .tube import tube

    rec = rr.RecordingStream("mechc-check", recording_id=f"{name}-review")
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as temporary:
        try:
            rec.save(temporary)
            if hasattr(rec, "set_log_time_enabled"):
                rec.set_log_time_enabled(False)
            if reference is not None:
                times = reference.times[reference.times <= data.end_time + 1e-12]
                spacing = float(times[1] - times[0]) if len(times) > 1 else settings.dt
                for signal in signals:
                    expected = reference.columns[signal][: len(times)]
                    values = np.interp(times, data.times, np.asarray(data.columns[signal], dtype=float))
                    band = tube(reference.columns[signal], spacing, rtol=settings.rtol, atol=settings.atol,
                                time_tolerance=settings.time_tolerance)  # fmt: skip
                    series = {f"golden/{signal}": expected, f"run/{signal}": values,
                              f"deviation/{signal}": values - expected, f"band/{signal}/low": band.low[: len(times)],
                              f"band/{signal}/high": band.high[: len(times)]}  # fmt: skip
                    _send(rec, times, series)
            else:
                _send(rec, data.times, {f"run/{s}": np.asarray(data.columns[s], dtype=float) for s in signals})
            for result in failed:
                if result.time is not None and np.isfinite(result.time):
                    rec.set_time("sim_time", duration=np.timedelta64(int(round(result.time * 1e9)), "ns"))
                rec.log(f"checks/{result.name}", rr.TextLog(f"{result.name}: {result.message}",
                                                             level=rr.TextLogLevel.ERROR))  # fmt: skip
                rec.reset_time()
        finally:
            rec.disconnect()
    return path


def _send(rec: Any, times: np.ndarray, series: dict[str, np.ndarray]) -> None:
    import rerun as rr

    index = [rr.TimeColumn("sim_time", duration=np.round(times * 1e9).astype("timedelta64[ns]"))]
    for entity, values in series.items():
        rec.send_columns(rr.new_entity_path(entity.split("/")), indexes=index,
                         columns=rr.Scalars.columns(scalars=np.ascontiguousarray(values, dtype=np.float64)))  # fmt: skip


def write_review(reports: list, directory: Path) -> Path:
    """``DIR/summary.md``: a line per model, a table of the failing checks, the notes."""
    directory.mkdir(parents=True, exist_ok=True)
    failing = [r for r in reports if not r.passed]
    checks = sum(len(r.results) for r in reports)
    lines = ["## mechc check", ""]
    if not failing:
        lines.append(f"All {counted(checks, 'check')} of {counted(len(reports), 'model')} passed.")
    else:
        failed = sum(not c.passed for r in reports for c in r.results)
        invalid = sum(r.error is not None for r in reports)
        lines += [f"**{failed} of {checks} checks failed** in {len(failing)} of {len(reports)} models"
                  + (f"; {invalid} invalid" if invalid else "") + ".", "",
                  "| model | check | found | bound |", "|---|---|---|---|"]  # fmt: skip
        for report in failing:
            for result in report.results:
                if not result.passed:
                    lines.append(f"| `{report.path}:{result.line}` | `{result.name}` | {_cell(result.message)} | "
                                 f"{_cell(result.bound)} |")  # fmt: skip
            if report.error is not None:
                lines.append(f"| `{report.path}` | invalid | {_cell(report.error.splitlines()[0])} | |")
        lines.append("")
        recordings = [r for r in failing if (directory / f"{Path(r.path).stem}.rrd").exists()]
        if recordings:
            lines.append("Recordings (reference, run, deviation and tolerance band): "
                         + ", ".join(f"`{Path(r.path).stem}.rrd`" for r in recordings) + ".")  # fmt: skip
    notes = [f"- `{r.path}`: {note}" for r in reports for note in r.notes]
    if notes:
        lines += ["", "Notes:", *notes]
    target = directory / "summary.md"
    with atomic_output(target, "w", encoding="utf-8") as file:
        file.write("\n".join(lines) + "\n")
    return target


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")[:300]
