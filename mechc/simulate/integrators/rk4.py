"""The classic fourth-order Runge–Kutta method with a fixed step (Hairer–Nørsett–Wanner I, II.1).

    k1 = f(t, x),  k2 = f(t + h/2, x + h/2 k1),  k3 = f(t + h/2, x + h/2 k2),  k4 = f(t + h, x + h k3)
    x(t + h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4)

The step is shortened where needed so that every output time is hit exactly; a
stop condition is located by bisection over a fresh RK4 step from the step's start.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import ModuleType
from typing import ClassVar, final

import numpy as np

from . import _rk4_loop
from ._buffers import LoopResult, allocate, loop_arguments, read_result
from ._events import SHARED_HELPERS, prefixed_names
from ._interruptible import run_interruptibly
from ..loop_source import njit_source
from ._validate import require_positive
from .base import AbstractIntegrator

LOOP_SOURCE = njit_source(*SHARED_HELPERS, rename=prefixed_names("rk4")) + "\n\n" + njit_source(
    _rk4_loop._rk4_step, _rk4_loop.rk4_loop
)


@final
@dataclass(frozen=True, kw_only=True)
class RK4(AbstractIntegrator):
    """Classic RK4 with step ``step``; ``None`` steps from one output time to the next."""

    step: float | None = None

    name: ClassVar[str] = "rk4"
    LOOP_SOURCE: ClassVar[str] = LOOP_SOURCE

    def __post_init__(self) -> None:
        require_positive("RK4", "step", self.step, example="0.001", optional=True)

    def step_for(self, t_out: np.ndarray) -> float:
        """The step used: ``step``, else the first output interval (any positive value when there is none)."""
        if self.step is not None:
            return float(self.step)
        if t_out.shape[0] > 1:
            return float(t_out[1] - t_out[0])
        return 1.0

    def run(
        self,
        module: ModuleType,
        x0: np.ndarray,
        p: np.ndarray,
        t_out: np.ndarray,
        max_steps: int,
        event_directions: np.ndarray,
        *,
        projection: bool = False,
    ) -> LoopResult:
        x0, p, t_out, event_dir = loop_arguments(x0, p, t_out, event_directions)
        xs, ts, info = allocate(t_out, x0.shape[0])
        run_interruptibly(module.rk4_loop, x0, p, t_out, self.step_for(t_out), int(max_steps), event_dir, xs, ts, info,
                          int(projection))  # fmt: skip
        return read_result(xs, ts, info)
