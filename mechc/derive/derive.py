"""Choose the formulation for a system and derive its equations of motion."""

from __future__ import annotations

from ..system import MechanicalSystem, PortHamiltonianSystem
from .equations_of_motion import EquationsOfMotion
from .lagrange import derive_lagrange


def derive(system: MechanicalSystem | PortHamiltonianSystem, *, location=None) -> EquationsOfMotion:
    """Equations of motion of ``system``; ``location(loc)`` places errors in the model file."""
    if isinstance(system, PortHamiltonianSystem):
        from .hamilton import derive_hamilton
        from .port_hamiltonian import derive_port_hamiltonian

        derivation = derive_hamilton if system.kind == "hamiltonian" else derive_port_hamiltonian
        return derivation(system, location=location)
    if system.formulation == "hamiltonian" or system.controller is not None:
        from .legendre import derive_controlled_or_legendre

        return derive_controlled_or_legendre(system, location=location)
    if system.constraints:
        from .constrained_lagrange import derive_constrained_lagrange

        return derive_constrained_lagrange(system, location=location)
    return derive_lagrange(system, location=location)
