"""The model file format, version 1, as pydantic models (they also give the JSON Schema).

Pydantic checks structure, types and ranges; names, expressions and the
relations between fields are checked by the cross-reference pass.  Each field's
description is what an editor shows while the model is typed.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Discriminator, Field, PlainValidator, Tag, WithJsonSchema, field_validator
from pydantic_core import PydanticCustomError

from .integrators import DEFAULT as DEFAULT_INTEGRATOR
from .integrators import IntegratorName
from .integrators import schema_description as integrator_description

FORMAT_VERSION = 1
_NAMES_IN_EXPRESSIONS = (
    "Names: parameters, coordinates `q` and their rates `q_dot`, definitions, inputs, "
    "the time `t` and the constants `pi` and `e`."
)


def _expression(value: Any) -> str | float | int:
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise PydanticCustomError("expression_type", "expected an expression (text or a number)")
    if isinstance(value, float) and not math.isfinite(value):
        raise PydanticCustomError("finite_number", "expected a finite number")
    return value


def _initial_value(value: Any) -> str | float | int:
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise PydanticCustomError("initial_value_type", "expected a number or an expression of the parameters")
    if isinstance(value, float) and not math.isfinite(value):
        raise PydanticCustomError("finite_number", "expected a finite number")
    return value


def _version(value: Any) -> int:
    if isinstance(value, bool) or value != FORMAT_VERSION or not isinstance(value, int):
        raise PydanticCustomError("format_version", "unsupported format version")
    return value


def _form(value: Any) -> str:
    """Pick the long (mapping) form or the short form, so errors come from one branch only."""
    return "mapping" if isinstance(value, dict) else "short"


def _empty_section(value: Any) -> Any:
    return {} if value is None else value


Expression = Annotated[
    Union[str, float],
    PlainValidator(_expression),
    WithJsonSchema({"type": ["string", "number"]}),
]
InitialValue = Annotated[
    Union[str, float],
    PlainValidator(_initial_value),
    WithJsonSchema({"type": ["string", "number"]}),
]
"""A number, or a constant expression of the parameters and `pi`, `e` (evaluated per run)."""
Number = Annotated[float, Field(strict=True, allow_inf_nan=False)]
Positive = Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0)]
Unit = Annotated[str | None, Field(description="Unit, for plots and logs only (e.g. `m`, `rad/s`); not checked.")]
Description = Annotated[str | None, Field(description="Free text for people reading the model.")]


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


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


class StopConditionSpec(_Spec):
    """An expression whose zero crossing ends the run."""

    name: str | None = Field(None, description="Name of the event in logs (default `stop_1`, `stop_2`, ...).")
    expression: Expression = Field(
        description="The run stops when this expression crosses zero (no comparisons). " + _NAMES_IN_EXPRESSIONS
    )
    direction: Literal["rising", "falling", "any"] = Field(
        "any", description="Which crossings count: `rising` (- to +), `falling` (+ to -) or `any`."
    )


ParameterForm = Annotated[
    Union[Annotated[Number, Tag("short")], Annotated[ParameterSpec, Tag("mapping")]], Discriminator(_form)
]
CoordinateForm = Annotated[
    Union[Annotated[InitialValue, Tag("short")], Annotated[CoordinateSpec, Tag("mapping")]], Discriminator(_form)
]
StopConditionForm = Annotated[
    Union[Annotated[Expression, Tag("short")], Annotated[StopConditionSpec, Tag("mapping")]], Discriminator(_form)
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


class SimulateSpec(_Spec):
    """How to simulate the model; every value can be overridden on the command line."""

    duration: Positive = Field(description="Simulated time span, > 0.")
    dt: Positive = Field(description="Interval between logged samples, > 0 and <= `duration`.")
    integrator: IntegratorName = Field(DEFAULT_INTEGRATOR, description=integrator_description())
    step: Positive | None = Field(None, description="Fixed step of the fixed-step integrators, > 0 and <= `dt` (default `dt`).")
    rtol: Annotated[float, Field(strict=True, gt=0, lt=1)] = Field(
        1e-8, description="Relative tolerance of `dopri5`, in (0, 1)."
    )
    atol: Positive = Field(1e-10, description="Absolute tolerance of `dopri5`, > 0.")
    max_step: Positive | None = Field(
        None,
        description="Largest step of `dopri5`, > 0 (default: the whole duration). A stop condition is checked at "
        "quarters of each step: bound the step when it could cross zero and back within a quarter.",
    )
    max_steps: Annotated[int, Field(strict=True, ge=1, le=2**63 - 1)] = Field(
        10_000_000, description="Most integrator steps before the run gives up, from 1 to 2**63 - 1 (int64)."
    )
    stop_when: list[StopConditionForm] = Field(
        default_factory=list,
        description="Events that end the run: an expression, or {name, expression, direction}.",
    )
    constraint_projection: bool = Field(
        False, description="Project q and q_dot back onto the constraints after every step (default false)."
    )
    project_initial: bool = Field(
        False, description="Project an initial state that violates the constraints onto them (default false)."
    )
    constraint_tolerance: Positive = Field(
        1e-8, description="Largest constraint residual allowed at the initial state, > 0 (default 1e-8)."
    )
    baumgarte: BaumgarteSpec | None = Field(
        None, description="Default Baumgarte gains {alpha, beta} of every constraint (default 10, 10 per second)."
    )

    @field_validator("max_steps", mode="before")
    @classmethod
    def _whole_float(cls, value: Any) -> Any:
        # `max_steps: 1e7` is a float in YAML; a whole float means the integer.
        if isinstance(value, float) and value.is_integer():
            return int(value)
        return value


Matrix = Annotated[
    list[list[Expression]],
    Field(description="A matrix as a list of rows, each a list of expressions."),
]


class HamiltonianSpec(_Spec):
    """A model given by its Hamiltonian H(t, q, p) in the coordinates and their momenta `p_<q>` (eqs. 4.147-4.148)."""

    H: Expression = Field(
        description="The Hamiltonian H(t, q, p); the momentum of coordinate `q` is written `p_q`. Names: parameters, "
        "coordinates, momenta `p_<q>`, definitions, inputs, `t`, `pi`, `e`."
    )
    momenta: dict[str, InitialValue] = Field(
        default_factory=dict,
        description="Initial momenta: coordinate name -> p(0), a number or an expression of the parameters (default 0).",
    )
    D: Matrix | None = Field(
        None, description="Damping matrix D(q, p), n x n, symmetric >= 0: p_dot gets -D dH/dp (eq. 4.177)."
    )


class PortHamiltonianSpec(_Spec):
    """x_dot = (J(x) - R(x)) dH/dx + g(x) u, y = g(x)^T dH/dx (eqs. 4.172-4.173)."""

    states: dict[str, InitialValue] = Field(
        description="State variables x: name -> initial value, a number or an expression of the parameters."
    )
    H: Expression = Field(description="The stored energy H(x). Names: parameters, states, definitions, inputs, `t`.")
    J: Matrix = Field(description="Interconnection matrix J(x), square, skew-symmetric.")
    R: Matrix | None = Field(None, description="Dissipation matrix R(x), square, symmetric >= 0 (default 0).")
    g: Matrix | None = Field(None, description="Input matrix g(x): one row per state, one column per input.")
    inputs: list[str] = Field(
        default_factory=list, description="Names of the inputs u (entries of the `inputs:` section), one per column of g."
    )


class IdaPbcSpec(_Spec):
    """Energy shaping and damping injection for the mechanical form (eqs. 4.190-4.196, 4.208-4.209)."""

    G: Matrix = Field(description="Input matrix G(q, p): one row per coordinate, one column per control.")
    controls: list[str] = Field(description="Names of the control forces, one per column of G (logged).")
    V_d: Expression | None = Field(None, description="Desired potential energy V_d(q); H_d = T + V_d (eq. 4.193).")
    H_d: Expression | None = Field(None, description="Desired Hamiltonian H_d(q, p), instead of `V_d`.")
    D_d: Matrix | None = Field(None, description="Desired damping D_d, n x n (default: the plant's damping D).")
    equilibrium: dict[str, Expression] = Field(
        description="The desired equilibrium q*: coordinate name -> expression of the parameters."
    )


class ControllerSpec(_Spec):
    """A controller synthesised by mechc."""

    ida_pbc: IdaPbcSpec = Field(description="Interconnection and damping assignment passivity-based control.")


class BaumgarteSpec(_Spec):
    """Baumgarte stabilisation gains of the acceleration-level constraint equation, in 1/s."""

    alpha: Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0)] = Field(
        10.0, description="Damping gain alpha >= 0 (1/s): g_ddot + 2 alpha g_dot + beta^2 g = 0; default 10."
    )
    beta: Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0)] = Field(
        10.0, description="Stiffness gain beta >= 0 (1/s), holonomic constraints only; default 10."
    )


class ConstraintSpec(_Spec):
    """A named constraint: `holonomic: f(t, q)` (= 0) or `nonholonomic: G(q, t) q_dot + G_t` (= 0)."""

    name: str = Field(description="Name of the constraint; its force (multiplier) is logged under this name.")
    holonomic: Expression | None = Field(
        None, description="f(t, q) = 0 (notes eq. 4.2); no rates. " + _NAMES_IN_EXPRESSIONS
    )
    nonholonomic: Expression | None = Field(
        None,
        description="Pfaffian constraint G(q, t) q_dot + G_t(q, t) = 0 (notes eq. 4.4), affine in the rates. "
        + _NAMES_IN_EXPRESSIONS,
    )
    baumgarte: BaumgarteSpec | None = Field(None, description="Stabilisation gains (default `simulate.baumgarte`).")
    description: Description = None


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
