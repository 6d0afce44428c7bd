"""What a written file records about its run, shared by the Parquet and rerun writers."""

from __future__ import annotations

from typing import Any

from ..simulate.trajectory import Trajectory


def integrator_name(integrator: Any) -> str:
    """``"rk4"`` for ``RK4(step=...)``, the string itself for a string, the class name otherwise."""
    if isinstance(integrator, str):
        return integrator
    name = getattr(integrator, "name", None)
    if isinstance(name, str) and name:
        return name
    return type(integrator).__name__.lower()


def mechc_version(trajectory: Trajectory) -> str:
    """The version that ran the simulation, or the one writing the file when not recorded."""
    if trajectory.mechc_version:
        return trajectory.mechc_version
    from .. import __version__

    return __version__


def run_summary(trajectory: Trajectory) -> dict[str, str | float | int]:
    """Model name, integrator, version and how the run ended, as plain scalars."""
    return {
        "name": trajectory.model_name,
        "integrator": integrator_name(trajectory.integrator),
        "integrator_settings": repr(trajectory.integrator),
        "mechc_version": mechc_version(trajectory),
        "outcome": trajectory.outcome.name,
        "outcome_message": trajectory.message,
        "outcome_time": float(trajectory.outcome_time),
        "steps": int(trajectory.steps),
        "rejected_steps": int(trajectory.rejected_steps),
    }
