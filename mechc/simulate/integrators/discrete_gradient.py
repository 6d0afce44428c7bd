"""The average-vector-field discrete gradient method for port-Hamiltonian systems.

    x' = x + h [S(x̄) ḡ + f(t + h/2, x̄)],   ḡ = ∫₀¹ ∇H(x + s(x' − x)) ds,   x̄ = (x + x')/2

(McLachlan, Quispel & Robidoux 1999; Celledoni et al. 2012). Since ḡ·(x' − x) =
H(x') − H(x), the discrete power balance H(x') − H(x) = h (ḡᵀf − ḡᵀRḡ) holds to the
Newton tolerance whenever the quadrature is exact: 3-point Gauss–Legendre, exact for H
polynomial of degree <= 6 along the step (otherwise its error is O(h⁶) per step). Order 2.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, final

import numpy as np

from ...errors import SimulationError
from ._buffers import LoopResult
from ..driver_source import DriverText
from ._fixed_step_driver import fixed_step_driver_source, run_fixed_step
from ._structure_steps import discrete_gradient_step
from ._validate import require_positive, require_range
from .base import AbstractIntegrator


@final
@dataclass(frozen=True, kw_only=True)
class DiscreteGradient(AbstractIntegrator):
    """AVF discrete gradient with step ``step`` (``None``: the output interval); Newton to ``tolerance``."""

    step: float | None = None
    tolerance: float = 1e-13

    name: ClassVar[str] = "discrete_gradient"
    DRIVER: ClassVar[str] = "discrete_gradient_driver"
    DRIVER_SOURCE = DriverText(
        lambda: fixed_step_driver_source("discrete_gradient", discrete_gradient_step)
    )

    def __post_init__(self) -> None:
        require_positive("DiscreteGradient", "step", self.step, example="0.001", optional=True)
        require_range("DiscreteGradient", "tolerance", self.tolerance, low=1e-16, high=1e-3,
                      rule="between 1e-16 and 1e-3", example="1e-12")  # fmt: skip

    def run(self, kernels, x0: np.ndarray, p: np.ndarray, t_out: np.ndarray, max_steps: int,
            event_directions: np.ndarray, *, projection: bool = False, observe: bool = False) -> LoopResult:  # fmt: skip
        if not getattr(kernels.module, "HAS_STRUCTURE", False):
            raise SimulationError(
                "discrete_gradient needs an explicit Hamiltonian structure (a `hamiltonian:` or `port_hamiltonian:` "
                "model); this model has none. Use --integrator implicit_midpoint."
            )
        return run_fixed_step(kernels, self.DRIVER, self.step, self.tolerance, x0, p, t_out, max_steps, event_directions,
                              projection=projection, observe=observe, structure=True)  # fmt: skip
