"""The initial momenta of a Legendre-transformed model from the run's parameters and (q0, q̇0).

A ``lagrangian`` model with ``formulation: hamiltonian`` is integrated in x = (q, p), but
its file gives q0 and q̇0. The momenta are p0 = ∂L/∂q̇ = M(q0) q̇0 + p₀(q0) (notes eq.
4.142), which depend on the parameters: they are computed per run, with the overridden
parameters, coordinates and rates (``<q>_dot``; those written as expressions of the
parameters evaluated at the run's parameters), by the generated ``initial_momenta`` kernel. An explicit ``p_<q>`` still sets the momentum itself (and excludes ``<q>_dot``).
"""

from __future__ import annotations

from collections.abc import Mapping
from types import SimpleNamespace
from typing import Any

import numpy as np

from ..codegen.initial_state import initial_values
from ..errors import SimulationError
from ..schema.dynamics import LegendreTransform, simulated_plant
from ..schema.names import rate_name


def is_legendre(compiled: Any) -> bool:
    """Whether ``compiled`` is a Lagrangian model simulated in (q, p) by the Legendre transform."""
    model = getattr(compiled, "model", None)  # simulate() takes any object with the CompiledModel layout
    return model is not None and isinstance(simulated_plant(model.dynamics), LegendreTransform)


def legendre_rate_names(compiled: Any) -> tuple[str, ...]:
    """``<q>_dot`` of each coordinate when they set the initial momenta, else ()."""
    return tuple(rate_name(q) for q in compiled.model.coordinates) if is_legendre(compiled) else ()


def legendre_initial_state(compiled: Any, override: Any, p: np.ndarray, by_name) -> np.ndarray | None:
    """x0 = (q0, M(q0) q̇0 + p₀(q0)) at the parameters ``p``; None when ``compiled`` is not a Legendre model.

    ``by_name(defaults, rest)`` applies the remaining overrides (coordinates, explicit
    momenta) and reports unknown names, as for every other model.
    """
    if not is_legendre(compiled) or (override is not None and not isinstance(override, Mapping)):
        return None
    coordinates = compiled.model.coordinates
    n = len(coordinates)
    override = dict(override or {})
    rate_names = [rate_name(q) for q in coordinates]
    rates = {name: override.pop(name) for name in rate_names if name in override}
    for q, name in zip(coordinates, compiled.state_names[n:]):
        if rate_name(q) in rates and name in override:
            raise SimulationError(
                f"initial state: give `{rate_name(q)}` or the momentum `{name}`, not both "
                f"(p0 = M(q0) q̇0 is computed from the rates)."
            )
    defaults = initial_values(compiled.model, p)  # expressions of the parameters evaluated at p
    q0 = [float(override.get(q, defaults[q])) for q in coordinates]
    qd0 = [float(rates.get(name, defaults[name])) for name in rate_names]
    momenta = np.zeros(n)
    compiled.module.initial_momenta(0.0, np.array(q0 + qd0, dtype=np.float64), np.asarray(p, dtype=np.float64),
                                    momenta)  # fmt: skip
    defaults = SimpleNamespace(state_names=compiled.state_names, initial_state=np.array(q0 + list(momenta)))
    return by_name(defaults, override)
