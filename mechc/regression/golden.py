"""Golden runs: a reference recorded by ``mechc check --record``, compared inside a tube.

The reference of ``models/x.yaml`` is ``models/golden/x.parquet``: the column ``t`` (the
grid 0, Δ, 2Δ, ... of ``checks.golden.dt``, and the row where the run ended) and one
float64 column per signal (default: the state), linearly interpolated from the run's
rows. Its schema metadata records the golden format, the mechc version, the model name,
its content hash (of every section but ``checks``) and a hash per section (to say which
sections changed), the settings, the parameter values and how the run ended.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import Diagnostic, ModelError
from ..summaries import RunData
from .check import CheckResult
from .read import GoldenSettings
from .tube import excess, tube

GOLDEN_FORMAT = "1"
_KEY = "mechc.golden."


def golden_path(model_path: str | Path) -> Path:
    path = Path(model_path)
    return path.parent / "golden" / f"{path.stem}.parquet"


def section_hashes(spec: Any) -> dict[str, str]:
    """SHA-256 (first 16 hex digits) of each section of the validated model that the file sets, ``checks``
    left out: a section the model does not use (None, empty) has no hash, so a mechc release that adds a
    section to the format does not make every reference look recorded for another model."""
    from ..schema.runtime_fields import canonical_data

    data = canonical_data(spec)
    return {name: hashlib.sha256(json.dumps(value, sort_keys=True, separators=(",", ":")).encode()).hexdigest()[:16]
            for name, value in data.items() if name != "checks" and value not in (None, {}, [])}  # fmt: skip


def content_hash(sections: dict[str, str]) -> str:
    return hashlib.sha256(json.dumps(sections, sort_keys=True).encode()).hexdigest()


def grid(end_time: float, dt: float) -> np.ndarray:
    """0, dt, 2 dt, ... up to ``end_time``, and ``end_time`` itself."""
    count = int(np.floor(end_time / dt + 1e-9))
    times = np.arange(count + 1) * dt
    if end_time - times[-1] > 1e-9 * max(1.0, end_time):
        times = np.append(times, end_time)
    return times


def sample(run: RunData, signals: tuple[str, ...], times: np.ndarray) -> dict[str, np.ndarray]:
    return {name: np.interp(times, run.times, np.asarray(run.columns[name], dtype=float)) for name in signals}


def record(path: Path, run: RunData, settings: GoldenSettings, metadata: dict[str, Any]) -> Path:
    """Write the reference of ``run`` to ``path`` atomically (see the module docstring)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from ..log.atomic import atomic_path

    times = grid(run.end_time, settings.dt)
    columns = {"t": times, **sample(run, settings.signals, times)}
    table = pa.table({name: pa.array(values, type=pa.float64()) for name, values in columns.items()})
    table = table.replace_schema_metadata({_KEY + "format": GOLDEN_FORMAT,
                                           **{_KEY + k: json.dumps(v) for k, v in metadata.items()}})  # fmt: skip
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as temporary:
        pq.write_table(table, temporary, compression="zstd")
    return path


@dataclass(frozen=True)
class Reference:
    times: np.ndarray
    columns: dict[str, np.ndarray]
    metadata: dict[str, Any]


def load(path: Path, model: Any, model_path: str) -> Reference:
    """The reference at ``path``; a located ``ModelError`` (at ``checks.golden``) when missing or unreadable."""
    span = model.source.key_span(("checks", "golden"))
    record_hint = f"record it with `mechc check --record {model_path}` and commit {path}"
    if not path.is_file():
        raise ModelError(Diagnostic(f"no reference run `{path}`", span, record_hint))
    try:
        import pyarrow.parquet as pq

        with pq.ParquetFile(path) as file:  # not pq.read_table, which imports pyarrow.dataset (55 ms)
            table = file.read()
    except Exception as error:  # pyarrow raises several types for a damaged file
        raise ModelError(Diagnostic(f"cannot read the reference run `{path}`: {str(error)[:200]}", span,
                                    record_hint)) from None  # fmt: skip
    raw = {k.decode(errors="replace"): v.decode(errors="replace") for k, v in (table.schema.metadata or {}).items()}
    found = raw.get(_KEY + "format")
    if found != GOLDEN_FORMAT:
        what = f"golden format {found!r}" if found else "no golden format (not written by `mechc check --record`)"
        raise ModelError(Diagnostic(f"the reference run `{path}` has {what}; this mechc reads format {GOLDEN_FORMAT}",
                                    span, record_hint))  # fmt: skip
    metadata = {}
    for key, value in raw.items():
        if key.startswith(_KEY) and key != _KEY + "format":
            try:
                metadata[key[len(_KEY):]] = json.loads(value)
            except ValueError:
                metadata[key[len(_KEY):]] = value
    if "t" not in table.column_names:
        raise ModelError(Diagnostic(f"the reference run `{path}` has no column `t`", span, record_hint))
    columns = {name: table.column(name).to_numpy().astype(float) for name in table.column_names}
    return Reference(columns.pop("t"), columns, metadata)


def changed_sections(reference: Reference, sections: dict[str, str]) -> list[str]:
    """Sections whose hash differs from the reference's (added or removed ones too)."""
    recorded = reference.metadata.get("sections") or {}
    if not isinstance(recorded, dict):
        return ["(unknown)"]
    return sorted(name for name in set(recorded) | set(sections) if recorded.get(name) != sections.get(name))


def compare(reference: Reference, run: RunData, settings: GoldenSettings, *, file: str, path: Path,
            model: Any, model_path: str) -> list[CheckResult]:  # fmt: skip
    """One result per signal: inside the tube at every reference time, or the largest excursion."""
    results = []
    end = float(reference.times[-1]) if len(reference.times) else 0.0
    ended = abs(run.end_time - end) <= settings.time_tolerance + 1e-9 * max(1.0, abs(end))
    common = reference.times[reference.times <= run.end_time + 1e-12]
    spacing = float(reference.times[1] - reference.times[0]) if len(reference.times) > 1 else settings.dt
    for signal in settings.signals:
        name = f"golden[{signal}]"
        if signal not in reference.columns:
            raise ModelError(Diagnostic(f"the reference run `{path}` has no signal `{signal}`",
                                        model.source.key_span(("checks", "golden")),
                                        f"record it again with `mechc check --record {model_path}`"))  # fmt: skip
        expected = reference.columns[signal]
        band = tube(expected, spacing, rtol=settings.rtol, atol=settings.atol, time_tolerance=settings.time_tolerance)
        values = np.interp(common, run.times, np.asarray(run.columns[signal], dtype=float))
        over = excess(values, _cut(band, len(common)))
        bound = f"tube rtol {settings.rtol:.3g}, atol {settings.atol:.3g}, time_tolerance {settings.time_tolerance:.3g}"
        if len(over) and np.max(over) > 0:
            k = int(np.argmax(over))
            message = (f"largest excursion at t = {common[k]:.6g}: {signal} = {values[k]:.10g}, reference "
                       f"{expected[k]:.10g}, outside the band [{band.low[k]:.10g}, {band.high[k]:.10g}] by "
                       f"{over[k]:.3g}")  # fmt: skip
            results.append(CheckResult(name, False, message, float(over[k]), bound, float(common[k]), file,
                                       settings.line, kind="golden"))  # fmt: skip
        elif not ended:
            results.append(CheckResult(name, False, f"the run ended at t = {run.end_time:.6g}, the reference at "
                                       f"t = {end:.6g}", float("nan"), bound, run.end_time, file, settings.line,
                                       kind="golden"))  # fmt: skip
        else:
            closest = float(np.max(np.abs(values - expected[: len(common)]))) if len(common) else 0.0
            results.append(CheckResult(name, True, f"inside the tube at {len(common)} reference times "
                                       f"(max |run − reference| = {closest:.3g})", closest, bound, None, file,
                                       settings.line, kind="golden"))  # fmt: skip
    return results


def _cut(band, n):
    from .tube import Band

    return Band(band.low[:n], band.high[:n])
