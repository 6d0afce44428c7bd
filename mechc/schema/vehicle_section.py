"""The `vehicle:` section read and checked: states, DOF set, force blocks, and its mass at numbers.

A vehicle's state is η (NED position and attitude) and ν (body-fixed velocities), named as in
the notes' Table 2.1 and Example 8 (``vehicle_states.py``); its actuators are first-order lags
(``vehicle_actuators.py``). The mass properties and M_A are
constants (parameters and definitions of parameters only) and are checked at the default
parameters (``vehicle_mass.py``): m > 0, I_C physical (triangle inequality, 6-DOF), M_RB (3.79)
on the DOF and the symmetric part of M_RB + M_A positive definite. Pure Python: `mechc validate`
stays light.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from ..errors import Diagnostic
from ..expr import Expression
from ..kinematics.gimbal_lock import EULER_SINGULARITY_COS as _GIMBAL_LOCK_COS
from .expressions import ExpressionReader
from .vehicle_actuators import Actuator, read_actuators, refuse_impossible_actuators
from .vehicle_mass import refuse_impossible_vehicle_mass
from .vehicle_states import AXES, AXIS_OF, DOF_SETS, VELOCITIES, initial_names, vehicle_dof, vehicle_positions

# The names this module defined before they moved, still importable from here (the documented entry point).
from .vehicle_mass import vehicle_mass_problems as vehicle_mass_problems
from .vehicle_states import (EULER as EULER, FLOW_NAMES as FLOW_NAMES, QUATERNION as QUATERNION,
                             STATE_MEANING as STATE_MEANING, actuator_names as actuator_names,
                             refuse_vehicle_name_collisions as refuse_vehicle_name_collisions,
                             vehicle_names as vehicle_names)  # fmt: skip

# |cos θ| below this stops a 6-DOF Euler-angle vehicle (the value of the bodies' free joint).
EULER_SINGULARITY_COS = float(_GIMBAL_LOCK_COS)

Matrix = tuple[tuple[Expression, ...], ...]


@dataclass(frozen=True)
class PointForce:
    """A body-frame force ``force`` at the body-fixed point ``position`` (both relative to B, body axes)."""

    name: str
    position: tuple[Expression, ...]
    force: tuple[Expression, ...]


@dataclass(frozen=True)
class VehicleSection:
    """The parsed `vehicle:` section (every expression parsed, every shape checked)."""

    dof: tuple[str, ...]
    attitude: str  # "quaternion" | "euler"
    positions: tuple[str, ...]  # the state names of η
    mass: Expression
    centre_of_mass: tuple[Expression, ...]
    inertia: Matrix  # about `inertia_about`
    inertia_about: str
    initial: dict[str, float] = field(default_factory=dict)  # by name (x, ..., phi, theta, psi, u, ...)
    added_mass: Matrix | None = None
    added_mass_coriolis: bool = True
    damping_linear: Matrix | None = None
    damping_quadratic: Matrix | None = None
    damping_matrix: Matrix | None = None
    gravity: Expression | None = None
    buoyancy: Expression | None = None
    centre_of_buoyancy: tuple[Expression, ...] | None = None
    metacentric_heights: tuple[Expression | None, Expression | None] | None = None  # (GM_T, GM_L)
    forces: dict[str, Expression] = field(default_factory=dict)
    point_forces: tuple[PointForce, ...] = ()
    actuators: tuple[Actuator, ...] = ()
    flow_density: Expression | None = None
    flow_velocity: tuple[Expression, ...] | None = None

    @property
    def velocities(self) -> tuple[str, ...]:
        return self.dof

    @property
    def state_names(self) -> tuple[str, ...]:
        return self.positions + self.dof


def _mapping(data: Any, key: str) -> dict:
    value = data.get(key) if isinstance(data, dict) else None
    return value if isinstance(value, dict) else {}


def read_vehicle(reader: ExpressionReader, names: dict[str, set[str]], visible: set[str],
                 initial: dict[str, float], definitions: dict[str, Expression]) -> VehicleSection | None:  # fmt: skip
    """Parse and check the `vehicle:` section; None when a part it needs is missing or refused."""
    source = reader.source
    raw = source.data["vehicle"]
    before = len(reader.diagnostics)
    dof = vehicle_dof(raw)
    if dof is None:
        given = raw.get("dof")
        reader.diagnostics.append(Diagnostic(
            f"unsupported DOF set {given!r}: mechc has the 6-DOF, 4-DOF (surge-sway-roll-yaw) and 3-DOF "
            "(horizontal) vehicles", source.span(("vehicle", "dof")),
            "write `dof: [u, v, w, p, q, r]`, `dof: [u, v, p, r]` or `dof: [u, v, r]` (each velocity once)",
        ))  # fmt: skip
        return None
    n = len(dof)
    attitude = raw.get("attitude", "quaternion") if dof == VELOCITIES else "euler"
    if dof != VELOCITIES and raw.get("attitude") == "quaternion":
        reader.diagnostics.append(Diagnostic(
            f"a {DOF_SETS[dof][0]} vehicle turns about fixed axes and has no quaternion attitude",
            source.span(("vehicle", "attitude")), "remove `attitude:`; its angles are states",
        ))  # fmt: skip
    constant = set(names["parameters"]) | _constant_definitions(definitions, names["parameters"])
    loc = ("vehicle",)

    def expression(key, value, allowed):
        if allowed is not constant:
            return reader.read(key, value, allowed)
        parsed = reader.read(key, value, visible)  # a state used here is refused by name, not as unknown
        if parsed is not None and reader.refuse_names(
            key, parsed, parsed.names - constant,
            "mass properties, added mass, linear and quadratic damping and restoring data are constants: "
            "`{name}` changes during the run",
            "use parameters (and definitions of parameters) here; write state-dependent terms in `forces:`",
        ):  # fmt: skip
            return None
        return parsed

    def vector(key, value, allowed):
        if not isinstance(value, list) or len(value) != 3:
            if isinstance(value, list):
                reader.diagnostics.append(Diagnostic(
                    f"expected 3 components [x, y, z], got {len(value)}", source.span(key),
                    "write a body-axes vector such as `[0, 0, 0]`",
                ))  # fmt: skip
            return None
        parts = tuple(expression((*key, k), c, allowed) for k, c in enumerate(value))
        return parts if all(p is not None for p in parts) else None

    def matrix(key, value, allowed, size=n, what="n x n over the DOF"):
        if value is None or not isinstance(value, list) or not all(isinstance(r, list) for r in value):
            return None
        if len(value) != size or any(len(r) != size for r in value):
            got = f"{len(value)} x {len(value[0]) if value else 0}"
            reader.diagnostics.append(Diagnostic(
                f"the matrix must be {size} x {size} ({what}: {', '.join(dof) if size == n else 'x, y, z'}); "
                f"got {got}", source.span(key), f"write {size} rows of {size} entries",
            ))  # fmt: skip
            return None
        rows = tuple(tuple(expression((*key, i, j), c, allowed) for j, c in enumerate(r)) for i, r in enumerate(value))
        return rows if all(e is not None for r in rows for e in r) else None

    mass = expression((*loc, "mass"), raw.get("mass"), constant)
    centre = vector((*loc, "centre_of_mass"), raw.get("centre_of_mass", [0.0, 0.0, 0.0]), constant)
    inertia_raw = raw.get("inertia")
    if isinstance(inertia_raw, list) and inertia_raw and not isinstance(inertia_raw[0], list):
        moments = vector((*loc, "inertia"), inertia_raw, constant)
        zero = expression((*loc, "inertia"), 0.0, constant)
        inertia = tuple(tuple(moments[i] if i == j else zero for j in range(3)) for i in range(3)) if moments else None
    else:
        inertia = matrix((*loc, "inertia"), inertia_raw, constant, 3, "the inertia is 3 x 3")
    added = _mapping(raw, "added_mass")
    added_mass = matrix((*loc, "added_mass", "matrix"), added.get("matrix"), constant)
    damping = _mapping(raw, "damping")
    d_loc = (*loc, "damping")
    damping_parts = [matrix((*d_loc, key), damping.get(key), constant if key != "matrix" else visible)
                     for key in ("linear", "quadratic", "matrix")]  # fmt: skip
    restoring = _mapping(raw, "restoring")
    r_loc = (*loc, "restoring")
    gravity = expression((*r_loc, "gravity"), restoring.get("gravity"), constant)
    buoyancy = expression((*r_loc, "buoyancy"), restoring.get("buoyancy"), constant)
    centre_b = vector((*r_loc, "centre_of_buoyancy"), restoring.get("centre_of_buoyancy", [0.0, 0.0, 0.0]), constant)
    gm_t = expression((*r_loc, "metacentric_height"), restoring.get("metacentric_height"), constant)
    gm_l = expression((*r_loc, "longitudinal_metacentric_height"), restoring.get("longitudinal_metacentric_height"),
                      constant)  # fmt: skip
    if restoring and (gm_t is not None or gm_l is not None):
        for key in ("buoyancy", "centre_of_buoyancy"):
            if key in restoring:
                reader.diagnostics.append(Diagnostic(
                    f"`{key}` and `metacentric_height` are two models of the restoring forces; give one",
                    source.key_span((*r_loc, key)),
                    "the metacentric form (small angles, W = B) needs only `gravity` and the heights",
                ))  # fmt: skip
        if restoring.get("gravity") is None:
            reader.diagnostics.append(Diagnostic(
                "the metacentric restoring moments -m g GM phi need `gravity`", source.key_span(r_loc),
                "add `gravity: g`",
            ))  # fmt: skip
    forces = {}
    for axis, value in _mapping(raw, "forces").items():
        if axis in AXIS_OF and AXIS_OF[axis] not in dof:
            reader.diagnostics.append(Diagnostic(
                f"force on the axis `{axis}` of the velocity `{AXIS_OF[axis]}`, which this {DOF_SETS[dof][0]} "
                "vehicle does not have", source.key_span((*loc, "forces", axis)),
                "its axes are " + ", ".join(f"`{a}`" for a in AXES if AXIS_OF[a] in dof)
                + "; remove the force or add the DOF",
            ))  # fmt: skip
            continue
        parsed = expression((*loc, "forces", axis), value, visible)
        if parsed is not None:
            forces[axis] = parsed
    points = []
    for name, spec in _mapping(raw, "point_forces").items():
        spec = spec if isinstance(spec, dict) else {}
        position = vector((*loc, "point_forces", name, "position"), spec.get("position"), constant)
        force = vector((*loc, "point_forces", name, "force"), spec.get("force"), visible)
        if position is not None and force is not None:
            points.append(PointForce(str(name), position, force))
    actuators = read_actuators(reader, _mapping(raw, "actuators"), expression, visible, constant)
    flow = _mapping(raw, "flow")
    density = expression((*loc, "flow", "density"), flow.get("density"), constant) if flow else None
    flow_velocity = vector((*loc, "flow", "velocity"), flow.get("velocity", [0.0, 0.0, 0.0]), constant) if flow else None
    allowed_initial = initial_names(raw)
    for name in _mapping(raw, "initial"):
        if name not in allowed_initial:
            reader.diagnostics.append(Diagnostic(
                f"`{name}` is not a state of this {DOF_SETS[dof][0]} vehicle", source.key_span((*loc, "initial", name)),
                "initial values are given for " + ", ".join(f"`{s}`" for s in allowed_initial),
            ))  # fmt: skip
    if mass is None or centre is None or inertia is None or len(reader.diagnostics) > before:
        return None
    section = VehicleSection(
        dof=dof, attitude=attitude, positions=vehicle_positions(raw), mass=mass, centre_of_mass=centre,
        inertia=inertia, inertia_about=raw.get("inertia_about", "reference_point"),
        initial={k: initial[k] for k in (*allowed_initial, *(a.name for a in actuators)) if k in initial},
        added_mass=added_mass,
        added_mass_coriolis=bool(added.get("coriolis", True)), damping_linear=damping_parts[0],
        damping_quadratic=damping_parts[1], damping_matrix=damping_parts[2], gravity=gravity, buoyancy=buoyancy,
        centre_of_buoyancy=centre_b, forces=forces,
        metacentric_heights=(gm_t, gm_l) if gm_t is not None or gm_l is not None else None, point_forces=tuple(points), actuators=tuple(actuators),
        flow_density=density, flow_velocity=flow_velocity,
    )  # fmt: skip
    refuse_impossible_vehicle_mass(reader, section, definitions)
    refuse_impossible_actuators(reader, section, definitions)
    _refuse_singular_start(reader, section)
    return section if len(reader.diagnostics) == before else None


def _constant_definitions(definitions: dict[str, Expression], parameters: set[str]) -> set[str]:
    """Definitions that depend on parameters (and constant definitions) only: allowed in mass properties."""
    constant: set[str] = set()
    for name, expression in definitions.items():  # dependency order
        if expression.names <= parameters | constant:
            constant.add(name)
    return constant


def _refuse_singular_start(reader: ExpressionReader, section: VehicleSection) -> None:
    """A 6-DOF Euler-angle vehicle starting within the singularity band would stop at once (2.87)."""
    if section.attitude != "euler" or section.dof != VELOCITIES:
        return
    theta = section.initial.get("theta", 0.0)
    if abs(math.cos(theta)) <= EULER_SINGULARITY_COS:
        reader.diagnostics.append(Diagnostic(
            f"the vehicle starts at the Euler-angle singularity: theta = {theta:g} rad, |cos theta| = "
            f"{abs(math.cos(theta)):.3g} <= {EULER_SINGULARITY_COS:g} (T(Θ) of eq. 2.87 is singular)",
            reader.source.span(("vehicle", "initial", "theta")),
            "use the default `attitude: quaternion`, or start away from theta = +-pi/2",
        ))  # fmt: skip
