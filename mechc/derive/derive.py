"""Choose the formulation for a system and derive its equations of motion."""

from __future__ import annotations

from ..system import MechanicalSystem
from .equations_of_motion import EquationsOfMotion
from .lagrange import derive_lagrange


def derive(system: MechanicalSystem, *, location=None) -> EquationsOfMotion:
    """Equations of motion of ``system``; ``location(loc)`` places errors in the model file."""
    if system.constraints:
        from .constrained_lagrange import derive_constrained_lagrange

        return derive_constrained_lagrange(system, location=location)
    return derive_lagrange(system, location=location)
