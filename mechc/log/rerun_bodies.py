"""The 3D view of a mechanism in a rerun recording: bodies drawn as bodies, framed to the whole motion.

Entities (all under ``world``, whose ``ViewCoordinates`` put up against gravity)::

    world/<body>            Transform3D (translation + quaternion) per stored row: the body's world pose
    world/<body>/shape      its solid shape (static, body frame, at the centre of mass), in the body's colour
    world/<body>/link       segments from its joint to each child joint and to each of its points (static,
                            body frame): a mechanism of massless rods is visibly connected
    world/<body>/mass       a ball at the centre of mass of a body with mass but no shape
    world/points/<point>    a marker per stored row, in the colour of the point's body
    world/paths/<point>     the whole path of the point as one line strip, same colour
    world/frame             the world axes x, y, z (red, green, blue) and the pivots of joints on the world

The camera and grid are in ``scene_framing.py``, each body's drawn geometry (shape, links,
reach) in ``body_geometry.py``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from ..schema.dynamics import mechanism_of
from .body_geometry import centre_of_mass, number_of, segment_length, shape_reach, solid_shape
from .body_geometry import joint_position as joint_position
from .body_geometry import link_segments as link_segments
from .colours import Colour, owner_hue, shade
from .quaternion_arrays import quaternion_from_matrix
from .scene_framing import SceneFraming as SceneFraming
from .scene_framing import axes_length as axes_length
from .scene_framing import scene_framing as scene_framing
from .scene_framing import up_axis_is_y

LINK_RADIUS = 0.012  # × scene size (at most 0.15 × the bodies' median size): segments to child joints / points
MARKER_RADIUS = 0.025  # × scene size (at most 0.35 × the bodies' median size): markers, pivots, mass balls
MIN_MARKER = 0.008  # × scene size: a marker is never smaller (about 5 px in the default view)
PATH_RADIUS = 0.0015  # × scene size
AXES_COLOURS = ((220, 50, 47), (60, 160, 60), (38, 110, 210))


@dataclass(frozen=True)
class BodyScene:
    """Everything the 3D view draws, computed once from the run; :meth:`log` writes it."""

    names: tuple[str, ...]
    poses: np.ndarray  # (rows, bodies, 12): origin, then R row by row
    times: np.ndarray
    mechanism: Any
    values: Mapping[str, float]
    colours: Mapping[str, Colour]
    point_paths: Mapping[str, np.ndarray]  # point -> (rows, 3) world positions
    framing: SceneFraming
    up_is_y: bool
    z_down: bool = False  # a North-East-Down world (``navigation``): x north, y east, z down

    def colour(self, body: str) -> Colour:
        return tuple(self.colours.get(body, owner_hue(self.names.index(body))))  # type: ignore[return-value]

    def view(self, name: str = "Bodies") -> Any:
        """The 3D view of ``/world`` with this framing as its default camera."""
        import rerun as rr
        import rerun.blueprint as rrb

        f = self.framing
        return rrb.Spatial3DView(
            name=name,
            origin="/world",
            eye_controls=rrb.EyeControls3D(position=f.eye, look_target=f.target, eye_up=f.up),
            line_grid=rrb.LineGrid3D(visible=True, spacing=f.grid_spacing,
                                     plane=rr.components.Plane3D(f.grid_normal, f.grid_distance)),  # fmt: skip
        )

    def log(self, rec: Any) -> None:
        """Poses as columns (one ``send_columns`` per body), geometry once, static."""
        import rerun as rr

        nanoseconds = np.round(self.times * 1e9).astype(np.int64).astype("timedelta64[ns]")
        times = [rr.TimeColumn("sim_time", duration=nanoseconds),
                 rr.TimeColumn("step", sequence=np.arange(len(self.times), dtype=np.int64))]  # fmt: skip
        if self.z_down:
            up = rr.ViewCoordinates.FRD  # NED: x forward (north), y right (east), z down
        else:
            up = rr.ViewCoordinates.RIGHT_HAND_Y_UP if self.up_is_y else rr.ViewCoordinates.RIGHT_HAND_Z_UP
        rec.log("world", up, static=True)
        scale = self.framing.size
        marker, link = self._radii(scale)
        self._log_frame(rec, rr, scale, marker)
        for b, name in enumerate(self.names):
            rotation = self.poses[:, b, 3:].reshape(-1, 3, 3)
            rec.send_columns(f"world/{name}", indexes=times, columns=rr.Transform3D.columns(
                translation=self.poses[:, b, :3], quaternion=quaternion_from_matrix(rotation)))  # fmt: skip
        for body in self.mechanism.bodies:
            colour = self.colour(body.name)
            shape = solid_shape(rr, body, self.values, colour)
            if shape is not None:
                rec.log(f"world/{body.name}/shape", shape, static=True)
            elif number_of(body.mass, self.values) > 0:
                centre = centre_of_mass(body, self.values)
                rec.log(f"world/{body.name}/mass", rr.Points3D([centre], radii=1.4 * marker, colors=[colour]),
                        static=True)  # fmt: skip
            segments = [s for s in link_segments(self.mechanism, body.name, self.values)
                        if segment_length(s) > 1e-12 * scale]  # fmt: skip
            if segments:
                rec.log(f"world/{body.name}/link", rr.LineStrips3D(segments, radii=link, colors=[colour]), static=True)
        for point in self.mechanism.points:
            colour = tuple(self.colours.get(point.name, self.colour(point.body)))
            path = self.point_paths[point.name]
            # The path thin in the body's colour, the point itself in a dark shade of it: both stand out.
            rec.log(f"world/paths/{point.name}", rr.LineStrips3D([path], radii=PATH_RADIUS * scale, colors=[colour]),
                    static=True)  # fmt: skip
            entity = f"world/points/{point.name}"
            rec.log(entity, rr.Points3D.from_fields(radii=marker, colors=[shade(colour, 0, 3)]), static=True)
            rec.send_columns(entity, indexes=times, columns=rr.Points3D.columns(positions=path))

    def _radii(self, scale: float) -> tuple[float, float]:
        """Marker and link radii: a share of the scene, but not much fatter than a share of the bodies themselves
        (a small box falling 50 m is a dot where the box is, not a ball hiding it)."""
        sizes = [shape_reach(body, self.values) for body in self.mechanism.bodies]
        sizes += [segment_length(s) for body in self.mechanism.bodies
                  for s in link_segments(self.mechanism, body.name, self.values)]  # fmt: skip
        sizes = [x for x in sizes if x > 1e-12 * scale]
        body = float(np.median(sizes)) if sizes else scale
        marker = min(MARKER_RADIUS * scale, max(0.35 * body, MIN_MARKER * scale))  # always a visible dot
        return marker, min(LINK_RADIUS * scale, max(0.15 * body, MIN_MARKER / 3 * scale))

    def _log_frame(self, rec, rr, scale: float, marker: float) -> None:
        length = axes_length(scale)
        rec.log("world/frame/axes", rr.Arrows3D(vectors=np.eye(3) * length, radii=0.004 * scale, colors=AXES_COLOURS,
                                                labels=["x", "y", "z"]), static=True)  # fmt: skip
        pivots = [joint_position(body, self.values) for body in self.mechanism.bodies
                  if body.parent is None and body.joint.kind == "revolute"]  # fmt: skip
        if pivots:
            rec.log("world/frame/pivots", rr.Points3D(pivots, radii=marker, colors=[(60, 60, 60)]), static=True)


def body_scene(compiled: Any, run: Any, colours: Mapping[str, Colour] | None = None) -> BodyScene | None:
    """The scene of a model with bodies, or None for a model without (or a run without rows)."""
    names = tuple(getattr(compiled.module, "BODY_NAMES", ()))
    model = getattr(compiled, "model", None)
    mechanism = mechanism_of(model.dynamics) if model is not None else None
    if not names or mechanism is None or len(run.times) == 0:
        return None
    values = dict(run.parameters)
    poses = body_poses(compiled, run)
    index = {name: b for b, name in enumerate(names)}
    paths = {}
    for point in mechanism.points:
        local = np.array([number_of(e, values) for e in point.position] if point.position else [0.0, 0.0, 0.0])
        pose = poses[:, index[point.body]]
        paths[point.name] = pose[:, :3] + pose[:, 3:].reshape(-1, 3, 3) @ local
    up_is_y = up_axis_is_y(mechanism, values)
    z_down = getattr(model, "navigation", None) is not None
    framing = scene_framing(mechanism, names, poses, paths, values, up_is_y and not z_down, z_down=z_down)
    return BodyScene(names, poses, np.asarray(run.times, dtype=np.float64), mechanism, values, dict(colours or {}),
                     paths, framing, up_is_y and not z_down, z_down)  # fmt: skip


def body_logger(compiled: Any, run: Any) -> Callable[[Any], None] | None:
    """An ``extra_logger(rec)`` for ``write_rrd`` when the model has bodies, else None."""
    scene = body_scene(compiled, run)
    return None if scene is None else scene.log


def body_poses(compiled: Any, run: Any) -> np.ndarray:
    """(rows, bodies, 12): each body's world origin and rotation (row-major) from the ``body_poses`` kernel."""
    values = dict(run.parameters)
    p = np.array([values[name] for name in compiled.parameter_names], dtype=np.float64)
    poses = np.empty((len(run.times), len(compiled.module.BODY_NAMES), 12))
    compiled.module.body_poses(np.asarray(run.times, dtype=np.float64), np.ascontiguousarray(run.states), p, poses)
    return poses
