"""The static compiled model: kernels plus state and parameter layout and defaults.

A ``CompiledModel`` never changes once built; the evolving state is a plain numpy
array handed to its kernels (``kernels``: the model's numba cfuncs, compiled on first
use, which the integrator drivers call; ``kernels.rhs(t, x, p, dx)`` from Python).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import ModuleType
from typing import Any

import numpy as np


@dataclass(frozen=True)
class CompiledModel:
    name: str
    module: ModuleType
    state_names: tuple[str, ...]
    parameter_names: tuple[str, ...]
    parameter_defaults: np.ndarray
    initial_state: np.ndarray
    observed_names: tuple[str, ...]
    event_names: tuple[str, ...]
    event_directions: np.ndarray
    settings: Any
    units: dict[str, str]
    source_text: str
    content_hash: str
    model: Any = field(repr=False, default=None)
    equations: Any = field(repr=False, default=None)
    kernels: Any = field(repr=False, default=None)  # ModelKernels(module) unless given

    def __post_init__(self) -> None:
        if self.kernels is None:
            from .native import ModelKernels

            object.__setattr__(self, "kernels", ModelKernels(self.module))

    @property
    def warnings(self) -> tuple[str, ...]:
        """Formatted warnings found while deriving (kept in the generated module for warm starts)."""
        return tuple(getattr(self.module, "WARNINGS", ()))

    @property
    def coordinate_names(self) -> tuple[str, ...]:
        return tuple(self.module.COORDINATE_NAMES)

    def parameters(self, overrides: dict[str, float] | None = None) -> np.ndarray:
        """The parameter vector with ``overrides`` applied (names checked by ``simulate``)."""
        values = self.parameter_defaults.copy()
        for name, value in (overrides or {}).items():
            values[self.parameter_names.index(name)] = float(value)
        return values

    def initial_state_at(self, p: np.ndarray) -> np.ndarray:
        """x(0) at the parameter vector ``p``: ``initial_state`` unless an initial value is an
        expression of parameters that ``p`` changes (``initial: pi/2 - alpha`` with ``alpha`` set)."""
        if self.model is None:
            return self.initial_state
        from .initial_state import has_attitude_expressions

        if not getattr(self.model, "initial_expressions", None) and not has_attitude_expressions(self.model):
            return self.initial_state
        p = np.asarray(p, dtype=np.float64)
        if np.array_equal(p, self.parameter_defaults):
            return self.initial_state
        from .initial_state import initial_state

        return initial_state(self.model, self.module, p)

    def simulate(self, **overrides):
        """Simulate this model; keyword arguments as ``mechc.simulate.simulate`` (parameters, duration, ...)."""
        from ..simulate import simulate

        return simulate(self, **overrides)

    def sweep(self, **arguments):
        """Run many simulations of this model; the rows as a pyarrow table (``mechc.sweep.api.sweep``)."""
        from ..sweep import sweep

        return sweep(self, **arguments)

    def __reduce__(self):
        """Pickled as the model text; rebuilt from the cache by content hash (``codegen/rebuild.py``)."""
        from .rebuild import reduce_compiled

        return reduce_compiled(self)

    def mass_matrix_at(self, x: np.ndarray | None = None, p: np.ndarray | None = None, t: float = 0.0) -> np.ndarray:
        """The mass matrix M(t, q, p) = ∂²T/∂q̇² at a state (0 x 0 for a formulation without one).

        Initial state and default parameters where omitted.
        """
        n = self.module.N_MASS
        out = np.zeros((n, n))
        x = self.initial_state if x is None else np.asarray(x, dtype=float)
        p = self.parameter_defaults if p is None else np.asarray(p, dtype=float)
        self.module.mass_matrix(float(t), x, p, out)
        return out
