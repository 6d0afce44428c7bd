"""Cross-reference pass of the rigid-body sections: a validated :class:`Mechanism`.

Checks, each with a located message: parents that exist and form a tree rooted at
`world`; joint fields that match the joint type; vectors of three and matrices of
3x3; kinematic expressions without rates (T must be quadratic in the rates);
shape dimensions of parameters only (they are drawn); points and loads on known
bodies; point outputs that do not clash with declared names. Whether the mass properties
are physically possible is checked at numbers by ``mass_properties.py``.

The joints are read by ``joints.py``, shapes and inertia by ``body_inertia.py``, and every
expression under the kinematic rule by ``kinematic_expressions.py``; the result is the
:class:`Mechanism` of ``mechanism.py``.
"""

from __future__ import annotations

from .body_inertia import read_inertia, read_shape
from .dependencies import find_cycles
from .expressions import ExpressionReader
from .joints import read_joint
from .kinematic_expressions import KinematicReader
from .mechanism import WORLD, BodyDecl, LoadDecl, Mechanism, PointDecl
from .names import did_you_mean, name_problem


def read_mechanism(reader: ExpressionReader, names: dict[str, set[str]], signals: set[str],
                   rate_carriers: set[str]) -> Mechanism | None:  # fmt: skip
    """The validated mechanism of the file, or None when it has no `bodies` (problems appended)."""
    data = reader.source.data
    bodies_data = data.get("bodies")
    if not isinstance(bodies_data, dict) or not bodies_data:
        return None  # a model without bodies needs another energy source: schema.dynamics checks it
    r = KinematicReader(reader, signals, rate_carriers, names["parameters"])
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


def _known_body(r: KinematicReader, loc: tuple, name, bodies: dict, *, allow_world: bool) -> bool:
    if not isinstance(name, str) or name in bodies or (allow_world and name == WORLD):
        return True
    hint = did_you_mean(name, list(bodies) + ([WORLD] if allow_world else []))
    if hint is None:
        hint = "the bodies are " + ", ".join(f"`{b}`" for b in bodies) + (" and `world`" if allow_world else "")
    r.problem(loc, f"unknown body `{name}`", hint)
    return False


def _body(r: KinematicReader, name: str, spec: dict, bodies: dict, declared: set[str]) -> BodyDecl | None:
    loc = ("bodies", name)
    problem = name_problem(name) if name != WORLD else ("`world` is the fixed frame and cannot be a body", "rename the body")
    if problem is not None:
        r.problem(loc, problem[0], problem[1], key=True)
    parent = spec.get("parent", WORLD)
    ok = _known_body(r, loc + ("parent",), parent, bodies, allow_world=True) and problem is None
    joint = read_joint(r, loc + ("joint",), spec.get("joint"))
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
    shape = read_shape(r, loc + ("shape",), spec.get("shape"))
    inertia = read_inertia(r, loc, spec.get("inertia"), spec.get("shape"))
    if not ok or joint is None or mass is None or inertia is False or shape is False:
        return None
    return BodyDecl(name, None if parent == WORLD else parent, joint, offset, o_axis, o_angle, o_zyx, mass, centre,
                    inertia, shape)  # fmt: skip


def _refuse_cycles(r: KinematicReader, bodies: dict) -> None:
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


def _point(r: KinematicReader, name: str, spec: dict, bodies: dict, declared: set[str]) -> PointDecl | None:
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


def _load(r: KinematicReader, name: str, spec: dict, bodies: dict) -> LoadDecl | None:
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
