"""The dispatch table of formulations: each kind of ``schema.dynamics`` to its stage functions.

``build`` turns the validated model's spec into the symbolic system (``mechc.system``),
``derive`` turns that system into ``EquationsOfMotion`` (``mechc.derive``). The wrappers
(``legendre``, ``ida_pbc``) build their plant through this table and derive in their
own way; a new formulation (as the Newton–Euler vehicles) is a spec in ``schema.dynamics``
and a row here. Imports symengine: only the symbolic stages use this module.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .derive.derive import derive_lagrangian
from .derive.hamilton import derive_hamilton
from .derive.ida_pbc import derive_ida_pbc
from .derive.legendre import derive_legendre
from .derive.newton_euler import derive_newton_euler
from .derive.port_hamiltonian import derive_port_hamiltonian
from .system.build import (
    build_bodies_system,
    build_hamiltonian_system,
    build_ida_pbc_system,
    build_lagrangian_system,
    build_legendre_system,
    build_port_hamiltonian_system,
)
from .system.vehicle_system import build_vehicle_system


@dataclass(frozen=True)
class Formulation:
    """How one kind of dynamics goes through the symbolic stages."""

    build: Callable[[Any, Any], Any]  # (model, dynamics) -> MechanicalSystem | PortHamiltonianSystem
    derive: Callable[..., Any]  # (system, *, location) -> EquationsOfMotion


FORMULATIONS: dict[str, Formulation] = {
    "lagrangian": Formulation(build_lagrangian_system, derive_lagrangian),
    "bodies": Formulation(build_bodies_system, derive_lagrangian),
    "hamiltonian": Formulation(build_hamiltonian_system, derive_hamilton),
    "legendre": Formulation(build_legendre_system, derive_legendre),
    "port_hamiltonian": Formulation(build_port_hamiltonian_system, derive_port_hamiltonian),
    "ida_pbc": Formulation(build_ida_pbc_system, derive_ida_pbc),
    "vehicle": Formulation(build_vehicle_system, derive_newton_euler),
}
