"""Integrator names at the edges (YAML ``integrator: rk4``, CLI ``--integrator``) to objects.

The names are those of ``mechc.schema.integrators`` (the one list behind the schema and the CLI help).
"""

from __future__ import annotations

import difflib
from dataclasses import fields
from typing import Any

from ...errors import SimulationError
from ...schema.integrators import DEFAULT, NAMES
from .base import AbstractIntegrator
from .dopri5 import Dopri5
from .discrete_gradient import DiscreteGradient
from .implicit_midpoint import ImplicitMidpoint
from .rk4 import RK4
from .stormer_verlet import StormerVerlet

_CLASSES = (RK4, Dopri5, ImplicitMidpoint, StormerVerlet, DiscreteGradient)
_BY_NAME: dict[str, type[AbstractIntegrator]] = {cls.name: cls for cls in _CLASSES}
if tuple(_BY_NAME) != NAMES:  # the schema's list (mechc/schema/integrators.py) and the classes must agree
    raise ImportError(f"integrator classes {tuple(_BY_NAME)} differ from the schema's integrators {NAMES}")


def registered_integrators() -> tuple[type[AbstractIntegrator], ...]:
    """Every integrator, in registration order (their drivers are pasted into the driver module)."""
    return tuple(_BY_NAME.values())


def integrator_from_name(name: str, **settings: Any) -> AbstractIntegrator:
    """``integrator_from_name("dopri5", rtol=1e-6)`` -> ``Dopri5(rtol=1e-6)``; ``None`` settings keep the defaults."""
    cls = _class_for(name)
    accepted = {f.name for f in fields(cls)}
    unknown = sorted(set(settings) - accepted)
    if unknown:
        raise SimulationError(
            f"integrator `{name}` takes the settings {', '.join(sorted(accepted))}; got {', '.join(unknown)}. "
            f"Remove {unknown[0]}=... or choose another integrator."
        )
    return cls(**{key: value for key, value in settings.items() if value is not None})


def integrator_from_settings(settings: Any, name: str | None = None) -> AbstractIntegrator:
    """The integrator a model's ``simulation:`` settings ask for (``name`` overrides their ``integrator``).

    Only the settings that integrator takes are used, so a model's ``step`` does not
    disturb ``--integrator dopri5``, nor its ``rtol`` an RK4 run.
    """
    name = name if name is not None else (getattr(settings, "integrator", None) or DEFAULT)
    cls = _class_for(name)
    chosen = {f.name: getattr(settings, f.name, None) for f in fields(cls)}
    return integrator_from_name(name, **chosen)


def _class_for(name: str) -> type[AbstractIntegrator]:
    key = str(name).strip().lower()
    if key in _BY_NAME:
        return _BY_NAME[key]
    known = ", ".join(f"`{n}`" for n in _BY_NAME)
    close = difflib.get_close_matches(key, list(_BY_NAME), n=1)
    hint = f" Did you mean `{close[0]}`?" if close else ""
    raise SimulationError(f"unknown integrator `{name}`; the integrators are {known}.{hint}")
