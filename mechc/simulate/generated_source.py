"""Everything ``mechc.simulate`` asks the code generator to paste into a generated module.

``loop_sources`` is the one list of pasted loops: the code generator uses it, and so
do hand-written test modules (through ``simulation_source``).
"""

from __future__ import annotations

from .integrators.names import registered_integrators
from .observe_source import OBSERVE_ALL_SOURCE


def loop_sources() -> str:
    """The time loop of every registered integrator, as one text (each function under ``LOOP_DECORATOR``).

    Paste it after the model's globals ``N_STATE``, ``N_EVENT``, ``rhs``, ``events`` and
    ``project`` (constraints; a no-op returning 0 without them), and the structure
    kernels the fixed-step loops reference; numba compiles only the loop that is called.
    """
    return "\n\n".join(cls.LOOP_SOURCE.strip("\n") for cls in registered_integrators()) + "\n"


def simulation_source() -> str:
    """``loop_sources()`` plus a jitted ``observe_all`` that loops a scalar ``observe``.

    For modules written by hand (tests), which have no generated numpy ``observe_all``.
    """
    return loop_sources() + "\n\n" + OBSERVE_ALL_SOURCE
