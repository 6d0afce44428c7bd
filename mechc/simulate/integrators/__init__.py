"""Time-stepping methods; each one's driver is source text pasted into the driver module, compiled once."""

from .base import AbstractIntegrator as AbstractIntegrator
from ._buffers import LoopResult as LoopResult
from .discrete_gradient import DiscreteGradient as DiscreteGradient
from .dopri5 import Dopri5 as Dopri5
from .implicit_midpoint import ImplicitMidpoint as ImplicitMidpoint
from .stormer_verlet import StormerVerlet as StormerVerlet
from .names import integrator_from_name as integrator_from_name
from .names import integrator_from_settings as integrator_from_settings
from .rk4 import RK4 as RK4

__all__ = ["AbstractIntegrator", "DiscreteGradient", "Dopri5", "ImplicitMidpoint", "StormerVerlet", "LoopResult", "RK4", "integrator_from_name", "integrator_from_settings"]
