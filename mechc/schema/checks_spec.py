"""The model format's ``checks:`` section (pydantic): what a finished run must satisfy.

Names, expressions and bounds are read with located messages by ``mechc.regression``
after compilation (the columns are those of the compiled model); pydantic checks the
structure and the types here. ``checks`` is a runtime field: it never shapes code.
"""

from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import Discriminator, Field, Tag

from ..summaries.spec import SummarySpec
from .field_types import Description, Expression, Number, Positive, _Spec, _form

NonNegative = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0)]
DEFAULT_POWER_RESIDUAL = 1e-6
"""Default bound on max |power_residual| (and |power_balance_residual|), in the model's power unit."""


class CheckSpec(SummarySpec):
    """A summary of the run and the bound it must satisfy (exactly one of below, above, between, equals)."""

    description: Description = None
    below: Number | None = Field(None, description="The value must be <= this number.")
    above: Number | None = Field(None, description="The value must be >= this number.")
    between: Annotated[list[Number], Field(min_length=2, max_length=2)] | None = Field(
        None, description="[lo, hi]: the value must lie in lo <= value <= hi."
    )
    equals: Expression | None = Field(
        None,
        description="A closed form the value must equal within `rtol`/`atol`: an expression of `t` and the "
        "parameters, compared at every row without a reduction; of the parameters with one.",
    )
    rtol: NonNegative | None = Field(None, description="Relative tolerance of `equals` (default 1e-9).")
    atol: NonNegative | None = Field(None, description="Absolute tolerance of `equals` (default 1e-12).")


class OutcomeSpec(_Spec):
    """The run must end at a stop condition, optionally inside a time window."""

    stop: str = Field(description="Name of the stop condition that must end the run.")
    between: Annotated[list[Number], Field(min_length=2, max_length=2)] | None = Field(
        None, description="[t0, t1]: the stop must happen at t0 <= t <= t1."
    )


OutcomeForm = Annotated[
    Union[Annotated[Literal["finished"], Tag("short")], Annotated[OutcomeSpec, Tag("mapping")]],
    Discriminator(_form),
]


class GoldenSpec(_Spec):
    """A reference run (``golden/<model file name>.parquet`` beside the model) and its tolerance tube."""

    signals: list[str] | None = Field(None, description="Columns to record and compare (default: the state).")
    dt: Positive | None = Field(None, description="Sampling interval of the reference (default `simulate.dt`).")
    rtol: NonNegative = Field(1e-6, description="Relative width of the tube around the reference.")
    atol: NonNegative = Field(1e-9, description="Absolute width of the tube around the reference.")
    time_tolerance: NonNegative = Field(
        0.0, description="δt: the band at t is the min/max of the reference over [t − δt, t + δt], then widened."
    )


class ChecksSpec(_Spec):
    """What a finished run must satisfy; read by `mechc check` (never by the code generator)."""

    outcome: OutcomeForm = Field("finished", description="`finished`, or `{stop: <name>, between: [t0, t1]}`.")
    expect: list[CheckSpec] = Field(default_factory=list, description="Named checks: a summary and its bound.")
    golden: GoldenSpec | None = Field(None, description="Compare with a recorded reference run (`mechc check --record`).")
    power_residual_below: Positive = Field(
        DEFAULT_POWER_RESIDUAL, description="Bound of the default check on max |power_residual| (a model with an "
        "energy balance).",
    )
