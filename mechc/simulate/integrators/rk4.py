"""The classic fourth-order Runge–Kutta method with a fixed step (Hairer–Nørsett–Wanner I, II.1).

    k1 = f(t, x),  k2 = f(t + h/2, x + h/2 k1),  k3 = f(t + h/2, x + h/2 k2),  k4 = f(t + h, x + h k3)
    x(t + h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4)

The step is shortened where needed so that every output time is hit exactly; a
stop condition is located by bisection over a fresh RK4 step from the step's start.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, final

import numpy as np

from ._buffers import LoopResult
from ..driver_source import DriverText
from ._fixed_step_driver import fixed_step_driver_source, run_fixed_step
from ._rk4_step import rk4_step
from ._validate import require_positive
from .base import AbstractIntegrator


@final
@dataclass(frozen=True, kw_only=True)
class RK4(AbstractIntegrator):
    """Classic RK4 with step ``step``; ``None`` steps from one output time to the next."""

    step: float | None = None

    name: ClassVar[str] = "rk4"
    DRIVER: ClassVar[str] = "rk4_driver"
    DRIVER_SOURCE = DriverText(lambda: fixed_step_driver_source("rk4", rk4_step, inline_step=True))

    def __post_init__(self) -> None:
        require_positive("RK4", "step", self.step, example="0.001", optional=True)

    def step_for(self, t_out: np.ndarray) -> float:
        """The step used: ``step``, else the first output interval (any positive value when there is none)."""
        if self.step is not None:
            return float(self.step)
        if t_out.shape[0] > 1:
            return float(t_out[1] - t_out[0])
        return 1.0

    def run(self, kernels, x0: np.ndarray, p: np.ndarray, t_out: np.ndarray, max_steps: int,
            event_directions: np.ndarray, *, projection: bool = False, observe: bool = False) -> LoopResult:  # fmt: skip
        return run_fixed_step(kernels, self.DRIVER, self.step_for(np.asarray(t_out, dtype=np.float64)), 0.0, x0, p,
                              t_out, max_steps, event_directions, projection=projection, observe=observe)  # fmt: skip
