"""The `vehicle:` section read and checked: states, DOF set, force blocks, and its mass at numbers.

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
also names (the ZYX angles of q, eq. 2.64), as they are logged. The mass properties and M_A are
constants (parameters and definitions of parameters only) and are checked at the default
parameters: m > 0, I_C physical (triangle inequality, 6-DOF), M_RB (3.79) on the DOF and the
symmetric part of M_RB + M_A positive definite. Pure Python: `mechc validate` stays light.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from ..errors import Diagnostic
from ..expr import Expression
from .expressions import ExpressionReader
from .mass_properties import _evaluate, _to_centre_of_mass, inertia_problem, numeric_values, parameter_defaults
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
# |cos θ| below this stops a 6-DOF Euler-angle vehicle (the value of the bodies' free joint).
EULER_SINGULARITY_COS = 1e-3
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

Matrix = tuple[tuple[Expression, ...], ...]


@dataclass(frozen=True)
class Actuator:
    """δ̇ = clip((clip(command, limits) − δ) / time_constant, ±rate_limit) (``vehicle_spec.ActuatorSpec``)."""

    name: str
    command: Expression
    time_constant: Expression
    limits: tuple[Expression, Expression] | None = None
    rate_limit: Expression | None = None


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


def _dof(raw: dict) -> tuple[str, ...] | None:
    dof = raw.get("dof", list(VELOCITIES))
    if not isinstance(dof, list) or not all(isinstance(d, str) for d in dof):
        return None
    ordered = tuple(d for d in VELOCITIES if d in dof)
    return ordered if ordered in DOF_SETS and len(ordered) == len(dof) else None


def vehicle_positions(raw: dict) -> tuple[str, ...] | None:
    """The names of η for the raw section, or None for an unsupported DOF set."""
    dof = _dof(raw)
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
    dof = _dof(raw) or VELOCITIES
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
    return positions + (_dof(raw) or ())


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


def read_vehicle(reader: ExpressionReader, names: dict[str, set[str]], visible: set[str],
                 initial: dict[str, float], definitions: dict[str, Expression]) -> VehicleSection | None:  # fmt: skip
    """Parse and check the `vehicle:` section; None when a part it needs is missing or refused."""
    source = reader.source
    raw = source.data["vehicle"]
    before = len(reader.diagnostics)
    dof = _dof(raw)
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
    actuators = []
    for name, spec in _mapping(raw, "actuators").items():
        spec = spec if isinstance(spec, dict) else {}
        a_loc = (*loc, "actuators", name)
        command = expression((*a_loc, "command"), spec.get("command"), visible)
        time_constant = expression((*a_loc, "time_constant"), spec.get("time_constant"), constant)
        limits = spec.get("limits")
        bounds = None
        if isinstance(limits, list):
            if len(limits) != 2:
                reader.diagnostics.append(Diagnostic(
                    f"`limits` takes two values [lowest, highest], got {len(limits)}", source.span((*a_loc, "limits")),
                    "write e.g. `limits: [-0.6, 0.6]`",
                ))  # fmt: skip
            else:
                bounds = tuple(expression((*a_loc, "limits", k), c, constant) for k, c in enumerate(limits))
                bounds = bounds if None not in bounds else None
        rate = expression((*a_loc, "rate_limit"), spec.get("rate_limit"), constant)
        if command is not None and time_constant is not None:
            actuators.append(Actuator(str(name), command, time_constant, bounds, rate))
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
    _refuse_impossible_mass(reader, section, definitions)
    _refuse_nonpositive(reader, section, definitions)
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


def _refuse_nonpositive(reader: ExpressionReader, section: VehicleSection, definitions) -> None:
    """An actuator's time constant and rate limit are > 0, its limits ordered, at the default parameters."""
    values = numeric_values(parameter_defaults(reader.source.data), (definitions,))
    for actuator in section.actuators:
        loc = ("vehicle", "actuators", actuator.name)
        for key, value in (("time_constant", actuator.time_constant), ("rate_limit", actuator.rate_limit)):
            number = _evaluate(value, values) if value is not None else None
            if number is not None and not number > 0:
                reader.diagnostics.append(Diagnostic(
                    f"the `{key}` of actuator `{actuator.name}` must be > 0, got {number:g}",
                    reader.source.span((*loc, key)), "a first-order lag needs T > 0 (a rate limit, a positive rate)",
                ))  # fmt: skip
        if actuator.limits is not None:
            low, high = (_evaluate(b, values) for b in actuator.limits)
            if low is not None and high is not None and not low < high:
                reader.diagnostics.append(Diagnostic(
                    f"the `limits` of actuator `{actuator.name}` must be [lowest, highest] with lowest < highest, "
                    f"got [{low:g}, {high:g}]", reader.source.span((*loc, "limits")), "swap them, or widen the range",
                ))  # fmt: skip


def _refuse_impossible_mass(reader: ExpressionReader, section: VehicleSection, definitions) -> None:
    """Validation: ``vehicle_mass_problems`` at the default parameters, each at its field."""
    values = numeric_values(parameter_defaults(reader.source.data), (definitions,))
    for loc, message, hint in vehicle_mass_problems(section, values):
        reader.diagnostics.append(Diagnostic(message, reader.source.span(loc), hint))


def vehicle_mass_problems(section: VehicleSection, values) -> list[tuple[tuple, str, str]]:
    """(loc, message, hint) when m ≤ 0, I_C is impossible (6-DOF), or M_RB or sym(M_RB + M_A) on the DOF is not
    positive definite with the parameter (and definition) ``values``; [] when they hold or cannot be evaluated."""
    number = lambda e: _evaluate(e, values)  # noqa: E731
    loc = ("vehicle",)
    m = number(section.mass)
    r = [number(c) for c in section.centre_of_mass]
    inertia = [[number(e) for e in row] for row in section.inertia]
    if m is None or None in r or any(None in row for row in inertia):
        return []  # depends on something without a value; reported elsewhere
    if not m > 0:
        return [((*loc, "mass"), f"the vehicle's mass must be > 0, got {m:g}", "give the mass in kg")]
    if any(abs(inertia[i][j] - inertia[j][i]) > 1e-12 * (1 + abs(inertia[i][j])) for i in range(3) for j in range(3)):
        return [((*loc, "inertia"), "the inertia matrix must be symmetric", "write I_xy in both (1, 2) and (2, 1), and so on")]
    if section.inertia_about == "reference_point":
        inertia_c, moved = _to_centre_of_mass(inertia, m, r)
        inertia_b = inertia
    else:
        inertia_c, moved = inertia, 0.0
        inertia_b = [[inertia[i][j] - m * (r[i] * r[j] - (sum(c * c for c in r) if i == j else 0.0))
                      for j in range(3)] for i in range(3)]  # fmt: skip
    if section.dof == VELOCITIES:
        problem = inertia_problem(inertia_c, moved)
        if problem is not None:
            return [((*loc, "inertia"), "the vehicle's inertia about its centre of mass " + problem[0], problem[1])]
    axes = [VELOCITIES.index(d) for d in section.dof]
    rigid = _rigid_body_mass(m, r, inertia_b)
    M = [[rigid[i][j] for j in axes] for i in axes]
    if not _positive_definite(M):
        return [((*loc, "inertia"),
                 f"M_RB (eq. 3.79) on the DOF {', '.join(section.dof)} is not positive definite",
                 "each moment about B of a DOF must exceed m times the squared offset of C from that axis: "
                 "check the inertia and `centre_of_mass`")]  # fmt: skip
    if section.added_mass is not None:
        added = [[number(e) for e in row] for row in section.added_mass]
        if any(None in row for row in added):
            return []
        total = [[M[i][j] + (added[i][j] + added[j][i]) / 2 for j in range(len(M))] for i in range(len(M))]
        if not _positive_definite(total):
            return [((*loc, "added_mass", "matrix"), "M_RB + M_A is not positive definite (its symmetric part)",
                     "M_A = -[X_udot ...] has positive diagonal entries for a body in a fluid: check the signs")]
    return []


def _rigid_body_mass(m: float, r: list[float], inertia_b: list[list[float]]) -> list[list[float]]:
    """M_RB (3.79) at numbers."""
    S = [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]]
    top = [[m if i == j else 0.0 for j in range(3)] + [-m * S[i][j] for j in range(3)] for i in range(3)]
    bottom = [[m * S[i][j] for j in range(3)] + list(inertia_b[i]) for i in range(3)]
    return top + bottom


def _positive_definite(A: list[list[float]]) -> bool:
    """Cholesky of a small symmetric matrix succeeds with pivots above round-off of its size."""
    n = len(A)
    scale = max((abs(x) for row in A for x in row), default=0.0)
    L = [[0.0] * n for _ in range(n)]
    for j in range(n):
        d = A[j][j] - sum(L[j][k] ** 2 for k in range(j))
        if not d > 1e-12 * scale:
            return False
        L[j][j] = math.sqrt(d)
        for i in range(j + 1, n):
            L[i][j] = (A[i][j] - sum(L[i][k] * L[j][k] for k in range(j))) / L[j][j]
    return True
