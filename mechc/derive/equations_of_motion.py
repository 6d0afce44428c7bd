"""The one output type of every formulation: equations of motion in mass-matrix form.

Lagrange, Hamilton, Newton–Euler and port-Hamiltonian derivations all produce an
:class:`EquationsOfMotion`; code generation consumes only this type.

The state ``x`` is split into rows given explicitly, ``ẋ_i = kinematic_rates[i]``
(for Lagrange: ``q̇ = q_dot``), and rows given implicitly by a linear system
``M(t, x, p) ẋ[dynamic_rows] = f(t, x, p)`` that the generated kernel solves at
run time (for Lagrange: ``M q̈ = f``, notes eq. 4.79). Nothing is inverted
symbolically.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class EnergyBalance:
    """What the power balance dH/dt = supplied + explicit_time (notes eqs. 4.161–4.162) needs.

    ``supplied`` is q̇ᵀQ′, the power of the non-conservative forces; ``explicit_time`` is
    ∂H/∂t = −∂L/∂t; ``gradient`` is ∂H/∂x along the state, ``time_derivative`` is ∂H/∂t.
    The residual dH/dt − (supplied + explicit_time), with dH/dt = ∂H/∂x·ẋ + ∂H/∂t, is
    identically zero for correctly derived equations.
    """

    supplied: Any
    explicit_time: Any
    gradient: tuple[Any, ...]
    time_derivative: Any


@dataclass(frozen=True)
class EquationsOfMotion:
    """``ẋ[kinematic_rows] = kinematic_rates`` and ``M ẋ[dynamic_rows] = forcing``."""

    formulation: str
    name: str
    time: Any
    state: tuple[Any, ...]
    state_names: tuple[str, ...]
    coordinate_names: tuple[str, ...]
    parameters: tuple[Any, ...]
    parameter_names: tuple[str, ...]
    kinematic_rows: tuple[int, ...]
    kinematic_rates: tuple[Any, ...]
    dynamic_rows: tuple[int, ...]
    mass_matrix: tuple[tuple[Any, ...], ...]
    forcing: tuple[Any, ...]
    kinetic: Any
    potential: Any
    hamiltonian: Any
    energy_balance: EnergyBalance
    inputs: dict[str, Any]
    outputs: dict[str, Any]
    stop_conditions: tuple[Any, ...]

    @property
    def energy(self) -> Any:
        """Total energy E = T + V."""
        return self.kinetic + self.potential

    @property
    def degrees_of_freedom(self) -> int:
        return len(self.dynamic_rows)

    def observed(self) -> dict[str, Any]:
        """Every logged quantity but the power residual (which needs ẋ): name -> expression."""
        quantities = {
            "T": self.kinetic,
            "V": self.potential,
            "E": self.energy,
            "H": self.hamiltonian,
            "power": self.energy_balance.supplied,
        }
        quantities.update(self.inputs)
        quantities.update(self.outputs)
        return quantities
