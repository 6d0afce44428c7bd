"""The 3D view of a ``vehicle:`` in a rerun recording: the vehicle as a body in its NED world, and its path.

Entities (``world`` has ``ViewCoordinates.FRD``: x north, y east, z down, as a NED world of ``bodies:``)::

    world/vehicle           Transform3D per stored row: translation (x, y, z), rotation R_b^n of the attitude
    world/vehicle/shape     the ellipsoid of its inertia (static, body axes, at the centre of mass, along the
                            principal axes of I_C; I_B of ``inertia_about: reference_point`` is moved, eq. 3.42)
    world/paths/vehicle     the whole path of B as one line strip

The ellipsoid is the uniform solid ellipsoid of the same mass and principal moments about G (along them):
a_i² = 5 (I_j + I_k − I_i) / (2 m); a semi-axis the moments leave ≤ 0 (a 4-DOF vessel gives no I_yy)
is drawn at ``THIN`` of the largest, so the shape stays visible. A vehicle that does not pitch (4-DOF,
3-DOF) has no I_yy: it is drawn as slender, I_yy = I_zz about G (Blanke and Christensen's vessel
becomes 48.6 m x 7.4 m x 7.4 m; the ship is 51.5 m long, 8.6 m wide).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .vehicle_pose import VEHICLE_BODY, vehicle_poses, vehicle_section

THIN = 0.15  # a degenerate semi-axis, relative to the largest
COLOUR = (38, 110, 210)


def inertia_ellipsoid(mass: float, inertia_c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(semi-axes, R): the solid ellipsoid of ``mass`` with the inertia ``inertia_c`` about its centre, its
    axes along the principal axes (the columns of R, a proper rotation from body axes)."""
    moments, axes = np.linalg.eigh(0.5 * (inertia_c + inertia_c.T))
    if np.linalg.det(axes) < 0:
        axes[:, 2] = -axes[:, 2]
    return ellipsoid_semi_axes(mass, moments), axes


def ellipsoid_semi_axes(mass: float, moments) -> np.ndarray:
    """Semi-axes of the solid ellipsoid with mass ``mass`` and principal moments ``moments`` (module docstring)."""
    moments = np.asarray(moments, dtype=np.float64)
    squares = np.array([moments[1] + moments[2] - moments[0], moments[0] + moments[2] - moments[1],
                        moments[0] + moments[1] - moments[2]]) * 5.0 / (2.0 * mass)  # fmt: skip
    axes = np.sqrt(np.clip(squares, 0.0, None))
    largest = float(axes.max()) if axes.max() > 0 else 1.0
    return np.maximum(axes, THIN * largest)


@dataclass
class VehicleScene:
    poses: np.ndarray  # (rows, 12)
    times: np.ndarray
    semi_axes: np.ndarray
    centre: np.ndarray  # r_G/B in body axes
    principal: np.ndarray  # columns: the principal axes in body axes
    names: tuple[str, ...] = (VEHICLE_BODY,)

    def colour(self, name: str) -> tuple[int, int, int]:
        return COLOUR

    def view(self, name: str = "3D") -> Any:
        import rerun.blueprint as rrb

        return rrb.Spatial3DView(name=name, origin="/world")

    def log(self, rec: Any) -> None:
        import rerun as rr

        rec.log("world", rr.ViewCoordinates.FRD, static=True)
        from .quaternion_arrays import quaternion_from_matrix

        principal = quaternion_from_matrix(self.principal).reshape(4)  # (x, y, z, w)
        rec.log("world/vehicle/shape", rr.Ellipsoids3D(centers=[self.centre], half_sizes=[self.semi_axes],
                                                       quaternions=[principal], colors=[COLOUR],
                                                       fill_mode="solid"), static=True)  # fmt: skip
        path = self.poses[:, :3]
        radius = 0.01 * float(self.semi_axes.max())
        rec.log("world/paths/vehicle", rr.LineStrips3D([path], radii=radius, colors=[COLOUR]), static=True)
        nanoseconds = np.round(self.times * 1e9).astype(np.int64).astype("timedelta64[ns]")
        times = [rr.TimeColumn("sim_time", duration=nanoseconds),
                 rr.TimeColumn("step", sequence=np.arange(len(self.times), dtype=np.int64))]  # fmt: skip
        quaternions = quaternion_from_matrix(self.poses[:, 3:].reshape(-1, 3, 3)).reshape(-1, 4)  # (x, y, z, w)
        rec.send_columns("world/vehicle", indexes=times,
                         columns=rr.Transform3D.columns(translation=path, quaternion=quaternions))


def vehicle_scene(compiled: Any, run: Any) -> VehicleScene | None:
    """The scene of a vehicle model, or None (not a vehicle, no rows, mass properties without a value)."""
    from ..schema.mass_properties import _evaluate, numeric_values

    section = vehicle_section(compiled)
    if section is None or len(run.times) == 0:
        return None
    values = numeric_values(dict(run.parameters), (getattr(compiled.model, "definitions", {}) or {},))
    mass = _evaluate(section.mass, values)
    inertia = [[_evaluate(e, values) for e in row] for row in section.inertia]
    centre = [_evaluate(e, values) for e in section.centre_of_mass]
    if mass is None or not mass > 0 or None in centre or any(None in row for row in inertia):
        return None
    inertia_c = np.array(inertia, dtype=np.float64)
    if section.inertia_about == "reference_point":  # I_C = I_B + m (r rᵀ − rᵀr 𝟙) (eq. 3.42)
        r = np.array(centre)
        inertia_c = inertia_c + mass * (np.outer(r, r) - (r @ r) * np.eye(3))
    if "q" not in section.dof:  # a vehicle that does not pitch leaves I_yy unused: drawn slender, I_yy = I_zz
        inertia_c[1, :] = inertia_c[:, 1] = 0.0
        inertia_c[1, 1] = inertia_c[2, 2]
    semi_axes, principal = inertia_ellipsoid(mass, inertia_c)
    return VehicleScene(vehicle_poses(compiled, run), np.asarray(run.times, dtype=np.float64), semi_axes,
                        np.array(centre), principal)  # fmt: skip
