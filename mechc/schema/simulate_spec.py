"""The `simulate:` section: duration, output interval, integrator, tolerances and stop conditions."""

from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import Discriminator, Field, Tag, field_validator

from .constraint_spec import BaumgarteSpec
from .field_types import NAMES_IN_EXPRESSIONS, Expression, Positive, _Spec, _form
from .integrators import DEFAULT as DEFAULT_INTEGRATOR
from .integrators import IntegratorName
from .integrators import schema_description as integrator_description


class StopConditionSpec(_Spec):
    """An expression whose zero crossing ends the run."""

    name: str | None = Field(None, description="Name of the event in logs (default `stop_1`, `stop_2`, ...).")
    expression: Expression = Field(
        description="The run stops when this expression crosses zero (no comparisons). " + NAMES_IN_EXPRESSIONS
    )
    direction: Literal["rising", "falling", "any"] = Field(
        "any", description="Which crossings count: `rising` (- to +), `falling` (+ to -) or `any`."
    )


StopConditionForm = Annotated[
    Union[Annotated[Expression, Tag("short")], Annotated[StopConditionSpec, Tag("mapping")]], Discriminator(_form)
]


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
