"""Geodetic outputs of a model with a ``navigation`` origin: table columns and the map of the recording.

The world frame of such a model is North-East-Down at the origin; each tracked body's origin
(``body_poses``) is turned into WGS-84 latitude, longitude, height and ECEF coordinates by
``kinematics.geodetic.geodetic_columns`` (eqs. 2.113–2.114), after the run, in numpy (a ``vehicle:`` is
the one tracked body ``vehicle``, at its states x, y, z, ``log/vehicle_pose.py``):

    b.latitude b.longitude (°)  b.height (m)  b.ecef_x b.ecef_y b.ecef_z (m)

In the recording: ``map/<body>`` GeoPoints per stored row and ``map/<body>/track`` the whole track as a
GeoLineStrings, shown in a map view; the 3D view keeps NED with z down (``ViewCoordinates.FRD``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

SUFFIXES = ("latitude", "longitude", "height", "ecef_x", "ecef_y", "ecef_z")


def navigation_of(compiled: Any):
    return getattr(getattr(compiled, "model", None), "navigation", None)


def navigation_columns(compiled: Any, run: Any, poses: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """``<body>.latitude`` … for each tracked body (empty without a navigation origin)."""
    navigation = navigation_of(compiled)
    if navigation is None or len(run.times) == 0:
        return {}
    from .vehicle_pose import VEHICLE_BODY, vehicle_poses

    vehicle = vehicle_poses(compiled, run)
    if vehicle is not None:  # a `vehicle:` is the one tracked body, its η gives the NED position
        poses, names = vehicle[:, None, :], (VEHICLE_BODY,)
    else:
        names = tuple(getattr(compiled.module, "BODY_NAMES", ()))
    if not names:
        return {}
    if poses is None:
        from .rerun_bodies import body_poses

        poses = body_poses(compiled, run)
    from ..kinematics.geodetic import GeodeticOrigin, geodetic_columns  # (mechc.kinematics imports symengine)

    origin = GeodeticOrigin(navigation.latitude, navigation.longitude, navigation.height)
    columns = {}
    for body in navigation.bodies:
        ned = poses[:, names.index(body), :3]
        values = geodetic_columns(ned[:, 0], ned[:, 1], ned[:, 2], origin)
        columns.update({f"{body}.{s}": values[s] for s in SUFFIXES})
    return columns


def log_map(rec: Any, compiled: Any, run: Any, times: list, colours: dict) -> bool:
    """Log each tracked body's geodetic position per row and its whole track; whether anything was logged."""
    import rerun as rr

    columns = navigation_columns(compiled, run)
    if not columns:
        return False
    for body in navigation_of(compiled).bodies:
        lat_lon = np.column_stack([columns[f"{body}.latitude"], columns[f"{body}.longitude"]])
        colour = colours.get(body, (30, 120, 200))
        rec.log(f"map/{body}/track", rr.GeoLineStrings(lat_lon=[lat_lon], radii=rr.Radius.ui_points(2.0),
                                                       colors=[colour]), static=True)  # fmt: skip
        rec.log(f"map/{body}", rr.GeoPoints.from_fields(radii=rr.Radius.ui_points(6.0), colors=[colour]), static=True)
        rec.send_columns(f"map/{body}", indexes=times, columns=rr.GeoPoints.columns(positions=lat_lon))
    return True


def map_view() -> Any:
    import rerun.blueprint as rrb

    return rrb.MapView(name="Map", origin="/map", background=rrb.MapProvider.OpenStreetMap)
