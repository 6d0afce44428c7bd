"""A trajectory as a rerun recording (``.rrd``): one time series per quantity, a layout, the model.

Entities (paths escaped with ``rr.new_entity_path``)::

    coordinates/<q>        rates/<q>_dot          momenta/p_<q>        states/<x>
    energy/T  energy/V  energy/E  energy/H  energy/power  energy/residual  (and dH_dt, ... H_d)
    constraints/lambda_<c> (the multiplier λ of constraint c)  constraints/<c>_position_residual ...
    inputs/<name>          outputs/<name>
    world/...              the 3D view of a model with bodies (see ``rerun_bodies``)
    model/source           the model file (static TextDocument)
    outcome                how the run ended (TextLog at the end time)

Each series carries its legend name, colour and width (static ``SeriesLines``); the default
blueprint puts them in panels by kind and unit (``series_layout``) beside the 3D view and the
model text. Timelines: ``sim_time`` (duration, exact nanoseconds) and ``step`` (the row index).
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
from .legend_placement import place_legend
from .model_facts import model_facts
from .series_layout import GROUPS as GROUPS
from .series_layout import ModelFacts, Panel, owner_colours, panels

PLOT_SHARE = 0.6  # of the width, for the grid of plots; the 3D view and the model text take the rest
PLOT_SHARE_WITHOUT_3D = 0.72  # the model text alone needs less
PLOTS_PER_ROW = 3
SCREEN = (1920, 1080)  # px; the legends are placed for this window size


def write_rrd(
    trajectory: Trajectory,
    path: str | os.PathLike[str],
    *,
    model: Any = None,
    recording_id: str | uuid.UUID | None = None,
    application_id: str = "mechc",
    groups: Mapping[str, str] | None = None,
    extra_logger: Callable[[Any], None] | None = None,
    spatial: bool | None = None,
) -> Path:
    """Write ``trajectory`` as a rerun recording at ``path`` (atomically) and return the path.

    ``model`` is the ``CompiledModel`` that ran (``mechc.compile_model``): with it the
    recording knows the inputs, controls, constraints, units and bodies of the model, and a
    model with bodies gets its 3D view. ``groups`` maps an observed name to ``"energy"``,
    ``"inputs"``, ``"outputs"`` or ``"constraints"`` (overriding what the model says).
    ``extra_logger(rec)`` may log more into the ``rr.RecordingStream`` before the file is
    closed; ``spatial`` adds (or with False removes) the 3D view of ``/world``.
    """
    import rerun as rr

    from .rerun_bodies import body_scene

    target = Path(path)
    if model is not None:
        facts = model_facts(model)
    else:  # the run's units of its state variables (the others are parameters')
        facts = ModelFacts(units={n: u for n, u in trajectory.units.items() if n in trajectory.state_names})
    layout = panels(trajectory.state_names, trajectory.observed_names, facts, groups)
    scene = None
    if model is not None and spatial is not False:
        scene = body_scene(model, trajectory, owner_colours(trajectory.state_names, trajectory.observed_names,
                                                            facts, groups))  # fmt: skip
        if scene is None:  # a `vehicle:` drawn as a body in NED (log/rerun_vehicle.py)
            from .rerun_vehicle import vehicle_scene

            scene = vehicle_scene(model, trajectory)
    rec = rr.RecordingStream(
        application_id, recording_id=recording_id if recording_id is not None else uuid.uuid4()
    )
    if not rec.is_enabled():
        raise OutputError(
            f"cannot write `{target}`: rerun logging is disabled (RERUN=off in the environment); "
            "unset RERUN to write recordings"
        )
    spatial_view = scene.view() if scene is not None else _plain_spatial_view() if spatial else None
    from .navigation import map_view, navigation_of

    geographic = model is not None and navigation_of(model) is not None and len(trajectory.times) > 0
    with atomic_path(target) as temporary:
        try:
            rec.save(temporary, default_blueprint=_blueprint(trajectory, layout, spatial_view,
                                                             map_view() if geographic else None))  # fmt: skip
            if hasattr(rec, "set_log_time_enabled"):
                rec.set_log_time_enabled(False)  # a simulation has no meaningful wall-clock timeline
            _log_properties(rec, trajectory, getattr(getattr(model, "model", None), "output_units", {}))
            _log_series(rec, trajectory, layout)
            _log_model_and_outcome(rec, trajectory)
            if scene is not None:
                scene.log(rec)
            if geographic:
                _log_map(rec, model, trajectory, scene)
            if extra_logger is not None:
                extra_logger(rec)
        finally:
            rec.disconnect()  # flushes and writes the footer; must precede the rename
    return target


def _log_properties(rec: Any, trajectory: Trajectory, output_units: Mapping[str, str] | None = None) -> None:
    rec.send_recording_name(f"{trajectory.model_name} ({integrator_name(trajectory.integrator)})")
    rec.send_property("model", _any_values(run_summary(trajectory)))
    if trajectory.parameters:
        rec.send_property("parameters", _any_values({k: float(v) for k, v in trajectory.parameters.items()}))
    units = {**trajectory.units, **(output_units or {})}
    if units:
        rec.send_property("units", _any_values({k: str(v) for k, v in units.items()}))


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


def _log_series(rec: Any, trajectory: Trajectory, layout: tuple[Panel, ...]) -> None:
    """Every column with one ``send_columns`` call per entity (never one ``log`` per row)."""
    import rerun as rr

    # TimeColumn(duration=<float array>) truncates to ns; rounding keeps t exact to 0.5 ns.
    nanoseconds = np.round(np.asarray(trajectory.times, dtype=np.float64) * 1e9).astype(np.int64)
    times = [
        rr.TimeColumn("sim_time", duration=nanoseconds.astype("timedelta64[ns]")),
        rr.TimeColumn("step", sequence=np.arange(len(nanoseconds), dtype=np.int64)),
    ]
    for panel in layout:
        for series in panel.series:
            entity_path = rr.new_entity_path(list(series.entity))
            red, green, blue = series.colour
            packed = np.array([(red << 24) | (green << 16) | (blue << 8) | 0xFF], dtype=np.uint32)  # RGBA
            style = rr.SeriesLines(names=series.label, colors=packed, widths=np.array([series.width], np.float32))
            rec.log(entity_path, style, static=True)
            values = np.ascontiguousarray(trajectory.column(series.column), dtype=np.float64)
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


def _log_map(rec: Any, model: Any, trajectory: Trajectory, scene: Any) -> None:
    """The tracked bodies on the map (``log/navigation.py``), in their colours of the 3D view."""
    import rerun as rr

    from .navigation import log_map

    nanoseconds = np.round(np.asarray(trajectory.times) * 1e9).astype(np.int64).astype("timedelta64[ns]")
    times = [rr.TimeColumn("sim_time", duration=nanoseconds),
             rr.TimeColumn("step", sequence=np.arange(len(trajectory.times), dtype=np.int64))]  # fmt: skip
    colours = {name: tuple(scene.colour(name)) for name in scene.names} if scene is not None else {}
    log_map(rec, model, trajectory, times, colours)


def _blueprint(trajectory: Trajectory, layout: tuple[Panel, ...], spatial_view: Any = None, map_view: Any = None) -> Any:
    """The 3D view (with bodies) and the model text on the left, the plot panels in a grid on the right.

    A series that is exactly zero over the whole run (the z of a planar motion) stays in the recording but is
    left out of a panel that has other series; the panel's title names it (``tool_z ≡ 0``).
    """
    import rerun as rr
    import rerun.blueprint as rrb

    share = PLOT_SHARE if spatial_view is not None else PLOT_SHARE_WITHOUT_3D
    rows = panel_rows(len(layout))
    plots = []
    for panel, in_row in zip(layout, [n for n in rows for _ in range(n)]):
        # The plot area of this panel on a 1920 x 1080 screen (titles, axes and the time panel taken off).
        width, height = SCREEN[0] * share / in_row - 70, (SCREEN[1] - 90) / max(len(rows), 1) - 55
        zero = [s for s in panel.series if _is_zero(trajectory.column(s.column))]
        shown = [s for s in panel.series if s not in zero] or list(panel.series)
        hidden = [s.label for s in panel.series if s not in shown]
        title = f"{panel.title} · {', '.join(hidden)} ≡ 0" if hidden else panel.title
        legend = place_legend(trajectory.times, [trajectory.column(s.column) for s in shown],
                              [s.label for s in shown], width=width, height=height)  # fmt: skip
        plots.append(rrb.TimeSeriesView(
            name=title,
            origin="/",
            contents=[str(rr.new_entity_path(list(s.entity))) for s in shown],
            plot_legend=rrb.PlotLegend(corner=getattr(rrb.Corner2D, legend.corner), visible=True),
            axis_y=rrb.ScalarAxis(range=legend.value_range, zoom_lock=False) if legend.value_range else None,
        ))  # fmt: skip
    model = rrb.TextDocumentView(name="Model", origin="/model")
    outcome = rrb.TextLogView(name="Outcome", origin="/outcome")
    grid = None
    if plots:
        chunks, start = [], 0
        for n in rows:
            chunks.append(rrb.Horizontal(*plots[start:start + n]) if n > 1 else plots[start])
            start += n
        grid = rrb.Vertical(*chunks) if len(chunks) > 1 else chunks[0]
    if spatial_view is not None and map_view is not None:
        left = rrb.Vertical(spatial_view, map_view, model, outcome, row_shares=[4, 3, 2, 1])
    elif spatial_view is not None:
        left = rrb.Vertical(spatial_view, model, outcome, row_shares=[6, 3, 1])
    else:
        left = rrb.Vertical(model, outcome, row_shares=[8, 1])
    plot_share = round(100 * share)
    layout_view = rrb.Horizontal(left, grid, column_shares=[100 - plot_share, plot_share]) if grid is not None else left
    return rrb.Blueprint(
        layout_view,
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(timeline="sim_time", state="collapsed", play_state="paused"),
        collapse_panels=False,
    )


def panel_rows(count: int) -> list[int]:
    """Panels per row: one per row up to 3, then rows of at most 3 filled evenly (7 -> 3, 2, 2)."""
    if count <= 3:
        return [1] * count
    rows = -(-count // PLOTS_PER_ROW)
    return [count // rows + (1 if k < count % rows else 0) for k in range(rows)]


def _is_zero(values: np.ndarray) -> bool:
    return values.size > 0 and not np.any(values)


def _plain_spatial_view() -> Any:
    import rerun.blueprint as rrb

    return rrb.Spatial3DView(name="Bodies", origin="/world")
