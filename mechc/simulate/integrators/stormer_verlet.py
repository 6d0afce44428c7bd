"""Störmer–Verlet (leapfrog) for a separable H = T(p) + V(q): explicit, symplectic, order 2 (GNI I.1.4).

    p½ = p + h/2 ṗ(q),   q' = q + h q̇(p½),   p' = p½ + h/2 ṗ(q')

Uses only ``rhs``: for a separable H, q̇ depends on p alone and ṗ on q alone, which
the derivation records as ``SEPARABLE``; other models are refused.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, final

import numpy as np

from ...errors import SimulationError
from ._buffers import LoopResult
from ..driver_source import DriverText
from ._fixed_step_driver import fixed_step_driver_source, run_fixed_step
from ._structure_steps import stormer_verlet_step
from ._validate import require_positive
from .base import AbstractIntegrator


@final
@dataclass(frozen=True, kw_only=True)
class StormerVerlet(AbstractIntegrator):
    """Störmer–Verlet with step ``step`` (``None``: the output interval)."""

    step: float | None = None

    name: ClassVar[str] = "stormer_verlet"
    DRIVER: ClassVar[str] = "stormer_verlet_driver"
    DRIVER_SOURCE = DriverText(
        lambda: fixed_step_driver_source("stormer_verlet", stormer_verlet_step, inline_step=True)
    )

    def __post_init__(self) -> None:
        require_positive("StormerVerlet", "step", self.step, example="0.001", optional=True)

    def run(self, kernels, x0: np.ndarray, p: np.ndarray, t_out: np.ndarray, max_steps: int,
            event_directions: np.ndarray, *, projection: bool = False, observe: bool = False) -> LoopResult:  # fmt: skip
        if not getattr(kernels.module, "SEPARABLE", False):
            raise SimulationError(
                "stormer_verlet needs a Hamiltonian model with separable H = T(p) + V(q) (q_dot free of q, p_dot free "
                "of p); this model is not. Use --integrator implicit_midpoint."
            )
        return run_fixed_step(kernels, self.DRIVER, self.step, 0.0, x0, p, t_out, max_steps, event_directions,
                              projection=projection, observe=observe)  # fmt: skip
