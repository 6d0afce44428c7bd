"""The integrator interface: what ``simulate`` needs from any time-stepping method."""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from ._buffers import LoopResult


class AbstractIntegrator(ABC):
    """A time-stepping method whose whole loop runs in one call of a driver compiled for every model.

    Concrete integrators are frozen keyword-only dataclasses with the class attributes
    ``DRIVER`` (the driver's name in the driver module) and ``DRIVER_SOURCE`` (its text,
    pasted into the driver module, ``mechc.simulate.driver_module``).
    """

    @property
    @abstractmethod
    def name(self) -> str:
        """The name used at the edges (YAML ``integrator:``, CLI ``--integrator``)."""

    @abstractmethod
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
        """Integrate from ``t_out[0]`` with state ``x0``; rows at ``t_out`` plus a final row if ended early.

        ``kernels`` is the model's :class:`~mechc.codegen.native.ModelKernels`. ``projection``:
        move the state back onto the model's constraints after every step. ``observe``: also
        evaluate the observed quantities at every stored row (``LoopResult.observed``).
        """
