"""The `joint:` of a body read and checked: its fields match its type.

A revolute or prismatic joint has an `axis` and a `coordinate`; fixed and spherical joints have
no coordinate; planar has three [x, y, theta], free six [x, y, z, phi, theta, psi] with
`attitude: euler_zyx`, or three [x, y, z] with a quaternion attitude. A quaternion attitude
(spherical, or free on three coordinates) has states of its own, started by `initial:`.
"""

from __future__ import annotations

import math

from .kinematic_expressions import KinematicReader
from .mechanism import JOINT_COORDINATES, JointDecl


def read_joint(r: KinematicReader, loc: tuple, spec) -> JointDecl | None:
    """The body's joint, or None (problem appended; a wrong type pydantic reports)."""
    if not isinstance(spec, dict) or spec.get("type") not in JOINT_COORDINATES:
        return None  # pydantic reports it
    kind = spec["type"]
    needed = JOINT_COORDINATES[kind]
    axis = None
    attitude = spec.get("attitude")
    if attitude is not None and kind != "free":
        r.problem(loc + ("attitude",), f"`attitude` belongs to a free joint, not to a {kind} joint",
                  "a spherical joint always turns by a quaternion; remove `attitude`")  # fmt: skip
        return None
    quaternion = kind == "spherical" or (kind == "free" and attitude != "euler_zyx" and not (
        attitude is None and isinstance(spec.get("coordinates"), list) and len(spec["coordinates"]) == 6))
    if spec.get("initial") is not None and not quaternion:
        r.problem(loc + ("initial",), "`initial` gives the start of a quaternion attitude; this joint's attitude is "
                  "given by its coordinates", "give the initial values of the coordinates under `coordinates:`")
        return None
    if quaternion:
        return _quaternion_joint(r, loc, spec, kind)
    if kind in ("revolute", "prismatic"):
        if spec.get("axis") is None or spec.get("coordinate") is None:
            missing = "axis" if spec.get("axis") is None else "coordinate"
            r.problem(loc, f"a {kind} joint needs `{missing}`",
                      f"e.g. `joint: {{type: {kind}, axis: [0, 0, 1], coordinate: q}}`")  # fmt: skip
            return None
        axis = r.axis(loc + ("axis",), spec["axis"])
        coordinate = r.expression(loc + ("coordinate",), spec["coordinate"])
        return None if axis is None or coordinate is None else JointDecl(kind, axis, (coordinate,))
    given = spec.get("coordinates")
    if needed == 0:
        return JointDecl(kind, None, ())
    if not isinstance(given, list) or len(given) != needed:
        got = f"got {len(given)}" if isinstance(given, list) else "got none"
        layout = "[x, y, z, phi, theta, psi]" if kind == "free" else "[x, y, theta]"
        r.problem(loc + ("coordinates",) if isinstance(given, list) else loc,
                  f"a {kind} joint needs {needed} coordinates {layout}, {got}",
                  f"write `coordinates: {layout.replace('[', '[').replace(']', ']')}` with your coordinate names")
        return None
    parts = tuple(r.expression(loc + ("coordinates", k), v) for k, v in enumerate(given))
    return None if any(p is None for p in parts) else JointDecl(kind, axis, parts)


def _initial_expression(r: KinematicReader, loc: tuple, value):
    """An initial value of a quaternion attitude: an expression of the parameters and `pi`, `e` only."""
    expression = r.reader.read(loc, value, r.signals | r.parameters)
    if expression is None or r.reader.refuse_names(
        loc, expression, set(expression.names) - r.parameters,
        "an initial attitude or angular velocity may use only parameters and the constants `pi` and `e`, not `{name}`",
        "initial values are numbers or expressions of the parameters (evaluated again for each run's `--set`)",
    ):  # fmt: skip
        return None
    return expression


def _quaternion_joint(r: KinematicReader, loc: tuple, spec: dict, kind: str) -> JointDecl | None:
    """A spherical joint, or a free joint on coordinates [x, y, z] with a quaternion attitude."""
    parts: tuple = ()
    if kind == "free":
        given = spec.get("coordinates")
        if not isinstance(given, list) or len(given) != 3:
            got = f"got {len(given)}" if isinstance(given, list) else "got none"
            r.problem(loc + ("coordinates",) if isinstance(given, list) else loc,
                      f"a free joint with a quaternion attitude needs 3 coordinates [x, y, z], {got}",
                      "write `coordinates: [x, y, z]`, or `attitude: euler_zyx` with `coordinates: [x, y, z, phi, "
                      "theta, psi]`")  # fmt: skip
            return None
        parts = tuple(r.expression(loc + ("coordinates", k), v) for k, v in enumerate(given))
        if any(p is None for p in parts):
            return None
    elif spec.get("coordinates") is not None or spec.get("coordinate") is not None or spec.get("axis") is not None:
        key = next(k for k in ("coordinates", "coordinate", "axis") if spec.get(k) is not None)
        r.problem(loc + (key,), f"a spherical joint has no `{key}`: it turns about its point by a quaternion",
                  "give its start under `initial: {zyx: [phi, theta, psi], angular_velocity: [wx, wy, wz]}`")
        return None
    initial = spec.get("initial") if isinstance(spec.get("initial"), dict) else {}
    iloc = loc + ("initial",)
    if initial.get("quaternion") is not None and initial.get("zyx") is not None:
        r.problem(iloc, "give the initial attitude as `quaternion` or as `zyx`, not both",
                  "e.g. `initial: {zyx: [0, 0.3, 0]}`")  # fmt: skip
        return None
    values = []
    for key, size in (("quaternion", 4), ("zyx", 3), ("angular_velocity", 3)):
        value = initial.get(key)
        if value is None:
            continue
        if not isinstance(value, list) or len(value) != size:
            r.problem(iloc + (key,), f"`{key}` needs {size} components, got "
                      f"{len(value) if isinstance(value, list) else 'none'}", f"write a list of {size} numbers")
            return None
        read = tuple(float(c) if isinstance(c, (int, float)) else _initial_expression(r, iloc + (key, k), c)
                     for k, c in enumerate(value))  # fmt: skip
        if any(c is None for c in read):
            return None
        values.append((key, read))
    quaternion = dict(values).get("quaternion")
    if quaternion is not None and all(isinstance(c, float) for c in quaternion) and math.hypot(*quaternion) == 0:
        r.problem(iloc + ("quaternion",), "the initial quaternion is zero and gives no attitude",
                  "e.g. `quaternion: [1, 0, 0, 0]` for the joint frame's own attitude")  # fmt: skip
        return None
    return JointDecl(kind, None, parts, "quaternion", tuple(values))
