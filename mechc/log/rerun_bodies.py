"""The 3D view of a mechanism in a rerun recording: body poses, shapes and named points.

Each body is the entity ``world/<body>`` whose ``Transform3D`` (translation + quaternion)
is its world pose at every stored row, sent with ``send_columns``; its shape is logged
once, static, in the body frame (``world/<body>/shape``), centred at the centre of mass.
Named points are drawn at ``world/points/<point>`` with their whole path as a line strip.
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

from ..expr import evaluate
from ..kinematics.rotation import quaternion_from_matrix
from ..schema.dynamics import mechanism_of


def body_logger(compiled, run) -> Callable[[Any], None] | None:
    """An ``extra_logger(rec)`` for ``write_rrd`` when the model has bodies, else None."""
    names = tuple(getattr(compiled.module, "BODY_NAMES", ()))
    model = getattr(compiled, "model", None)
    mechanism = mechanism_of(model.dynamics) if model is not None else None
    if not names or mechanism is None:
        return None

    def log(rec) -> None:
        import rerun as rr

        values = dict(run.parameters)
        p = np.array([values[name] for name in compiled.parameter_names], dtype=np.float64)
        poses = np.empty((len(run.times), len(names), 12))
        compiled.module.body_poses(run.times, run.states, p, poses)
        nanoseconds = np.round(run.times * 1e9).astype(np.int64).astype("timedelta64[ns]")
        times = [rr.TimeColumn("sim_time", duration=nanoseconds),
                 rr.TimeColumn("step", sequence=np.arange(len(run.times), dtype=np.int64))]  # fmt: skip
        rec.log("world", _view_coordinates(rr, mechanism, values), static=True)
        for b, name in enumerate(names):
            rotation = poses[:, b, 3:].reshape(-1, 3, 3)
            rec.send_columns(f"world/{name}", indexes=times, columns=rr.Transform3D.columns(
                translation=poses[:, b, :3], quaternion=quaternion_from_matrix(rotation)))  # fmt: skip
        for body in mechanism.bodies:
            shape = _shape(rr, body, values)
            if shape is not None:
                rec.log(f"world/{body.name}/shape", shape, static=True)
        for point in mechanism.points:
            if point.frame is not None:
                continue
            path = np.stack([run.column(f"{point.name}_{c}") for c in "xyz"], axis=1)
            rec.log(f"world/paths/{point.name}", rr.LineStrips3D([path], radii=0.003), static=True)
            rec.send_columns(f"world/points/{point.name}", indexes=times,
                             columns=rr.Points3D.columns(positions=path))  # fmt: skip

    return log


def _value(expression, values, default=0.0) -> float:
    try:
        return float(evaluate(expression, values))
    except (KeyError, ValueError, ArithmeticError, TypeError):
        return default


def _view_coordinates(rr, mechanism, values):
    """Up is against gravity: −y gravity gives a y-up view, otherwise z up."""
    if mechanism.gravity is not None:
        g = [_value(e, values) for e in mechanism.gravity]
        if abs(g[1]) > abs(g[2]) and abs(g[1]) >= abs(g[0]):
            return rr.ViewCoordinates.RIGHT_HAND_Y_UP
    return rr.ViewCoordinates.RIGHT_HAND_Z_UP


def _shape(rr, body, values):
    if body.shape is None:
        return None
    centre = [_value(e, values) for e in body.centre_of_mass] if body.centre_of_mass else [0.0, 0.0, 0.0]
    dims, kind = body.shape.dimensions, body.shape.kind
    if kind == "box":
        return rr.Boxes3D(half_sizes=[[_value(e, values) / 2 for e in dims["size"]]], centers=[centre], fill_mode="solid")
    if kind == "sphere":
        r = _value(dims["radius"], values)
        return rr.Ellipsoids3D(half_sizes=[[r, r, r]], centers=[centre], fill_mode="solid")
    if kind in ("cylinder", "rod"):
        length = _value(dims["length"], values)
        radius = _value(dims["radius"], values) if kind == "cylinder" else 0.02 * max(length, 1e-3)
        turn = {"x": rr.RotationAxisAngle(axis=[0, 1, 0], degrees=90), "y": rr.RotationAxisAngle(axis=[1, 0, 0], degrees=-90),
                "z": rr.RotationAxisAngle(axis=[0, 0, 1], degrees=0)}[dims.get("axis", "z")]  # fmt: skip
        return rr.Cylinders3D(lengths=[length], radii=[radius], centers=[centre], rotation_axis_angles=[turn])
    return rr.Points3D([centre], radii=0.03)
