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

    initial: Number = Field(0.0, description="Initial value q(0) (default 0).")
    rate: Number = Field(0.0, description="Initial rate q_dot(0) (default 0).")
    unit: Unit = None
    description: Description = None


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
    Union[Annotated[Number, Tag("short")], Annotated[CoordinateSpec, Tag("mapping")]], Discriminator(_form)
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
    integrator: Literal["rk4", "dopri5"] = Field(
        "dopri5", description="`rk4` (fixed step) or `dopri5` (adaptive Dormand-Prince 5(4))."
    )
    step: Positive | None = Field(None, description="Fixed step of `rk4`, > 0 and <= `dt` (default `dt`).")
    rtol: Annotated[float, Field(strict=True, gt=0, lt=1)] = Field(
        1e-8, description="Relative tolerance of `dopri5`, in (0, 1)."
    )
    atol: Positive = Field(1e-10, description="Absolute tolerance of `dopri5`, > 0.")
    max_steps: Annotated[int, Field(strict=True, ge=1)] = Field(
        10_000_000, description="Most integrator steps before the run gives up, >= 1."
    )
    stop_when: list[StopConditionForm] = Field(
        default_factory=list,
        description="Events that end the run: an expression, or {name, expression, direction}.",
    )

    @field_validator("max_steps", mode="before")
    @classmethod
    def _whole_float(cls, value: Any) -> Any:
        # `max_steps: 1e7` is a float in YAML; a whole float means the integer.
        if isinstance(value, float) and value.is_integer():
            return int(value)
        return value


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
        description="Generalised coordinates q: name -> {initial, rate, unit, description}, or name -> initial "
        "value (rate 0). The rate of `q` is written `q_dot` in expressions."
    )
    definitions: dict[str, Expression] = Field(
        default_factory=dict,
        description="Named intermediate expressions; may use other definitions (no cycles), not inputs. "
        + _NAMES_IN_EXPRESSIONS,
    )
    lagrangian: LagrangianSpec | None = Field(
        None, description="The energies: `kinetic` (+ `potential`), or `L`; optional with `bodies` (extra terms)."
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
    outputs: dict[str, Expression] = Field(
        default_factory=dict,
        description="Named expressions logged beside the state; may not use other outputs. " + _NAMES_IN_EXPRESSIONS,
    )
    simulate: SimulateSpec = Field(description="Duration, output interval, integrator and stop conditions.")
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

    _empty_sections = field_validator(
        "parameters", "coordinates", "definitions", "forces", "inputs", "outputs", mode="before"
    )(_empty_section)


from .body_spec import BodySpec, LoadSpec, PointSpec  # noqa: E402  (the body sections, see body_spec.py)

ModelSpec.model_rebuild()
