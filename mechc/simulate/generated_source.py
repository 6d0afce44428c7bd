"""Everything ``mechc.simulate`` asks the code generator to paste into a generated module."""

from __future__ import annotations

from .integrators import Dopri5, RK4
from .observe_source import OBSERVE_ALL_SOURCE


def simulation_source() -> str:
    """Every integrator's loop (``rk4_loop``, ``dopri5_loop``) and ``observe_all``, as one text.

    Paste it after the model's globals ``N_STATE``, ``N_EVENT``, ``N_OBSERVED``,
    ``rhs``, ``events``, ``observe`` and ``project`` (constraints; a no-op returning 0
    without them); each function is ``@njit(cache=True)``.
    """
    return "\n\n".join((RK4.LOOP_SOURCE, Dopri5.LOOP_SOURCE, OBSERVE_ALL_SOURCE))
