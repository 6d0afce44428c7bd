"""The implicit midpoint rule, symplectic and of order 2 (Hairer–Lubich–Wanner, GNI VI.3).

    x' = x + h f(t + h/2, (x + x')/2)

solved by simplified Newton inside numba (see ``_fixed_step_driver``) to ``tolerance``
relative. It preserves quadratic invariants exactly and, being symplectic, keeps the
energy error of a conservative system bounded over long times (no drift). It applies
to every model, including those with a mass-matrix solve.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, final

import numpy as np

from ._buffers import LoopResult
from ..driver_source import DriverText
from ._fixed_step_driver import fixed_step_driver_source, run_fixed_step
from ._structure_steps import implicit_midpoint_step
from ._validate import require_positive, require_range
from .base import AbstractIntegrator


@final
@dataclass(frozen=True, kw_only=True)
class ImplicitMidpoint(AbstractIntegrator):
    """Implicit midpoint with step ``step`` (``None``: the output interval); Newton to ``tolerance`` relative."""

    step: float | None = None
    tolerance: float = 1e-13

    name: ClassVar[str] = "implicit_midpoint"
    DRIVER: ClassVar[str] = "implicit_midpoint_driver"
    DRIVER_SOURCE = DriverText(
        lambda: fixed_step_driver_source("implicit_midpoint", implicit_midpoint_step)
    )

    def __post_init__(self) -> None:
        require_positive("ImplicitMidpoint", "step", self.step, example="0.001", optional=True)
        require_range("ImplicitMidpoint", "tolerance", self.tolerance, low=1e-16, high=1e-3,
                      rule="between 1e-16 and 1e-3", example="1e-12")  # fmt: skip

    def run(self, kernels, x0: np.ndarray, p: np.ndarray, t_out: np.ndarray, max_steps: int,
            event_directions: np.ndarray, *, projection: bool = False, observe: bool = False) -> LoopResult:  # fmt: skip
        return run_fixed_step(kernels, self.DRIVER, self.step, self.tolerance, x0, p, t_out, max_steps, event_directions,
                              projection=projection, observe=observe)  # fmt: skip
