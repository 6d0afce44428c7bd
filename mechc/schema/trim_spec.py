"""The ``trim:`` section: an operating point where chosen state derivatives vanish (``mechc trim``).

Validation checks its names against the state vector, inputs and parameters and that the problem
is square (``trim_names.py``, before any derivation); the solve (``mechc.linearize.trim``) refuses
what only numbers show (a singular problem, no convergence), located here too.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field


class TrimSpec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    zero: list[str] | None = Field(
        None, description="States whose time derivative must vanish (default: every state; with constraint rows "
        "or a unit quaternion, the independent states, whose zero derivatives with the rows fix the others)."
    )
    free: list[str] | None = Field(
        None, description="States, inputs and parameters the solve may change (default: every state); "
        "all others stay at their initial or default values. As many as `zero`."
    )
    tolerance: float = Field(1e-10, gt=0, description="Largest |residual| accepted.")
    max_iterations: int = Field(50, ge=1, le=10000, description="Levenberg–Marquardt iterations at most.")
