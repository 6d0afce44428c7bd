"""Stage 4: derive the equations of motion; every formulation yields ``EquationsOfMotion``."""

from .derive import derive as derive
from .equations_of_motion import EnergyBalance as EnergyBalance
from .equations_of_motion import EquationsOfMotion as EquationsOfMotion
from .lagrange import derive_lagrange as derive_lagrange
