"""The integrator interface: what ``simulate`` needs from any time-stepping method."""

from __future__ import annotations

from abc import ABC, abstractmethod
from types import ModuleType

import numpy as np

from ._buffers import LoopResult


class AbstractIntegrator(ABC):
    """A time-stepping method whose whole loop runs in one jitted call of a generated module.

    Concrete integrators are frozen keyword-only dataclasses with a class attribute
    ``LOOP_SOURCE`` (the loop's source text, pasted into generated modules by codegen).
    """

    @property
    @abstractmethod
    def name(self) -> str:
        """The name used at the edges (YAML ``integrator:``, CLI ``--integrator``)."""

    @abstractmethod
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
        """Integrate from ``t_out[0]`` with state ``x0``; rows at ``t_out`` plus a final row if ended early.

        ``projection``: move the state back onto the model's constraints after every step.
        """
