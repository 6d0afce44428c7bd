"""The ``trim:`` section: an operating point where chosen state derivatives vanish (``mechc trim``).

Names are checked against the compiled model when trimming (``mechc.linearize.trim``), with
their locations in the file; validation checks the structure only.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field


class TrimSpec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    zero: list[str] | None = Field(
        None, description="States whose time derivative must vanish (default: every state)."
    )
    free: list[str] | None = Field(
        None, description="States, inputs and parameters the solve may change (default: every state); "
        "all others stay at their initial or default values. As many as `zero`."
    )
    tolerance: float = Field(1e-10, gt=0, description="Largest |residual| accepted.")
    max_iterations: int = Field(50, ge=1, le=10000, description="Levenberg–Marquardt iterations at most.")
