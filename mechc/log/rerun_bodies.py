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

Framing (``SceneFraming``): the bounding box of every body origin, centre of mass, point and shape
over the whole run. When all of them stay in one plane (the smallest singular value of their spread
is below ``PLANAR_TOLERANCE`` of the largest) the camera looks along the plane's normal, with the grid
in that plane behind the motion; otherwise it looks obliquely from the front, above, with the grid
on the floor. The distance fits the box into the view's field of view with ``MARGIN`` to spare.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from ..expr import evaluate
from .quaternion_arrays import quaternion_from_matrix
from ..schema.dynamics import mechanism_of
from .colours import Colour, owner_hue, shade

PLANAR_TOLERANCE = 1e-6  # relative spread across the plane below which a motion counts as planar
FIELD_OF_VIEW = math.radians(55.0)  # rerun's default vertical field of view of a 3D view
VIEW_ASPECT = 1.25  # width / height the framing assumes for the 3D view (about what the layout gives it)
MARGIN = 1.08  # the box fills 1 / MARGIN of the view, in its tighter direction
ROD_RADIUS = 0.035  # × length: a rod shape's radius (it has none of its own)
LINK_RADIUS = 0.012  # × scene size (at most 0.15 × the bodies' median size): segments to child joints / points
MARKER_RADIUS = 0.025  # × scene size (at most 0.35 × the bodies' median size): markers, pivots, mass balls
MIN_MARKER = 0.008  # × scene size: a marker is never smaller (about 5 px in the default view)
PATH_RADIUS = 0.0015  # × scene size
AXES_COLOURS = ((220, 50, 47), (60, 160, 60), (38, 110, 210))


@dataclass(frozen=True)
class SceneFraming:
    """Where the default camera of the 3D view stands and looks, and the grid behind the motion."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float]
    lower: tuple[float, float, float]  # bounding box of everything drawn, over the whole run
    upper: tuple[float, float, float]
    normal: tuple[float, float, float] | None  # of the plane of motion; None when the motion is spatial
    grid_normal: tuple[float, float, float]
    grid_distance: float  # the grid plane is {x : grid_normal · x = grid_distance}
    grid_spacing: float

    @property
    def size(self) -> float:
        return float(np.linalg.norm(np.subtract(self.upper, self.lower)))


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
            shape = _shape(rr, body, self.values, colour)
            if shape is not None:
                rec.log(f"world/{body.name}/shape", shape, static=True)
            elif _number(body.mass, self.values) > 0:
                centre = _centre_of_mass(body, self.values)
                rec.log(f"world/{body.name}/mass", rr.Points3D([centre], radii=1.4 * marker, colors=[colour]),
                        static=True)  # fmt: skip
            segments = [s for s in link_segments(self.mechanism, body.name, self.values) if _length(s) > 1e-12 * scale]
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
        sizes = [_reach(body, self.values) for body in self.mechanism.bodies]
        sizes += [_length(s) for body in self.mechanism.bodies for s in link_segments(self.mechanism, body.name,
                                                                                      self.values)]  # fmt: skip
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
        local = np.array([_number(e, values) for e in point.position] if point.position else [0.0, 0.0, 0.0])
        pose = poses[:, index[point.body]]
        paths[point.name] = pose[:, :3] + pose[:, 3:].reshape(-1, 3, 3) @ local
    up_is_y = _up_is_y(mechanism, values)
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


def link_segments(mechanism: Any, body_name: str, values: Mapping[str, float]) -> list[np.ndarray]:
    """Segments in the body frame from its joint (the origin) to each child's joint and each of its points."""
    ends = [joint_position(child, values) for child in mechanism.bodies if child.parent == body_name]
    ends += [[_number(e, values) for e in point.position] if point.position else [0.0, 0.0, 0.0]
             for point in mechanism.points if point.body == body_name]  # fmt: skip
    unique = list(dict.fromkeys(tuple(end) for end in ends))  # a point at a child's joint: one segment
    return [np.array([[0.0, 0.0, 0.0], end], dtype=np.float64) for end in unique]


def joint_position(body: Any, values: Mapping[str, float]) -> list[float]:
    """Where the body's joint sits in its parent's frame (``offset``, default 0)."""
    return [_number(e, values) for e in body.offset] if body.offset else [0.0, 0.0, 0.0]


def scene_framing(mechanism, names, poses, paths, values, up_is_y: bool, *, z_down: bool = False) -> SceneFraming:
    """Bounds of everything drawn over the run, the plane of motion if there is one, camera and grid.

    ``z_down``: a North-East-Down world, up is −z; a horizontal motion is seen from above with north up."""
    index = {name: b for b, name in enumerate(names)}
    moving = [poses[:, :, :3].reshape(-1, 3)] + [path for path in paths.values()]
    solids, reaches = [], []
    for body in mechanism.bodies:
        pose = poses[:, index[body.name]]
        local = np.array(_centre_of_mass(body, values))
        centre = pose[:, :3] + pose[:, 3:].reshape(-1, 3, 3) @ local if np.any(local) else pose[:, :3]
        if np.any(local):
            moving.append(centre)  # (a centre at the origin is already among the origins)
        reach = _reach(body, values)
        if reach > 0:
            solids.append(centre)
            reaches.append(np.full(len(centre), reach))
    points = _finite(np.concatenate(_distinct_tracks(moving) + [np.zeros((1, 3))]))
    if solids:
        stacked = np.concatenate(solids)
        kept = np.all(np.isfinite(stacked), axis=1)
        solid_centres, solid_reach = stacked[kept], np.concatenate(reaches)[kept]
    else:
        solid_centres, solid_reach = np.zeros((0, 3)), np.zeros(0)
    columns, solid_columns = np.ascontiguousarray(points.T), np.ascontiguousarray(solid_centres.T)  # fast reductions
    lower, upper = columns.min(axis=1), columns.max(axis=1)
    if solid_reach.size:
        lower = np.minimum(lower, (solid_columns - solid_reach).min(axis=1))
        upper = np.maximum(upper, (solid_columns + solid_reach).max(axis=1))
    up = np.array([0.0, 1.0, 0.0]) if up_is_y else np.array([0.0, 0.0, -1.0 if z_down else 1.0])
    normal = _plane_normal(points)
    size = max(float(np.linalg.norm(upper - lower)), 1e-3)
    if normal is not None:
        if abs(normal @ up) > 1 - 1e-9:  # motion in a horizontal plane: seen from above, screen-up is y or -z
            normal = up.copy()
            screen_up = np.array([0.0, 0.0, -1.0]) if up_is_y else np.array([1.0, 0.0, 0.0] if z_down else [0.0, 1.0, 0.0])
        else:
            screen_up = up - (up @ normal) * normal
            screen_up /= np.linalg.norm(screen_up)
            if np.sum(np.cross(screen_up, normal)) < 0:  # x (or the nearest axis) to the right
                normal = -normal
        forward = -normal
        grid_distance = float(np.min(points @ normal)) - 0.02 * size  # just behind the plane of motion
        grid_normal = normal
    else:
        screen_up = up
        horizontal = np.array([1.0, 0.0, 0.0])
        depth = np.cross(up, horizontal)  # -z for y up, +y for z up: towards the viewer's back
        forward = -(0.55 * horizontal - 0.8 * depth + 0.45 * up)
        forward /= np.linalg.norm(forward)
        grid_distance = float(lower @ up)
        grid_normal = up
    right = np.cross(forward, screen_up)
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    axes = np.eye(3) * axes_length(size)  # the tips of the world axes are in the view too
    target, distance = _fit(np.concatenate([points, axes]), solid_centres, solid_reach, right, true_up, forward)
    eye = target - distance * forward
    return SceneFraming(tuple(eye), tuple(target), tuple(screen_up), tuple(lower), tuple(upper),
                        None if normal is None else tuple(normal), tuple(grid_normal), grid_distance,
                        _nice_step(size / 8))  # fmt: skip


def axes_length(size: float) -> float:
    """Length of the drawn world axes: a round number about a quarter of the scene."""
    return _nice_step(0.25 * size)


def _fit(points, centres, reach, right, up, forward) -> tuple[np.ndarray, float]:
    """Target and distance at which every point (and every solid's sphere of reach) is in the view.

    Offsets across the view (a along ``right``, b along ``up``) are centred on the target; a point at depth z
    towards the eye is seen if D - z >= MARGIN max(|a| / (tan(fov/2) aspect), |b| / tan(fov/2)).
    """
    basis = np.stack([right, up, forward])
    a, b, depth = basis @ np.concatenate([points, centres]).T  # one product: offsets along right, up, forward
    margin = np.concatenate([np.zeros(len(points)), reach])
    mid_a = (np.max(a + margin) + np.min(a - margin)) / 2
    mid_b = (np.max(b + margin) + np.min(b - margin)) / 2
    mid_z = float(np.mean(depth))
    target = mid_a * right + mid_b * up + mid_z * forward
    tangent = math.tan(FIELD_OF_VIEW / 2)
    z = mid_z - depth + margin  # towards the eye; a solid's near side
    need = np.maximum((np.abs(a - mid_a) + margin) / (tangent * VIEW_ASPECT), (np.abs(b - mid_b) + margin) / tangent)
    return target, max(float(np.max(z + MARGIN * need)), 1e-3)


def _distinct_tracks(tracks: list[np.ndarray]) -> list[np.ndarray]:
    """The tracks (rows, 3) with repeats dropped: a track equal to an earlier one (a child's joint is its parent's
    point and centre of mass) and all but one row of a track that never moves (a joint fixed to the world)."""
    kept: list[np.ndarray] = []
    for track in tracks:
        if len(track) and np.array_equal(track, np.broadcast_to(track[0], track.shape)):
            track = track[:1]
        scale = float(np.max(np.abs(track), initial=0.0))
        if not any(k.shape == track.shape and np.allclose(k, track, rtol=0, atol=1e-12 * max(scale, 1.0))
                   for k in kept):  # fmt: skip
            kept.append(track)
    return kept


def _finite(points: np.ndarray) -> np.ndarray:
    return points[np.all(np.isfinite(points), axis=1)]


def _plane_normal(points: np.ndarray) -> np.ndarray | None:
    """The normal of the plane all ``points`` lie in (snapped to an axis when within rounding), or None."""
    spread = points - points.mean(axis=0)
    # Eigen-decomposition of the 3 x 3 scatter (cheap for many rows): eigenvalues are the squared singular values.
    squares, vectors = np.linalg.eigh(spread.T @ spread)
    if squares[-1] <= 0 or np.sqrt(max(squares[0], 0.0)) > PLANAR_TOLERANCE * np.sqrt(squares[-1]):
        return None
    normal = vectors[:, 0]
    axis = int(np.argmax(np.abs(normal)))
    if abs(normal[axis]) > 1 - 1e-9:
        normal = np.eye(3)[axis] * np.sign(normal[axis])
    return normal / np.linalg.norm(normal)


def _nice_step(length: float) -> float:
    """1, 2 or 5 times a power of ten, at most ``length``."""
    if not length > 0 or not math.isfinite(length):
        return 1.0
    power = 10 ** math.floor(math.log10(length))
    return max(step * power for step in (1, 2, 5) if step * power <= length)


def _length(segment: np.ndarray) -> float:
    return float(np.linalg.norm(segment[1] - segment[0]))


def _number(expression, values, default=0.0) -> float:
    try:
        return float(evaluate(expression, values))
    except (KeyError, ValueError, ArithmeticError, TypeError):
        return default


def _up_is_y(mechanism, values) -> bool:
    """Up is against gravity: −y gravity gives a y-up view, otherwise z up."""
    if mechanism.gravity is not None:
        g = [_number(e, values) for e in mechanism.gravity]
        return abs(g[1]) > abs(g[2]) and abs(g[1]) >= abs(g[0])
    return False


def _centre_of_mass(body, values) -> list[float]:
    return [_number(e, values) for e in body.centre_of_mass] if body.centre_of_mass else [0.0, 0.0, 0.0]


def _reach(body, values) -> float:
    """How far the body's shape reaches from its centre of mass (0 without a shape)."""
    if body.shape is None:
        return 0.0
    dims, kind = body.shape.dimensions, body.shape.kind
    if kind == "box":
        return 0.5 * math.hypot(*(_number(e, values) for e in dims["size"]))
    if kind == "sphere":
        return _number(dims["radius"], values)
    if kind == "cylinder":
        return math.hypot(_number(dims["radius"], values), _number(dims["length"], values) / 2)
    if kind == "rod":
        return _number(dims["length"], values) * (0.5 + ROD_RADIUS)
    return 0.0


_TURN_TO = {"x": ([0, 1, 0], 90.0), "y": ([1, 0, 0], -90.0), "z": ([0, 0, 1], 0.0)}  # +z onto the shape's axis


def _shape(rr, body, values, colour):
    """The body's shape, solid, in its colour; None without one (a `point` shape is a marker)."""
    if body.shape is None:
        return None
    centre = _centre_of_mass(body, values)
    dims, kind = body.shape.dimensions, body.shape.kind
    if kind == "box":
        half = [[_number(e, values) / 2 for e in dims["size"]]]
        return rr.Boxes3D(half_sizes=half, centers=[centre], fill_mode="solid", colors=[colour])
    if kind == "sphere":
        r = _number(dims["radius"], values)
        return rr.Ellipsoids3D(half_sizes=[[r, r, r]], centers=[centre], fill_mode="solid", colors=[colour])
    if kind in ("cylinder", "rod"):
        length = _number(dims["length"], values)
        axis, degrees = _TURN_TO[dims.get("axis") or ("x" if kind == "rod" else "z")]
        turn = rr.RotationAxisAngle(axis=axis, degrees=degrees)
        if kind == "cylinder":
            radius = _number(dims["radius"], values)
            return rr.Cylinders3D(lengths=[length], radii=[radius], centers=[centre], rotation_axis_angles=[turn],
                                  fill_mode="solid", colors=[colour])  # fmt: skip
        # A capsule runs +z from its translation: start half a length behind the centre, along the axis.
        direction = np.zeros(3)
        direction["xyz".index(dims.get("axis") or "x")] = 1.0
        start = np.asarray(centre) - direction * length / 2
        return rr.Capsules3D(lengths=[length], radii=[ROD_RADIUS * max(length, 1e-3)], translations=[start],
                             rotation_axis_angles=[turn], fill_mode="solid", colors=[colour])  # fmt: skip
    return rr.Points3D([centre], radii=0.03, colors=[colour])
