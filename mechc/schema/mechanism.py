"""Cross-reference pass of the rigid-body sections: a validated :class:`Mechanism`.

Checks, each with a located message: parents that exist and form a tree rooted at
`world`; joint fields that match the joint type; vectors of three and matrices of
3x3; kinematic expressions without rates (T must be quadratic in the rates);
shape dimensions of parameters only (they are drawn); points and loads on known
bodies; point outputs that do not clash with declared names. Whether the mass properties
are physically possible is checked at numbers by ``mass_properties.py``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from ..errors import Diagnostic
from ..expr import Expression, evaluate
from .dependencies import find_cycles
from .expressions import ExpressionReader, is_expression_value
from .initial_values import default_parameter_values, evaluated
from .names import did_you_mean, name_problem

WORLD = "world"
JOINT_COORDINATES = {"revolute": 1, "prismatic": 1, "fixed": 0, "free": 6, "planar": 3, "spherical": 0}
QUATERNION_SUFFIXES = ("qw", "qx", "qy", "qz")
ANGULAR_VELOCITY_SUFFIXES = ("wx", "wy", "wz")
POINT_SUFFIXES = ("x", "y", "z", "vx", "vy", "vz")
ACCELERATION_SUFFIXES = ("ax", "ay", "az")
_SHAPE_FIELDS = {"box": ("size",), "cylinder": ("radius", "length"), "sphere": ("radius",), "rod": ("length",),
                 "point": ()}  # fmt: skip


Axis = tuple[Any, Any, Any]
"""Three components, each a float or an ``Expression`` of the parameters."""


def has_spherical_joint(data) -> bool:
    """Whether the file has a body on a spherical joint: its states are its own, so no coordinate is needed."""
    bodies = data.get("bodies") if isinstance(data, dict) else None
    return isinstance(bodies, dict) and any(
        isinstance(b, dict) and isinstance(b.get("joint"), dict) and b["joint"].get("type") == "spherical"
        for b in bodies.values())  # fmt: skip


@dataclass(frozen=True)
class JointDecl:
    """``attitude`` is "quaternion" for a spherical joint and a quaternion free joint (states of their own,
    initial values in ``initial``: "quaternion" or "zyx" -> 4 or 3, "angular_velocity" -> 3 floats or
    Expressions of the parameters), "euler_zyx" for a free joint on six coordinates, None otherwise."""

    kind: str
    axis: Axis | None
    coordinates: tuple[Expression, ...]
    attitude: str | None = None
    initial: tuple = ()  # ((key, values), ...)

    def state_names(self, body: str) -> tuple[str, ...]:
        """The states of a quaternion attitude: ``<body>_qw..qz`` then ``<body>_wx..wz`` (empty otherwise)."""
        if self.attitude != "quaternion":
            return ()
        return tuple(f"{body}_{s}" for s in QUATERNION_SUFFIXES + ANGULAR_VELOCITY_SUFFIXES)


@dataclass(frozen=True)
class ShapeDecl:
    kind: str
    dimensions: dict  # size -> tuple[Expression], radius/length -> Expression, axis -> str


@dataclass(frozen=True)
class BodyDecl:
    """One body as written; ``inertia`` is (about, 3x3 Expressions), "shape", or None (a point mass)."""

    name: str
    parent: str | None
    joint: JointDecl
    offset: tuple | None
    orientation_axis: Axis | None
    orientation_angle: Expression | None
    orientation_zyx: tuple | None
    mass: Expression
    centre_of_mass: tuple | None
    inertia: Any
    shape: ShapeDecl | None


@dataclass(frozen=True)
class PointDecl:
    name: str
    body: str
    position: tuple | None
    frame: str | None
    acceleration: bool

    @property
    def output_names(self) -> tuple[str, ...]:
        suffixes = POINT_SUFFIXES + (ACCELERATION_SUFFIXES if self.acceleration else ())
        return tuple(f"{self.name}_{s}" for s in suffixes)


@dataclass(frozen=True)
class LoadDecl:
    name: str
    body: str
    point: tuple | None
    force: tuple | None
    torque: tuple | None
    frame: str


@dataclass(frozen=True)
class Mechanism:
    """The validated ``bodies``, ``gravity``, ``points`` and ``loads`` (parents before children)."""

    bodies: tuple[BodyDecl, ...]
    gravity: tuple | None
    points: tuple[PointDecl, ...] = field(default_factory=tuple)
    loads: tuple[LoadDecl, ...] = field(default_factory=tuple)


class _Reader:
    def __init__(self, reader: ExpressionReader, signals: set[str], rate_carriers: set[str], parameters: set[str]):
        self.reader, self.signals, self.rates, self.parameters = reader, signals, rate_carriers, parameters
        self.diagnostics = reader.diagnostics
        self.source = reader.source
        self.defaults = default_parameter_values(reader.source.data)

    def problem(self, loc: tuple, message: str, hint: str | None = None, *, key: bool = False) -> None:
        span = self.source.key_span(loc) if key else self.source.span(self.source.deepest(loc))
        self.diagnostics.append(Diagnostic(message, span, hint))

    def expression(self, loc: tuple, value, *, kinematic: bool = True, constant: bool = False):
        visible = self.parameters if constant else self.signals
        expression = self.reader.read(loc, value, visible)
        if expression is None:
            return None
        if kinematic and not constant:
            what = "/".join(str(part) for part in loc[2:]) or loc[-1]
            refused = self.reader.refuse_names(
                loc, expression, self.rates, f"`{what}` of `{loc[1]}` depends on the rate `{{name}}`",
                "positions, joint coordinates and mass properties depend on `t` and the coordinates only; "
                "rates belong in `loads` or `forces`",
            )  # fmt: skip
            if refused:
                return None
        return expression

    def vector(self, loc: tuple, value, *, kinematic: bool = True, constant: bool = False):
        if value is None:
            return None
        if not isinstance(value, list):
            return None  # pydantic reports it
        if len(value) != 3:
            self.problem(loc, f"`{loc[-1]}` needs 3 components [x, y, z], got {len(value)}",
                         "write a list of three expressions, e.g. `[0, 0, l]`")  # fmt: skip
            return None
        parts = tuple(self.expression(loc + (k,), v, kinematic=kinematic, constant=constant) for k, v in enumerate(value))
        return None if any(p is None for p in parts) else parts

    def axis(self, loc: tuple, value) -> Axis | None:
        """Three numbers or constant expressions of the parameters; not zero at the default parameters.

        Numbers stay floats (an exact axis for derivation); expressions stay symbolic, so
        ``--set`` of a parameter they use turns the axis without recompiling.
        """
        if not isinstance(value, list) or not all(is_expression_value(c) for c in value):
            return None  # pydantic reports the type
        if len(value) != 3:
            self.problem(loc, f"`axis` needs 3 components [x, y, z], got {len(value)}", "e.g. `axis: [0, 0, 1]`")
            return None
        components: list = []
        for k, c in enumerate(value):
            if isinstance(c, (int, float)):
                components.append(float(c))
                continue
            expression = self.reader.read(loc + (k,), c, self.signals | self.parameters)
            if expression is None or self.reader.refuse_names(
                loc + (k,), expression, set(expression.names) - self.parameters,
                "`axis` may use only parameters and the constants `pi` and `e`, not `{name}`",
                "a joint axis is fixed in its frame: the motion belongs in the joint coordinate",
            ):  # fmt: skip
                return None
            components.append(expression)
        numbers = []
        for k, c in enumerate(components):
            if isinstance(c, float):
                numbers.append(c)
                continue
            if not set(c.names) <= self.defaults.keys():
                return None  # a parameter without a valid default: pydantic reports it
            try:
                numbers.append(evaluated(c, self.defaults))
            except ValueError as error:
                self.problem(loc + (k,), f"component {k + 1} of `axis`, `{c.text}`, is not a finite number at the "
                             f"default parameters: {error}", "give a finite direction, e.g. `axis: [0, 0, 1]`")  # fmt: skip
                return None
        if math.hypot(*numbers) == 0:
            at = " at the default parameters" if len(numbers) != sum(isinstance(c, float) for c in components) else ""
            self.problem(loc, f"`axis` is the zero vector{at}", "give a direction, e.g. `axis: [0, 0, 1]`")
            return None
        return tuple(components)  # type: ignore[return-value]


def read_mechanism(reader: ExpressionReader, names: dict[str, set[str]], signals: set[str],
                   rate_carriers: set[str]) -> Mechanism | None:  # fmt: skip
    """The validated mechanism of the file, or None when it has no `bodies` (problems appended)."""
    data = reader.source.data
    bodies_data = data.get("bodies")
    if not isinstance(bodies_data, dict) or not bodies_data:
        return None  # a model without bodies needs another energy source: schema.dynamics checks it
    r = _Reader(reader, signals, rate_carriers, names["parameters"])
    declared = set(names["parameters"]) | names["coordinates"] | names["definitions"] | names["inputs"] | names["outputs"]
    bodies = [_body(r, name, spec, bodies_data, declared) for name, spec in bodies_data.items() if isinstance(spec, dict)]
    _refuse_cycles(r, bodies_data)
    gravity = r.vector(("gravity",), data.get("gravity"))
    points = [_point(r, name, spec, bodies_data, declared) for name, spec in _mapping(data, "points").items()
              if isinstance(spec, dict)]  # fmt: skip
    loads = [_load(r, name, spec, bodies_data) for name, spec in _mapping(data, "loads").items() if isinstance(spec, dict)]
    if any(x is None for x in bodies + points + loads):
        return None
    return Mechanism(tuple(_parents_first(bodies)), gravity, tuple(points), tuple(loads))


def _mapping(data: dict, key: str) -> dict:
    value = data.get(key)
    return value if isinstance(value, dict) else {}


def _known_body(r: _Reader, loc: tuple, name, bodies: dict, *, allow_world: bool) -> bool:
    if not isinstance(name, str) or name in bodies or (allow_world and name == WORLD):
        return True
    hint = did_you_mean(name, list(bodies) + ([WORLD] if allow_world else []))
    if hint is None:
        hint = "the bodies are " + ", ".join(f"`{b}`" for b in bodies) + (" and `world`" if allow_world else "")
    r.problem(loc, f"unknown body `{name}`", hint)
    return False


def _body(r: _Reader, name: str, spec: dict, bodies: dict, declared: set[str]) -> BodyDecl | None:
    loc = ("bodies", name)
    problem = name_problem(name) if name != WORLD else ("`world` is the fixed frame and cannot be a body", "rename the body")
    if problem is not None:
        r.problem(loc, problem[0], problem[1], key=True)
    parent = spec.get("parent", WORLD)
    ok = _known_body(r, loc + ("parent",), parent, bodies, allow_world=True) and problem is None
    joint = _joint(r, loc + ("joint",), spec.get("joint"))
    if joint is not None and joint.attitude == "quaternion":
        clashes = sorted((set(joint.state_names(name)) | {name + "_quaternion_norm"}) & declared)
        if clashes:
            r.problem(loc + ("joint",), f"the attitude of `{name}` has the state `{clashes[0]}`, which is already "
                      "declared", f"rename the body or the declared `{clashes[0]}`")  # fmt: skip
            ok = False
        for section in ("constraints", "formulation", "controller"):
            if r.source.data.get(section) is not None:
                r.problem(loc + ("joint",), f"a quaternion attitude does not combine with `{section}` yet",
                          "use a free joint with `attitude: euler_zyx` and six coordinates, or revolute joints")
                ok = False
    offset = r.vector(loc + ("offset",), spec.get("offset"))
    orientation = spec.get("orientation") if isinstance(spec.get("orientation"), dict) else {}
    o_axis = r.axis(loc + ("orientation", "axis"), orientation.get("axis")) if "axis" in orientation else None
    o_angle = r.expression(loc + ("orientation", "angle"), orientation.get("angle")) if "angle" in orientation else None
    o_zyx = r.vector(loc + ("orientation", "zyx"), orientation.get("zyx"))
    if ("axis" in orientation) != ("angle" in orientation):
        r.problem(loc + ("orientation",), "an axis-angle orientation needs both `axis` and `angle`",
                  "e.g. `orientation: {axis: [0, 0, 1], angle: pi/2}`, or `orientation: {zyx: [phi, theta, psi]}`")
        ok = False
    mass = r.expression(loc + ("mass",), spec.get("mass"))
    centre = r.vector(loc + ("centre_of_mass",), spec.get("centre_of_mass"))
    shape = _shape(r, loc + ("shape",), spec.get("shape"))
    inertia = _inertia(r, loc, spec.get("inertia"), spec.get("shape"))
    if not ok or joint is None or mass is None or inertia is False or shape is False:
        return None
    return BodyDecl(name, None if parent == WORLD else parent, joint, offset, o_axis, o_angle, o_zyx, mass, centre,
                    inertia, shape)  # fmt: skip


def _joint(r: _Reader, loc: tuple, spec) -> JointDecl | None:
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


def _initial_expression(r: _Reader, loc: tuple, value):
    """An initial value of a quaternion attitude: an expression of the parameters and `pi`, `e` only."""
    expression = r.reader.read(loc, value, r.signals | r.parameters)
    if expression is None or r.reader.refuse_names(
        loc, expression, set(expression.names) - r.parameters,
        "an initial attitude or angular velocity may use only parameters and the constants `pi` and `e`, not `{name}`",
        "initial values are numbers or expressions of the parameters (evaluated again for each run's `--set`)",
    ):  # fmt: skip
        return None
    return expression


def _quaternion_joint(r: _Reader, loc: tuple, spec: dict, kind: str) -> JointDecl | None:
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


def _shape(r: _Reader, loc: tuple, spec):
    if spec is None:
        return None
    if not isinstance(spec, dict) or spec.get("type") not in _SHAPE_FIELDS:
        return False
    kind = spec["type"]
    dimensions: dict = {"axis": spec.get("axis") or ("z" if kind == "cylinder" else "x")}
    for key in _SHAPE_FIELDS[kind]:
        if spec.get(key) is None:
            r.problem(loc, f"a {kind} shape needs `{key}`", f"e.g. `shape: {{type: {kind}, {key}: ...}}`")
            return False
        value = r.vector(loc + (key,), spec[key], constant=True) if key == "size" else \
            r.expression(loc + (key,), spec[key], constant=True)  # fmt: skip
        if value is None:
            return False
        dimensions[key] = value
    return ShapeDecl(kind, dimensions)


def _inertia(r: _Reader, loc: tuple, spec, shape):
    if spec is None:
        return None
    if spec == "shape":
        if not isinstance(shape, dict):
            r.problem(loc + ("inertia",), "`inertia: shape` needs a `shape` to compute the inertia from",
                      "add e.g. `shape: {type: rod, length: l}`, or give `inertia: {about: ..., moments: [...]}`")
            return False
        return "shape"
    if not isinstance(spec, dict) or spec.get("about") not in ("centre_of_mass", "origin"):
        return False
    iloc = loc + ("inertia",)
    if (spec.get("matrix") is None) == (spec.get("moments") is None):
        r.problem(iloc, "give the inertia as `matrix` or as `moments` (and `products`), not both or neither",
                  "e.g. `inertia: {about: centre_of_mass, moments: [Ixx, Iyy, Izz]}`")
        return False
    if spec.get("matrix") is not None:
        rows = spec["matrix"]
        if not isinstance(rows, list) or len(rows) != 3:
            r.problem(iloc + ("matrix",), "the inertia `matrix` needs 3 rows of 3", "write `[[Ixx, -Ixy, -Ixz], ...]`")
            return False
        matrix = tuple(r.vector(iloc + ("matrix", k), row) for k, row in enumerate(rows))
        if any(row is None for row in matrix):
            return False
        for i in range(3):
            for j in range(i):
                if not _same_entry(matrix[i][j], matrix[j][i]):
                    r.problem(iloc + ("matrix", i, j), f"the inertia matrix is not symmetric: entry ({i + 1}, {j + 1}) "
                              f"is `{matrix[i][j].text}` but ({j + 1}, {i + 1}) is `{matrix[j][i].text}`",
                              "an inertia matrix is symmetric (eq. 3.36): write the same expression in both")
                    return False
        return (spec["about"], matrix, None)
    moments = r.vector(iloc + ("moments",), spec["moments"])
    products = r.vector(iloc + ("products",), spec.get("products"))
    if moments is None or (spec.get("products") is not None and products is None):
        return False
    return (spec["about"], moments, products)


def _same_entry(a: Expression, b: Expression) -> bool:
    """Symmetric entries: the same expression, or constants of the same value (`0.5` and `1/2`)."""
    if a.root == b.root or a.text.strip() == b.text.strip():
        return True
    if a.names or b.names:
        return False
    try:
        x, y = float(evaluate(a, {})), float(evaluate(b, {}))
    except (ArithmeticError, ValueError):
        return False
    return math.isclose(x, y, rel_tol=1e-12, abs_tol=0.0)


def _refuse_cycles(r: _Reader, bodies: dict) -> None:
    parents = {name: {spec.get("parent")} & set(bodies) for name, spec in bodies.items() if isinstance(spec, dict)}
    for cycle in find_cycles(parents):
        r.problem(("bodies", cycle[0], "parent"), "bodies form a loop of parents: " + " -> ".join(cycle),
                  "bodies form a tree: follow the parents of every body to `world` (closed loops need constraints)")


def _parents_first(bodies: list[BodyDecl]) -> list[BodyDecl]:
    ordered, placed, pending = [], set(), list(bodies)
    while pending:
        ready = [b for b in pending if b.parent is None or b.parent in placed]
        if not ready:
            return ordered + pending  # a loop, already reported
        for body in ready:
            ordered.append(body)
            placed.add(body.name)
            pending.remove(body)
    return ordered


def _point(r: _Reader, name: str, spec: dict, bodies: dict, declared: set[str]) -> PointDecl | None:
    loc = ("points", name)
    problem = name_problem(name)
    if problem is not None:
        r.problem(loc, problem[0], problem[1], key=True)
        return None
    ok = _known_body(r, loc + ("body",), spec.get("body"), bodies, allow_world=False)
    frame = spec.get("frame", WORLD)
    ok = _known_body(r, loc + ("frame",), frame, bodies, allow_world=True) and ok
    position = r.vector(loc + ("position",), spec.get("position"))
    point = PointDecl(name, spec.get("body"), position, None if frame == WORLD else frame, bool(spec.get("acceleration")))
    clashes = sorted(set(point.output_names) & declared)
    if clashes:
        r.problem(loc, f"point `{name}` logs `{clashes[0]}`, which is already declared",
                  f"rename the point or the declared `{clashes[0]}`", key=True)
        ok = False
    if spec.get("position") is not None and position is None:
        ok = False
    return point if ok else None


def _load(r: _Reader, name: str, spec: dict, bodies: dict) -> LoadDecl | None:
    loc = ("loads", name)
    ok = _known_body(r, loc + ("body",), spec.get("body"), bodies, allow_world=False)
    point = r.vector(loc + ("point",), spec.get("point"))
    force = r.vector(loc + ("force",), spec.get("force"), kinematic=False)
    torque = r.vector(loc + ("torque",), spec.get("torque"), kinematic=False)
    if spec.get("force") is None and spec.get("torque") is None:
        r.problem(loc, f"load `{name}` has neither `force` nor `torque`", "add `force: [Fx, Fy, Fz]` or `torque: [...]`",
                  key=True)  # fmt: skip
        ok = False
    bad = any(spec.get(k) is not None and v is None for k, v in (("point", point), ("force", force), ("torque", torque)))
    return LoadDecl(name, spec.get("body"), point, force, torque, spec.get("frame", "world")) if ok and not bad else None
