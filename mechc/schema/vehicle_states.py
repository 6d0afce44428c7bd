"""The states of a `vehicle:` section: η and ν by DOF set, and every name a vehicle adds.

A vehicle's state is η (NED position and attitude) and ν (body-fixed velocities), named as in
the notes' Table 2.1 and Example 8:

=========================  ===========================================  ====================
DOF (velocities)           η                                            name
=========================  ===========================================  ====================
u, v, w, p, q, r           x, y, z and qw, qx, qy, qz (or phi, theta,   6-DOF
                           psi with ``attitude: euler``)
u, v, p, r                 x, y, phi, psi (w = q = 0, z = θ = 0)        4-DOF (Example 8)
u, v, r                    x, y, psi                                    3-DOF horizontal
=========================  ===========================================  ====================

Every state is a name in expressions; with a quaternion attitude, `phi`, `theta` and `psi` are
also names (the ZYX angles of q, eq. 2.64), as they are logged. So are the flow quantities of a
`flow:` and the actuator states; none of them may also be declared in a named section.
"""

from __future__ import annotations

from typing import Any

from ..errors import Diagnostic
from .expressions import ExpressionReader
from .names import KIND, NAMED_SECTIONS, article, name_problem

VELOCITIES = ("u", "v", "w", "p", "q", "r")
AXES = ("X", "Y", "Z", "K", "M", "N")
AXIS_OF = dict(zip(AXES, VELOCITIES))
EULER = ("phi", "theta", "psi")
QUATERNION = ("qw", "qx", "qy", "qz")
DOF_SETS: dict[tuple[str, ...], tuple[str, tuple[str, ...]]] = {
    VELOCITIES: ("6-DOF", ("x", "y", "z")),
    ("u", "v", "p", "r"): ("4-DOF surge-sway-roll-yaw", ("x", "y", "phi", "psi")),
    ("u", "v", "r"): ("3-DOF horizontal", ("x", "y", "psi")),
}
STATE_MEANING = {
    "x": "the north position", "y": "the east position", "z": "the down position", "phi": "the roll angle",
    "theta": "the pitch angle", "psi": "the yaw angle", "u": "the surge speed", "v": "the sway speed",
    "w": "the heave speed", "p": "the roll rate", "q": "the pitch rate", "r": "the yaw rate",
    "qw": "a quaternion component", "qx": "a quaternion component", "qy": "a quaternion component",
    "qz": "a quaternion component",
}  # fmt: skip

FLOW_NAMES = {
    "u_r": "the surge speed relative to the flow", "v_r": "the sway speed relative to the flow",
    "w_r": "the heave speed relative to the flow", "V_T": "the speed relative to the flow",
    "alpha": "the angle of attack", "beta": "the sideslip angle", "qbar": "the dynamic pressure",
}  # fmt: skip


def _mapping(data: Any, key: str) -> dict:
    value = data.get(key) if isinstance(data, dict) else None
    return value if isinstance(value, dict) else {}


def vehicle_dof(raw: dict) -> tuple[str, ...] | None:
    """The DOF (velocities) of the raw section in the order of ``VELOCITIES``, or None for an unsupported set."""
    dof = raw.get("dof", list(VELOCITIES))
    if not isinstance(dof, list) or not all(isinstance(d, str) for d in dof):
        return None
    ordered = tuple(d for d in VELOCITIES if d in dof)
    return ordered if ordered in DOF_SETS and len(ordered) == len(dof) else None


def vehicle_positions(raw: dict) -> tuple[str, ...] | None:
    """The names of η for the raw section, or None for an unsupported DOF set."""
    dof = vehicle_dof(raw)
    if dof is None:
        return None
    positions = DOF_SETS[dof][1]
    if dof == VELOCITIES:
        positions += QUATERNION if raw.get("attitude", "quaternion") == "quaternion" else EULER
    return positions


def vehicle_names(data: dict) -> dict[str, str]:
    """Every name a vehicle adds to the expressions: state (and derived angle) -> what it is; {} without one."""
    raw = data.get("vehicle")
    if not isinstance(raw, dict):
        return {}
    positions = vehicle_positions(raw) or DOF_SETS[VELOCITIES][1] + EULER
    dof = vehicle_dof(raw) or VELOCITIES
    names = {n: STATE_MEANING[n] for n in positions + dof}
    if QUATERNION[0] in positions:
        names.update({n: STATE_MEANING[n] + " (of the quaternion)" for n in EULER})
    if isinstance(raw.get("flow"), dict):
        names.update(FLOW_NAMES)
    names.update({str(a): "an actuator state" for a in _mapping(raw, "actuators") if str(a) not in names})
    return names


def actuator_names(data: dict) -> list[str]:
    """The names of the vehicle's actuators (their states), in file order."""
    return [str(a) for a in _mapping(_mapping(data, "vehicle"), "actuators")]


def initial_names(raw: dict) -> tuple[str, ...]:
    """The names the `initial:` mapping takes: η with Euler angles for a quaternion, then ν."""
    positions = vehicle_positions(raw) or ()
    if QUATERNION[0] in positions:
        positions = positions[:3] + EULER
    return positions + (vehicle_dof(raw) or ())


def refuse_vehicle_name_collisions(reader: ExpressionReader, names: dict[str, set[str]]) -> None:
    """A state of the vehicle cannot also be declared in a named section."""
    states = vehicle_names(reader.source.data)
    fixed = {k: v for k, v in states.items() if v != "an actuator state"}
    for name in actuator_names(reader.source.data):
        problem = name_problem(name)
        if problem is None and name in fixed:
            problem = (f"actuator `{name}` takes the name of {fixed[name]}", f"rename it, e.g. `{name}_actuator`")
        if problem is not None:
            reader.diagnostics.append(Diagnostic(problem[0], reader.source.key_span(("vehicle", "actuators", name)),
                                                 problem[1]))  # fmt: skip
    for section in NAMED_SECTIONS:
        for name in sorted(names[section] & states.keys()):
            reader.diagnostics.append(Diagnostic(
                f"`{name}` is {states[name]} of the vehicle and cannot be declared as {article(KIND[section])}",
                reader.source.key_span((section, name)),
                f"rename the {KIND[section]}, e.g. `{name}_{KIND[section]}`",
            ))  # fmt: skip
