"""A trajectory as a rerun recording (``.rrd``): one time series per quantity, a layout, the model.

Entities (paths escaped with ``rr.new_entity_path``)::

    coordinates/<q>        rates/<q>_dot
    energy/T  energy/V  energy/E  energy/H  energy/power  energy/residual
    inputs/<name>          outputs/<name>
    model/source           the model file (static TextDocument)
    outcome                how the run ended (TextLog at the end time)

Timelines: ``sim_time`` (duration, exact nanoseconds) and ``step`` (the row index).
The run's metadata are recording properties ``model``, ``parameters`` and ``units``.
"""

from __future__ import annotations

import os
import uuid
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import OutputError
from ..simulate.trajectory import Trajectory
from ._run_info import integrator_name, run_summary
from .atomic import atomic_path

# Observed quantities named as in the generated ``observe`` kernel -> entity under energy/.
ENERGY_ENTITIES = {
    "T": "T",
    "V": "V",
    "E": "E",
    "H": "H",
    "power": "power",
    "power_residual": "residual",
}
GROUPS = ("energy", "inputs", "outputs")
_GROUP_TITLES = {"energy": "Energy", "inputs": "Inputs", "outputs": "Outputs"}


def write_rrd(
    trajectory: Trajectory,
    path: str | os.PathLike[str],
    *,
    recording_id: str | uuid.UUID | None = None,
    application_id: str = "mechc",
    groups: Mapping[str, str] | None = None,
    extra_logger: Callable[[Any], None] | None = None,
    spatial: bool = False,
) -> Path:
    """Write ``trajectory`` as a rerun recording at ``path`` (atomically) and return the path.

    ``groups`` maps an observed name to ``"energy"``, ``"inputs"`` or ``"outputs"``;
    names it leaves out go to ``energy`` when they are one of ``T V E H power
    power_residual``, else to ``outputs``. ``extra_logger(rec)`` may log more (3D
    geometry) into the ``rr.RecordingStream`` before the file is closed; ``spatial`` adds a
    3D view of ``/world`` to the default blueprint.
    """
    import rerun as rr

    target = Path(path)
    placement = observed_entities(trajectory.observed_names, groups)
    rec = rr.RecordingStream(
        application_id, recording_id=recording_id if recording_id is not None else uuid.uuid4()
    )
    if not rec.is_enabled():
        raise OutputError(
            f"cannot write `{target}`: rerun logging is disabled (RERUN=off in the environment); "
            "unset RERUN to write recordings"
        )
    with atomic_path(target) as temporary:
        try:
            rec.save(temporary, default_blueprint=_blueprint(trajectory, placement, spatial))
            if hasattr(rec, "set_log_time_enabled"):
                rec.set_log_time_enabled(False)  # a simulation has no meaningful wall-clock timeline
            _log_properties(rec, trajectory)
            _log_series(rec, trajectory, placement)
            _log_model_and_outcome(rec, trajectory)
            if extra_logger is not None:
                extra_logger(rec)
        finally:
            rec.disconnect()  # flushes and writes the footer; must precede the rename
    return target


def observed_entities(
    observed_names: tuple[str, ...], groups: Mapping[str, str] | None = None
) -> dict[str, tuple[str, str]]:
    """Observed name -> (group, entity name) for every observed quantity."""
    groups = dict(groups or {})
    unknown = sorted(set(groups) - set(observed_names))
    if unknown:
        raise ValueError(
            f"groups names {unknown} that are not observed; the observed names are {list(observed_names)}"
        )
    placement = {}
    for name in observed_names:
        group = groups.get(name, "energy" if name in ENERGY_ENTITIES else "outputs")
        if group not in GROUPS:
            raise ValueError(
                f"group of `{name}` must be one of {GROUPS}, got {group!r}; e.g. groups={{{name!r}: 'outputs'}}"
            )
        entity = ENERGY_ENTITIES.get(name, name) if group == "energy" else name
        placement[name] = (group, entity)
    return placement


def _coordinates_and_rates(trajectory: Trajectory) -> tuple[tuple[str, ...], tuple[str, ...]]:
    n = len(trajectory.state_names) // 2
    return trajectory.state_names[:n], trajectory.state_names[n:]


def _log_properties(rec: Any, trajectory: Trajectory) -> None:
    rec.send_recording_name(f"{trajectory.model_name} ({integrator_name(trajectory.integrator)})")
    rec.send_property("model", _any_values(run_summary(trajectory)))
    if trajectory.parameters:
        rec.send_property("parameters", _any_values({k: float(v) for k, v in trajectory.parameters.items()}))
    if trajectory.units:
        rec.send_property("units", _any_values({k: str(v) for k, v in trajectory.units.items()}))


def _any_values(values: Mapping[str, str | float | int]) -> Any:
    """``rr.AnyValues`` from explicitly typed arrays.

    ``rr.AnyValues(**values)`` infers each field's type once per process and keyed by
    the field name alone, so a unit ``m = "kg"`` after a parameter ``m = 1.0`` (or
    after another run) fails; typed ``pa.Array``s bypass that registry.
    """
    import pyarrow as pa
    import rerun as rr

    properties = rr.AnyValues()
    for name, value in values.items():
        if isinstance(value, bool):
            array = pa.array([value], type=pa.bool_())
        elif isinstance(value, int):
            array = pa.array([value], type=pa.int64())
        elif isinstance(value, float):
            array = pa.array([value], type=pa.float64())
        else:
            array = pa.array([str(value)], type=pa.string())
        properties = properties.with_component_from_data(name, array)
    return properties


def _log_series(rec: Any, trajectory: Trajectory, placement: Mapping[str, tuple[str, str]]) -> None:
    """Every column with one ``send_columns`` call per entity (never one ``log`` per row)."""
    import rerun as rr

    # TimeColumn(duration=<float array>) truncates to ns; rounding keeps t exact to 0.5 ns.
    nanoseconds = np.round(np.asarray(trajectory.times, dtype=np.float64) * 1e9).astype(np.int64)
    times = [
        rr.TimeColumn("sim_time", duration=nanoseconds.astype("timedelta64[ns]")),
        rr.TimeColumn("step", sequence=np.arange(len(nanoseconds), dtype=np.int64)),
    ]
    coordinates, rates = _coordinates_and_rates(trajectory)
    series = [("coordinates", name, name) for name in coordinates]
    series += [("rates", name, name) for name in rates]
    series += [(group, entity, name) for name, (group, entity) in placement.items()]
    for group, entity, name in series:
        entity_path = rr.new_entity_path([group, entity])
        rec.log(entity_path, rr.SeriesLines(names=name), static=True)
        values = np.ascontiguousarray(trajectory.column(name), dtype=np.float64)
        rec.send_columns(entity_path, indexes=times, columns=rr.Scalars.columns(scalars=values))


def _log_model_and_outcome(rec: Any, trajectory: Trajectory) -> None:
    import rerun as rr

    if trajectory.source_text:
        rec.log("model/source", rr.TextDocument(trajectory.source_text, media_type=rr.MediaType.TEXT), static=True)
    end = len(trajectory.times) - 1
    if end >= 0:
        rec.set_time("sim_time", duration=np.timedelta64(int(round(trajectory.times[end] * 1e9)), "ns"))
        rec.set_time("step", sequence=end)
    level = rr.TextLogLevel.INFO if trajectory.outcome.ok else rr.TextLogLevel.WARN
    rec.log("outcome", rr.TextLog(trajectory.message, level=level))
    rec.reset_time()


def _blueprint(trajectory: Trajectory, placement: Mapping[str, tuple[str, str]], spatial: bool = False) -> Any:
    """Time series of coordinates, rates, energy, inputs and outputs beside the model text."""
    import rerun.blueprint as rrb

    coordinates, rates = _coordinates_and_rates(trajectory)
    present = {group for group, _ in placement.values()}
    plots = []
    if coordinates:
        plots.append(rrb.TimeSeriesView(name="Coordinates", origin="/coordinates", contents=["/coordinates/**"]))
    if rates:
        plots.append(rrb.TimeSeriesView(name="Rates", origin="/rates", contents=["/rates/**"]))
    for group in GROUPS:
        if group in present:
            plots.append(rrb.TimeSeriesView(name=_GROUP_TITLES[group], origin=f"/{group}", contents=[f"/{group}/**"]))
    side = rrb.Vertical(
        rrb.TextDocumentView(name="Model", origin="/model"),
        rrb.TextLogView(name="Outcome", origin="/outcome"),
        row_shares=[4, 1],
    )
    layout = rrb.Horizontal(rrb.Vertical(*plots), side, column_shares=[3, 1]) if plots else side
    if spatial:
        layout = rrb.Horizontal(rrb.Spatial3DView(name="Bodies", origin="/world"), layout, column_shares=[2, 3])
    return rrb.Blueprint(layout, rrb.TimePanel(timeline="sim_time"), collapse_panels=False)
