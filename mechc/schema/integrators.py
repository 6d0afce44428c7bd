"""The integrators a model may name: the one list behind the schema, the JSON Schema and the CLI help.

``mechc.simulate.integrators.names`` maps each name to its integrator class and refuses
to import when the two lists disagree, so a new integrator is added here and there, and
nowhere else. Plain data: ``mechc validate`` imports it without numpy or numba.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal


@dataclass(frozen=True)
class IntegratorEntry:
    """One integrator as the user sees it: its name, its kind, the settings it takes and what it is for."""

    name: str
    kind: str
    settings: tuple[str, ...]
    summary: str


_FIXED = ("fixed step", ("step",))
INTEGRATORS = (
    IntegratorEntry("rk4", *_FIXED, "classic Runge–Kutta 4, for fast fixed-step runs of any model"),
    IntegratorEntry("dopri5", "adaptive", ("rtol", "atol", "max_step"), "Dormand–Prince 5(4) with dense output, any model"),
    IntegratorEntry("implicit_midpoint", *_FIXED, "symplectic, order 2, Newton inside numba, any model"),
    IntegratorEntry("stormer_verlet", *_FIXED, "symplectic leapfrog, order 2, separable H = T(p) + V(q)"),
    IntegratorEntry("discrete_gradient", *_FIXED,
                    "average vector field, order 2, (port-)Hamiltonian models: discrete power balance"),  # fmt: skip
)
NAMES = tuple(entry.name for entry in INTEGRATORS)
DEFAULT = "dopri5"
IntegratorName = Literal[NAMES]  # type: ignore[valid-type]  (Literal of the names above, in order)


def schema_description() -> str:
    """The ``simulate.integrator`` field's description in the JSON Schema."""
    entries = (f"`{e.name}` ({e.kind}, {', '.join(f'`{s}`' for s in e.settings)}): {e.summary}" for e in INTEGRATORS)
    return f"The integrator (default `{DEFAULT}`): " + "; ".join(entries) + "."


def help_text() -> str:
    """The ``--integrator`` option's help in the CLI."""
    return "The integrator: " + ", ".join(f"{e.name} ({e.kind})" for e in INTEGRATORS) + f"; default {DEFAULT}."
