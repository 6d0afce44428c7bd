"""The default camera and grid of the 3D view, framed to the whole motion.

Framing (``SceneFraming``): the bounding box of every body origin, centre of mass, point and shape
over the whole run. When all of them stay in one plane (the smallest singular value of their spread
is below ``PLANAR_TOLERANCE`` of the largest) the camera looks along the plane's normal, with the grid
in that plane behind the motion; otherwise it looks obliquely from the front, above, with the grid
on the floor. The distance fits the box into the view's field of view with ``MARGIN`` to spare.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .body_geometry import centre_of_mass, number_of, shape_reach

PLANAR_TOLERANCE = 1e-6  # relative spread across the plane below which a motion counts as planar
FIELD_OF_VIEW = math.radians(55.0)  # rerun's default vertical field of view of a 3D view
VIEW_ASPECT = 1.25  # width / height the framing assumes for the 3D view (about what the layout gives it)
MARGIN = 1.08  # the box fills 1 / MARGIN of the view, in its tighter direction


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


def scene_framing(mechanism, names, poses, paths, values, up_is_y: bool, *, z_down: bool = False) -> SceneFraming:
    """Bounds of everything drawn over the run, the plane of motion if there is one, camera and grid.

    ``z_down``: a North-East-Down world, up is −z; a horizontal motion is seen from above with north up."""
    index = {name: b for b, name in enumerate(names)}
    moving = [poses[:, :, :3].reshape(-1, 3)] + [path for path in paths.values()]
    solids, reaches = [], []
    for body in mechanism.bodies:
        pose = poses[:, index[body.name]]
        local = np.array(centre_of_mass(body, values))
        centre = pose[:, :3] + pose[:, 3:].reshape(-1, 3, 3) @ local if np.any(local) else pose[:, :3]
        if np.any(local):
            moving.append(centre)  # (a centre at the origin is already among the origins)
        reach = shape_reach(body, values)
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


def up_axis_is_y(mechanism, values) -> bool:
    """Up is against gravity: −y gravity gives a y-up view, otherwise z up."""
    if mechanism.gravity is not None:
        g = [number_of(e, values) for e in mechanism.gravity]
        return abs(g[1]) > abs(g[2]) and abs(g[1]) >= abs(g[0])
    return False
