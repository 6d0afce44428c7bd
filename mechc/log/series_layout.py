"""Which plot panel each column of a run goes to, under which entity, in which colour (pure Python).

Panels by kind and unit, in this order:

- the state: coordinates by declared unit (``Coordinates (rad)``, ``Coordinates (m)``), their rates
  (``Rates (rad/s)``), momenta ``p_<q>`` and other states;
- ``Energy`` (T, V, E, H, H_d), ``Power`` (q̇ᵀQ′, dH/dt, supplied and dissipated power) and the
  power-balance residual on its own (it lives at 1e-12 while E lives at 10);
- ``Constraint forces`` λ (table name ``lambda_<constraint>``) and ``Constraint residuals``;
- ``Inputs`` (inputs and controls);
- outputs by declared unit, else by name: ``<p>_x`` ``_y`` ``_z`` positions, ``_vx`` … velocities,
  ``_ax`` … accelerations, ``<q>_dot`` with the rates of q, names with ``force`` / ``torque`` /
  ``speed`` in them as forces, torques and velocities; the rest in ``Outputs``.

Colours follow :mod:`mechc.log.colours`: the owner of a series is the body whose joint moves the
coordinate, or the body a point is fixed on, or for ``<p>_x``-style outputs of a model without
bodies the group ``p``; its hue is shared by the body's shape and path in the 3D view.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field

from .colours import Colour, free_colours, owner_hue, point_turn, shade, turned

ENERGY = ("T", "V", "E", "H", "H_d")
POWER = ("power", "dH_dt", "supplied_power", "dissipated_power")
RESIDUAL = ("power_residual", "power_balance_residual")
# Observed names -> entity under energy/ (the recording's paths since the first version).
ENERGY_ENTITIES = {"power_residual": "residual"}
GROUPS = ("energy", "inputs", "outputs", "constraints")
LINE_WIDTH = 1.5
WIDE_LINE = 4.0  # E, drawn under H: for a conservative system they coincide and both stay visible
_VECTOR = re.compile(r"^(?P<owner>.+)_(?P<kind>[va]?)(?P<axis>[xyz])$")
_VECTOR_KINDS = {"": "position", "v": "velocity", "a": "acceleration"}
_ANGLE_UNITS = {"rad", "deg", "degree", "degrees", "°"}


@dataclass(frozen=True)
class ModelFacts:
    """What the layout knows of the model besides the column names (all optional)."""

    coordinates: tuple[str, ...] | None = None  # None: guessed from the state names
    units: Mapping[str, str] = field(default_factory=dict)  # coordinate or output -> declared unit
    inputs: frozenset[str] = frozenset()  # inputs and controls
    constraints: tuple[str, ...] | None = None  # None: found by their `<name>_velocity_residual`
    bodies: tuple[str, ...] = ()  # in the model's order
    coordinate_body: Mapping[str, str] = field(default_factory=dict)  # joint coordinate -> body
    point_body: Mapping[str, str] = field(default_factory=dict)  # point -> body


@dataclass(frozen=True)
class Series:
    """One column as one line: its entity path parts, legend label, colour and width."""

    column: str
    entity: tuple[str, str]
    label: str
    colour: Colour
    width: float = LINE_WIDTH


@dataclass(frozen=True)
class Panel:
    title: str
    series: tuple[Series, ...]


def constraint_names(observed_names: tuple[str, ...], facts: ModelFacts) -> tuple[str, ...]:
    """Constraints whose multiplier λ is a column (declared, or found by their velocity residual)."""
    if facts.constraints is not None:
        return tuple(c for c in facts.constraints if c in observed_names)
    return tuple(n for n in observed_names if f"{n}_velocity_residual" in observed_names)


def lambda_label(constraint: str) -> str:
    """The name of the multiplier λ of ``constraint`` in tables and legends."""
    return f"lambda_{constraint}"


def panels(
    state_names: tuple[str, ...],
    observed_names: tuple[str, ...],
    facts: ModelFacts,
    groups: Mapping[str, str] | None = None,
) -> tuple[Panel, ...]:
    """Every column except ``t`` in exactly one panel, panels in the order of the module docstring."""
    placed = _place(state_names, observed_names, facts, groups or {})
    owners = _owner_colours(placed, facts)
    unowned = free_colours(_hue_count(placed, facts))
    keys = sorted(dict.fromkeys(p[0] for p in placed), key=_panel_order)  # stable: first appearance breaks ties
    result = []
    for key in keys:
        members = [p for p in placed if p[0] == key]
        free = (unowned[k % len(unowned)] for k in range(len(members)))
        series = []
        for _, column, entity, owner, label in members:
            if owner is None:
                colour = next(free)
            else:
                same = [m[1] for m in members if m[3] == owner]
                colour = shade(owners[owner], same.index(column), len(same))
            if column == "E":  # wide and light under a thin H: equal for a conservative system, both visible
                series.append(Series(column, entity, label, shade(colour, 2, 3), WIDE_LINE))
            else:
                series.append(Series(column, entity, label, colour, LINE_WIDTH))
        result.append(Panel(_title(key), tuple(series)))
    return tuple(result)


def owner_colours(state_names, observed_names, facts: ModelFacts, groups=None) -> dict[str, Colour]:
    """The colour of each owner: every body (in the model's order), and every point of a body with several
    points; the 3D view draws bodies, paths and markers in it."""
    return _owner_colours(_place(state_names, observed_names, facts, groups or {}), facts)


def _owner_colours(placed, facts: ModelFacts) -> dict[str, Colour]:
    """Bodies take the palette in order, then groups of outputs such as ``bob1_*``; the k-th point of a body
    with several points takes the body's hue turned by ``point_turn(k)`` (the first keeps it)."""
    colours = {body: owner_hue(k) for k, body in enumerate(facts.bodies)}
    groups = [m[3] for m in placed if m[3] is not None and m[3] not in colours and m[3] not in facts.point_body]
    for group in dict.fromkeys(groups):
        colours[group] = owner_hue(len(colours))
    for body in facts.bodies:
        points = [p for p, b in facts.point_body.items() if b == body]
        for k, point in enumerate(points if len(points) > 1 else ()):
            colours[point] = turned(colours[body], point_turn(k))
    return colours


def _hue_count(placed, facts: ModelFacts) -> int:
    """How many palette colours the owners take (points of one body share their body's)."""
    return sum(1 for owner in _owner_colours(placed, facts) if owner not in facts.point_body)


def _place(state_names, observed_names, facts: ModelFacts, groups: Mapping[str, str]) -> list[tuple]:
    """(panel key, column, entity parts, owner, label) of every column."""
    unknown = sorted(set(groups) - set(observed_names))
    if unknown:
        raise ValueError(f"groups names {unknown} that are not observed; the observed names are {list(observed_names)}")
    coordinates = _coordinates(state_names, facts)
    units = facts.units
    placed = []
    for name in state_names:
        if name in coordinates:
            placed.append((("coordinates", units.get(name)), name, ("coordinates", name), _owner(name, facts), name))
        elif name.endswith("_dot") and name[:-4] in coordinates:
            q = name[:-4]
            placed.append((("rates", _rate_unit(units.get(q))), name, ("rates", name), _owner(q, facts), name))
        elif name.startswith("p_") and name[2:] in coordinates:
            placed.append((("momenta", None), name, ("momenta", name), _owner(name[2:], facts), name))
        else:
            placed.append((("states", None), name, ("states", name), None, name))
    constraints = constraint_names(observed_names, facts)
    residuals = {f"{c}_{kind}_residual" for c in constraints for kind in ("position", "velocity")}
    for name in observed_names:
        group = groups.get(name) or _default_group(name, facts, constraints, residuals)
        if group not in GROUPS:
            raise ValueError(
                f"group of `{name}` must be one of {GROUPS}, got {group!r}; e.g. groups={{{name!r}: 'outputs'}}"
            )
        if group == "energy":
            key = ("power",) if name in POWER else ("residual",) if name in RESIDUAL else ("energy",)
            placed.append((key, name, ("energy", ENERGY_ENTITIES.get(name, name)), None, name))
        elif group == "inputs":
            placed.append((("inputs",), name, ("inputs", name), None, name))
        elif group == "constraints":
            if name in constraints:
                label = lambda_label(name)
                placed.append((("constraint forces",), name, ("constraints", label), None, label))
            else:
                placed.append((("constraint residuals",), name, ("constraints", name), None, name))
        else:
            key, owner = _output_kind(name, coordinates, facts)
            placed.append((key, name, ("outputs", name), owner, name))
    return placed


def _coordinates(state_names: tuple[str, ...], facts: ModelFacts) -> tuple[str, ...]:
    if facts.coordinates is not None:
        return tuple(facts.coordinates)
    names = set(state_names)
    found = tuple(n for n in state_names if not (n.endswith("_dot") and n[:-4] in names)
                  and not (n.startswith("p_") and n[2:] in names))  # fmt: skip
    return found if len(found) < len(state_names) else state_names[: len(state_names) // 2]


def _default_group(name: str, facts: ModelFacts, constraints, residuals) -> str:
    if name in ENERGY or name in POWER or name in RESIDUAL:
        return "energy"
    if name in facts.inputs:
        return "inputs"
    if name in constraints or name in residuals:
        return "constraints"
    return "outputs"


def _owner(coordinate: str, facts: ModelFacts) -> str | None:
    return facts.coordinate_body.get(coordinate)


def _rate_unit(unit: str | None) -> str | None:
    return None if unit is None else f"{unit}/s"


def _output_kind(name: str, coordinates, facts: ModelFacts) -> tuple[tuple, str | None]:
    """Panel key and colour owner of an output: by declared unit, else by its name."""
    match = _VECTOR.match(name)
    owner = None
    kind = None
    if match:
        group = match["owner"]
        body = facts.point_body.get(group)
        if body is None:
            owner = None if facts.bodies else group
        else:  # a body's only point takes the body's colour, several points on one body one turn of it each
            owner = group if sum(1 for b in facts.point_body.values() if b == body) > 1 else body
        kind = _VECTOR_KINDS[match["kind"]]
    unit = facts.units.get(name)
    if unit is not None:
        return ("output", _unit_kind(unit), unit), owner
    if kind is not None:
        return ("output", kind, None), owner
    if name.endswith("_dot") and name[:-4] in coordinates:
        q = name[:-4]
        return ("rates", _rate_unit(facts.units.get(q))), _owner(q, facts)
    words = set(name.lower().split("_"))
    for word, named in (("force", "force"), ("torque", "torque"), ("speed", "velocity"), ("velocity", "velocity")):
        if word in words:
            return ("output", named, None), None
    return ("output", "other", None), None


def _unit_kind(unit: str) -> str:
    compact = unit.replace(" ", "").replace("*", "").replace("**", "^")
    if compact in _ANGLE_UNITS:
        return "angle"
    return {"m": "position", "m/s": "velocity", "m/s^2": "acceleration", "rad/s": "angular rate",
            "N": "force", "Nm": "torque", "J": "energy", "W": "power"}.get(compact, "other")  # fmt: skip


_ORDER = ("coordinates", "rates", "momenta", "states", "energy", "power", "residual", "constraint forces",
          "constraint residuals", "inputs", "output")  # fmt: skip
_OUTPUT_ORDER = ("position", "velocity", "acceleration", "angle", "angular rate", "force", "torque", "energy",
                 "power", "other")  # fmt: skip
_OUTPUT_TITLES = {"position": "Positions", "velocity": "Velocities", "acceleration": "Accelerations",
                  "angle": "Angles", "angular rate": "Angular rates", "force": "Forces", "torque": "Torques",
                  "energy": "Energies", "power": "Powers", "other": "Outputs"}  # fmt: skip
_TITLES = {"coordinates": "Coordinates", "rates": "Rates", "momenta": "Momenta", "states": "States",
           "energy": "Energy", "power": "Power", "residual": "Power balance residual",
           "constraint forces": "Constraint forces λ", "constraint residuals": "Constraint residuals",
           "inputs": "Inputs"}  # fmt: skip


def _panel_order(key: tuple) -> tuple[int, int]:
    if key[0] == "output":
        return (_ORDER.index("output"), _OUTPUT_ORDER.index(key[1]))
    return (_ORDER.index(key[0]), 0)


def _title(key: tuple) -> str:
    if key[0] == "output":
        title, unit = _OUTPUT_TITLES[key[1]], key[2]
    else:
        title, unit = _TITLES[key[0]], key[1] if len(key) > 1 else None
    return f"{title} ({unit})" if unit else title
