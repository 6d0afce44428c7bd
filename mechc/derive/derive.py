"""Derive the equations of motion of a system by the derivation of its dynamics kind."""

from __future__ import annotations

from ..system import MechanicalSystem, PortHamiltonianSystem
from .equations_of_motion import EquationsOfMotion
from .lagrange import derive_lagrange


def derive(system: MechanicalSystem | PortHamiltonianSystem, *, location=None) -> EquationsOfMotion:
    """Equations of motion of ``system`` (``mechc.formulations.FORMULATIONS`` by ``system.dynamics.kind``);
    ``location(loc)`` places errors in the model file."""
    from ..formulations import FORMULATIONS

    return FORMULATIONS[system.dynamics.kind].derive(system, location=location)


def derive_lagrangian(system: MechanicalSystem, *, location=None) -> EquationsOfMotion:
    """Lagrange's equations (4.79), with multipliers (4.87) when the system has constraints."""
    if system.constraints:
        from .constrained_lagrange import derive_constrained_lagrange

        return derive_constrained_lagrange(system, location=location)
    return derive_lagrange(system, location=location)
