"""Dormand–Prince 5(4): adaptive, FSAL, with dense output (Hairer–Nørsett–Wanner I, II.5, Table 5.2).

Each step advances with the 5th-order solution and estimates its error with the
embedded 4th-order one; the step is accepted when the RMS of the estimate scaled
by ``atol + rtol max(|x|, |x_new|)`` is at most 1 (HNW I, eq. 4.11). Output times
and stop conditions between steps use the 4th-order continuous extension
(HNW I, II.6, "Dense output"), so output times do not shorten the steps; stop conditions
are also checked at 1/4, 1/2 and 3/4 of each step, so a step spanning two zero crossings
stops at the first. ``max_step`` bounds the step where even that is too coarse.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, final

import numpy as np

from . import _dopri5_dense_output, _dopri5_driver, _dopri5_step
from ..driver_source import DriverText, njit_source
from ._buffers import LoopResult, allocate, loop_arguments, model_kernels, read_result
from ._validate import require_positive, require_range
from .base import AbstractIntegrator


@final
@dataclass(frozen=True, kw_only=True)
class Dopri5(AbstractIntegrator):
    """Adaptive Dormand–Prince 5(4) with PI step-size control.

    ``first_step=None`` chooses the first step from the problem (HNW I, II.4);
    ``max_step=None`` allows steps up to the whole duration. The new step is
    ``h * safety * err**-(0.2 - 0.75 beta) * err_old**beta``, kept within
    ``[min_factor, max_factor] * h``; ``beta=0`` gives the standard controller.
    """

    rtol: float = 1e-8
    atol: float = 1e-10
    first_step: float | None = None
    max_step: float | None = None
    safety: float = 0.9
    min_factor: float = 0.2
    max_factor: float = 10.0
    beta: float = 0.04

    name: ClassVar[str] = "dopri5"
    DRIVER: ClassVar[str] = "dopri5_driver"
    DRIVER_SOURCE = DriverText(lambda: njit_source(
        _dopri5_step._dopri5_initial_step,
        _dopri5_step._dopri5_stages,
        _dopri5_step._dopri5_error,
        _dopri5_dense_output._dopri5_dense_coefficients,
        _dopri5_dense_output._dopri5_dense,
        _dopri5_dense_output._dopri5_crossing,
        _dopri5_driver.dopri5_driver,
    ))

    def __post_init__(self) -> None:
        require_positive("Dopri5", "rtol", self.rtol, example="1e-8")
        require_positive("Dopri5", "atol", self.atol, example="1e-10")
        require_positive("Dopri5", "first_step", self.first_step, example="1e-3", optional=True)
        require_positive("Dopri5", "max_step", self.max_step, example="0.1", optional=True)
        require_range("Dopri5", "safety", self.safety, low=1e-3, high=1.0, rule="in (0, 1]", example="0.9")
        require_range("Dopri5", "min_factor", self.min_factor, low=1e-3, high=1.0, rule="in (0, 1]", example="0.2")
        require_range(
            "Dopri5", "max_factor", self.max_factor, low=1.0, high=1e3, rule="between 1 and 1000", example="10.0"
        )
        require_range("Dopri5", "beta", self.beta, low=0.0, high=0.2, rule="between 0 and 0.2", example="0.04")

    def controller(self, t_out: np.ndarray) -> np.ndarray:
        """``[safety, min_factor, max_factor, max_step, beta]`` as passed to ``dopri5_driver``."""
        span = float(abs(t_out[-1] - t_out[0])) or 1.0
        max_step = float(self.max_step) if self.max_step is not None else span
        return np.array([self.safety, self.min_factor, self.max_factor, max_step, self.beta], dtype=np.float64)

    def run(
        self,
        kernels,
        x0: np.ndarray,
        p: np.ndarray,
        t_out: np.ndarray,
        max_steps: int,
        event_directions: np.ndarray,
        *,
        projection: bool = False,
        observe: bool = False,
    ) -> LoopResult:
        from ..driver_module import run_driver

        x0, p, t_out, event_dir = loop_arguments(x0, p, t_out, event_directions)
        xs, ts, obs, info = allocate(t_out, x0.shape[0], kernels.n_observed if observe else 0)
        h0 = float(self.first_step) if self.first_step is not None else 0.0
        (rhs, events, project, _, _, observed), projection = model_kernels(kernels, projection=projection, observe=observe)
        work = np.zeros(_dopri5_driver.dopri5_workspace(x0.shape[0], kernels.n_rates, event_dir.shape[0]))
        run_driver(self.DRIVER, rhs, events, project, observed, x0, p, t_out, float(self.rtol), float(self.atol), h0,
                   int(max_steps), event_dir, xs, ts, obs, info, self.controller(t_out), projection, kernels.n_rates,
                   work, np.zeros((5, x0.shape[0])))  # fmt: skip
        return read_result(xs, ts, obs, info)
