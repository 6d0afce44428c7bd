"""Stage ``mechc.simulate``: integrators, stop conditions and outcomes -> :class:`Trajectory`.

Nothing here imports numba until a run starts: the drivers live in the driver module
(``mechc.simulate.driver_module``, compiled once for every model), whose source the
integrators provide as text, and they call the model's kernels (``compiled.kernels``).
"""

from .integrators import AbstractIntegrator as AbstractIntegrator
from .integrators import DiscreteGradient as DiscreteGradient
from .integrators import Dopri5 as Dopri5
from .integrators import ImplicitMidpoint as ImplicitMidpoint
from .integrators import StormerVerlet as StormerVerlet
from .integrators import RK4 as RK4
from .integrators import integrator_from_name as integrator_from_name
from .outcome import Outcome as Outcome
from .run import output_times as output_times
from .run import simulate as simulate
from .trajectory import Trajectory as Trajectory

__all__ = [
    "AbstractIntegrator",
    "DiscreteGradient",
    "Dopri5",
    "ImplicitMidpoint",
    "StormerVerlet",
    "Outcome",
    "RK4",
    "Trajectory",
    "integrator_from_name",
    "output_times",
    "simulate",
]
