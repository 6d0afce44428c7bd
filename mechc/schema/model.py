"""The model file format, version 1, as pydantic models (they also give the JSON Schema).

Pydantic checks structure, types and ranges; names, expressions and the
relations between fields are checked by the cross-reference pass.  Each field's
description is what an editor shows while the model is typed.

The field value types (expressions, numbers, units) and the base ``_Spec`` are in
``field_types.py``; the sections are ``ModelSpec``'s fields, each from its own module:
``simulate_spec.py``, ``constraint_spec.py``, ``hamiltonian_spec.py`` (above) and the
``*_spec.py`` modules imported at the end.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import Discriminator, Field, PlainValidator, Tag, WithJsonSchema, field_validator
from pydantic_core import PydanticCustomError

from .constraint_spec import ConstraintSpec
from .field_types import NAMES_IN_EXPRESSIONS as _NAMES_IN_EXPRESSIONS
from .field_types import Description, Expression, InitialValue, Number, Unit, _Spec, _form
from .hamiltonian_spec import ControllerSpec, HamiltonianSpec, PortHamiltonianSpec
from .simulate_spec import SimulateSpec

# The names this module defined before they moved, still importable from here (the documented entry point).
from .constraint_spec import BaumgarteSpec as BaumgarteSpec
from .field_types import Matrix as Matrix
from .field_types import Positive as Positive
from .hamiltonian_spec import IdaPbcSpec as IdaPbcSpec
from .simulate_spec import StopConditionForm as StopConditionForm
from .simulate_spec import StopConditionSpec as StopConditionSpec

FORMAT_VERSION = 1


def _version(value: Any) -> int:
    if isinstance(value, bool) or value != FORMAT_VERSION or not isinstance(value, int):
        raise PydanticCustomError("format_version", "unsupported format version")
    return value


def _empty_section(value: Any) -> Any:
    return {} if value is None else value


class ParameterSpec(_Spec):
    """A parameter in its long form; a bare number is the same with no unit."""

    value: Number = Field(description="Default value: a finite number (override it with `--set name=value`).")
    unit: Unit = None
    description: Description = None


class CoordinateSpec(_Spec):
    """A generalised coordinate `q`; its rate is written `q_dot` in expressions."""

    initial: InitialValue = Field(
        0.0, description="Initial value q(0): a number or an expression of the parameters, e.g. `pi/2` (default 0)."
    )
    rate: InitialValue = Field(
        0.0, description="Initial rate q_dot(0): a number or an expression of the parameters (default 0)."
    )
    unit: Unit = None
    description: Description = None


class OutputSpec(_Spec):
    """An output in its long form; a bare expression is the same with no unit."""

    expression: Expression = Field(description="The logged expression; it may not use other outputs.")
    unit: Unit = None
    description: Description = None


OutputForm = Annotated[
    Union[Annotated[Expression, Tag("short")], Annotated[OutputSpec, Tag("mapping")]], Discriminator(_form)
]


ParameterForm = Annotated[
    Union[Annotated[Number, Tag("short")], Annotated[ParameterSpec, Tag("mapping")]], Discriminator(_form)
]
CoordinateForm = Annotated[
    Union[Annotated[InitialValue, Tag("short")], Annotated[CoordinateSpec, Tag("mapping")]], Discriminator(_form)
]


class LagrangianSpec(_Spec):
    """Either the kinetic energy T (and potential energy V), or the Lagrangian L = T - V."""

    kinetic: Expression | None = Field(
        None, description="Kinetic energy T(t, q, q_dot), quadratic in the rates. " + _NAMES_IN_EXPRESSIONS
    )
    potential: Expression | None = Field(
        None, description="Potential energy V(t, q); must not use rates `q_dot`. " + _NAMES_IN_EXPRESSIONS
    )
    L: Expression | None = Field(
        None,
        description="The Lagrangian L(t, q, q_dot), instead of `kinetic` and `potential`. " + _NAMES_IN_EXPRESSIONS,
    )


class ModelSpec(_Spec):
    """A mechc model: a mechanical system in generalised coordinates, and how to simulate it."""

    mechc: Annotated[int, PlainValidator(_version), WithJsonSchema({"const": FORMAT_VERSION, "type": "integer"})] = (
        Field(description="Format version of this file; must be 1.")
    )
    name: str = Field(
        pattern=r"^[A-Za-z0-9_-]+$",
        max_length=64,
        description="Model name (letters, digits, `_` and `-`); used for output file names.",
    )
    description: Description = None
    parameters: dict[str, ParameterForm] = Field(
        default_factory=dict,
        description="Named constants: name -> number, or name -> {value, unit, description}.",
    )
    coordinates: dict[str, CoordinateForm] = Field(
        default_factory=dict,
        description="Generalised coordinates q: name -> {initial, rate, unit, description}, or name -> initial "
        "value (rate 0); initial values may be expressions of the parameters. The rate of `q` is written `q_dot` "
        "in expressions."
    )
    definitions: dict[str, Expression] = Field(
        default_factory=dict,
        description="Named intermediate expressions; may use other definitions (no cycles), not inputs. "
        + _NAMES_IN_EXPRESSIONS,
    )
    lagrangian: LagrangianSpec | None = Field(
        None,
        description="The energies: `kinetic` (+ `potential`), or `L`; optional with `bodies` (then extra terms), "
        "`hamiltonian` or `port_hamiltonian`.",
    )
    forces: dict[str, Expression] = Field(
        default_factory=dict,
        description="Non-conservative generalised forces Q'_i: coordinate name -> expression. "
        + _NAMES_IN_EXPRESSIONS,
    )
    inputs: dict[str, Expression] = Field(
        default_factory=dict,
        description="Named signals (e.g. a drive torque), logged beside the state; may use other inputs "
        "(no cycles). " + _NAMES_IN_EXPRESSIONS,
    )
    outputs: dict[str, OutputForm] = Field(
        default_factory=dict,
        description="Named expressions logged beside the state, or {expression, unit, description}; may not use "
        "other outputs. The unit places the output in the recording's panels. " + _NAMES_IN_EXPRESSIONS,
    )
    simulate: SimulateSpec = Field(description="Duration, output interval, integrator and stop conditions.")
    formulation: Literal["lagrange", "hamiltonian"] = Field(
        "lagrange", description="`hamiltonian`: simulate a Lagrangian model in (q, p) after a Legendre transform."
    )
    hamiltonian: HamiltonianSpec | None = Field(None, description="The model as a Hamiltonian H(t, q, p).")
    port_hamiltonian: PortHamiltonianSpec | None = Field(None, description="The model as a port-Hamiltonian system.")
    controller: ControllerSpec | None = Field(None, description="A controller synthesised from a desired energy.")
    constraints: list[ConstraintSpec] = Field(
        default_factory=list,
        description="Holonomic f(t, q) = 0 or nonholonomic (Pfaffian) constraints, each with a `name`; "
        "solved with Lagrange multipliers (notes eq. 4.87).",
    )
    bodies: dict[str, "BodySpec"] = Field(
        default_factory=dict,
        description="Rigid bodies as a tree: name -> {parent, joint, offset, orientation, mass, centre_of_mass, "
        "inertia, shape}. T and V are derived from them (gravity from `gravity`).",
    )
    gravity: list[Expression] | None = Field(None, description="Gravity [gx, gy, gz] in the world frame, e.g. `[0, 0, -g]`.")
    points: dict[str, "PointSpec"] = Field(
        default_factory=dict,
        description="Named points fixed on bodies; logged as outputs `<point>_x`, `_vx`, ... (and `_ax` with "
        "`acceleration: true`).",
    )
    loads: dict[str, "LoadSpec"] = Field(
        default_factory=dict,
        description="Forces and torques on bodies, mapped to generalised forces by virtual work (notes eq. 4.13).",
    )
    checks: "ChecksSpec | None" = Field(
        None, description="What a finished run must satisfy (`mechc check`): outcome, bounds, a golden run."
    )

    sweep: dict[str, Any] | None = Field(
        None,
        description="A parameter sweep or Monte Carlo study (`mechc sweep`): one group `product`, `zip`, `random` "
        "or `latin_hypercube` over parameters, coordinates and rates, plus `seed`, `summaries` and `trajectories`; "
        "checked by mechc (see the README, \"Sweeps\").",
    )
    navigation: "NavigationSpec | None" = Field(
        None,
        description="A geodetic origin for `bodies`: the world frame is North-East-Down there (z down, gravity "
        "[0, 0, g]); tracked bodies get latitude, longitude, height and ECEF columns (WGS-84) and a map track.",
    )
    tables: dict[str, "TableSpec"] = Field(
        default_factory=dict,
        description="Tabulated data: name -> {input, x, (y,) values or file, outside}; the name is the value of "
        "the linear (1-D) or bilinear (2-D) interpolation at `input`, usable in expressions like a definition.",
    )
    vehicle: "VehicleSpec | None" = Field(
        None,
        description="A Newton-Euler vehicle in body-fixed velocities nu (notes 3.77-3.84), instead of `coordinates` "
        "and an energy: states x, y, z, attitude and u, v, w, p, q, r.",
    )
    trim: "TrimSpec | None" = Field(
        None, description="An operating point for `mechc trim` / `mechc linearize --at trim`: which state "
        "derivatives vanish, which states, inputs and parameters are free."
    )

    _empty_sections = field_validator(
        "parameters", "coordinates", "definitions", "forces", "inputs", "outputs", mode="before"
    )(_empty_section)


from .body_spec import BodySpec, LoadSpec, PointSpec  # noqa: E402  (the body sections, see body_spec.py)
from .checks_spec import ChecksSpec  # noqa: E402  (the checks section, see checks_spec.py)
from .table_spec import TableSpec  # noqa: E402  (the tables section, see table_spec.py)
from .navigation_spec import NavigationSpec  # noqa: E402  (the navigation section, see navigation_spec.py)
from .vehicle_spec import VehicleSpec  # noqa: E402  (the vehicle section, see vehicle_spec.py)
from .trim_spec import TrimSpec  # noqa: E402  (the operating point, see trim_spec.py)

ModelSpec.model_rebuild()
