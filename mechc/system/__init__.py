"""Stage 3: the symbolic mechanical system."""

from .build import build_system as build_system
from .mechanical_system import MechanicalSystem as MechanicalSystem
from .mechanical_system import StopExpression as StopExpression
from .port_hamiltonian_system import IdaPbcTarget as IdaPbcTarget
from .port_hamiltonian_system import PortHamiltonianSystem as PortHamiltonianSystem
from .mechanical_system import ConstraintExpression as ConstraintExpression
