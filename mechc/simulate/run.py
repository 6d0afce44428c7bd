"""``simulate``: one compiled model, parameters and settings in, a :class:`Trajectory` out."""

from __future__ import annotations

import difflib
import math
import time
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from .. import __version__
from ..check import check_run_start
from ..errors import SimulationError
from .initial_constraints import constrained_initial_state
from .legendre_initial_state import legendre_initial_state
from .integrators import AbstractIntegrator, LoopResult, integrator_from_settings
from .outcome import Outcome, max_steps_advice
from .run_size import check_run_size, output_rows
from .trajectory import Trajectory

DEFAULT_MAX_STEPS = 1_000_000  # ~1 s of RK4 on a small model; a runaway adaptive run stops here
_DIVIDES_RTOL = 1e-9  # dt "divides" duration when duration/dt is this close to an integer
_INT64_MAX = 2**63 - 1  # the loops count steps in int64


def simulate(
    compiled: Any,
    *,
    parameters: Mapping[str, float] | None = None,
    duration: float | None = None,
    dt: float | None = None,
    integrator: AbstractIntegrator | str | None = None,
    max_steps: int | None = None,
    initial_state: Mapping[str, float] | Sequence[float] | None = None,
    constraint_projection: bool | None = None,
    project_initial: bool | None = None,
    max_memory: int | float | None = None,
    observe: bool = True,
) -> Trajectory:
    """Integrate ``compiled`` from t = 0; arguments left as ``None`` come from the model's settings.

    Changing ``parameters`` never recompiles: they are the array ``p`` of the kernels.
    ``constraint_projection`` moves the state back onto the constraints after every step;
    ``project_initial`` projects an initial state that violates them (else it is an error).
    Neither recompiles: both are arguments of the compiled loops. A run whose rows would
    need more than ``max_memory`` bytes (default 2 GiB, see :mod:`.run_size`) is refused
    before anything is allocated. Ctrl-C during the run ends it with ``Outcome.interrupted``
    and the rows computed so far. ``observe=False`` stores the states only (no energies,
    outputs ...: ``observed_names`` is empty); the states are the same bit for bit, and a
    run that logs every step costs about a third (measured: the double pendulum at RK4 1 ms,
    0.78 -> 0.26 µs per step), which a sweep whose summaries read only states uses.
    """
    settings = compiled.settings
    duration = _positive("duration", duration if duration is not None else getattr(settings, "duration", None))
    dt = _positive("dt", dt if dt is not None else getattr(settings, "dt", None))
    max_steps = max_steps if max_steps is not None else getattr(settings, "max_steps", None) or DEFAULT_MAX_STEPS
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) or not 1 <= max_steps <= _INT64_MAX:
        raise SimulationError(
            f"max_steps must be a whole number from 1 to {_INT64_MAX} (int64); got {max_steps!r}. "
            "Use e.g. max_steps=1000000."
        )
    if not isinstance(integrator, AbstractIntegrator):
        integrator = integrator_from_settings(settings, integrator)
    values = _parameter_values(compiled, parameters or {})
    p = np.array(list(values.values()), dtype=np.float64)
    x0 = legendre_initial_state(compiled, initial_state, p, _initial_state)  # p0 = M(q0) q̇0 at these p
    x0 = _initial_state(compiled, initial_state, p) if x0 is None else x0
    projection = bool(constraint_projection if constraint_projection is not None
                      else getattr(settings, "constraint_projection", False) or _has_attitudes(compiled))  # fmt: skip
    project_initial = bool(project_initial if project_initial is not None else getattr(settings, "project_initial", False))
    x0, notes = constrained_initial_state(compiled, x0, p, project=project_initial)
    check_run_start(compiled, p, x0)  # bodies' mass properties, Euler-angle start: at this run's numbers
    observed_names = tuple(compiled.observed_names) if observe else ()
    check_run_size(duration, dt, len(compiled.state_names), len(observed_names), max_memory)
    t_out = output_times(duration, dt)
    directions = np.asarray(tuple(compiled.event_directions), dtype=np.int64)

    started = time.perf_counter()
    result = integrator.run(compiled.kernels, x0, p, t_out, int(max_steps), directions, projection=projection,
                            observe=bool(observe))  # fmt: skip
    wall_time = time.perf_counter() - started

    outcome = Outcome.from_code(result.status)
    return Trajectory(
        model_name=compiled.name,
        times=result.times,
        states=result.states,
        observed=result.observed,
        state_names=tuple(compiled.state_names),
        observed_names=observed_names,
        parameters=values,
        integrator=integrator,
        outcome=outcome,
        outcome_time=result.t_stop,
        outcome_detail=_detail(outcome, result, compiled, int(max_steps), integrator.name),
        steps=result.steps,
        rejected_steps=result.rejected_steps,
        wall_time=wall_time,
        units=dict(compiled.units or {}),
        source_text=compiled.source_text or "",
        mechc_version=__version__,
        notes=notes,
    )


def output_times(duration: float, dt: float) -> np.ndarray:
    """0, dt, 2 dt, ... up to ``duration``, always ending exactly at ``duration``."""
    output_rows(duration, dt)  # refuses a duration/dt that overflows
    intervals = duration / dt
    whole = round(intervals)
    if whole >= 1 and abs(intervals - whole) <= _DIVIDES_RTOL * intervals:
        return np.linspace(0.0, duration, whole + 1)
    times = np.arange(0.0, duration, dt)
    return np.append(times[times < duration], duration)


def _positive(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        raise SimulationError(
            f"`{name}` must be a positive finite number of seconds; got {name}={value!r}. "
            f"Set it in the model's `simulation:` block or pass {name}=... to simulate."
        )
    return float(value)


def _by_name(names: Sequence[str], values: Any) -> dict[str, float]:
    """Defaults given as a mapping or as a sequence in ``names`` order, as a dict in ``names`` order."""
    if isinstance(values, Mapping):
        return {name: float(values[name]) for name in names}
    return {name: float(value) for name, value in zip(names, values, strict=True)}


def _parameter_values(compiled: Any, overrides: Mapping[str, float]) -> dict[str, float]:
    names = tuple(compiled.parameter_names)
    values = _by_name(names, compiled.parameter_defaults)
    for name, value in overrides.items():
        if name not in values:
            raise SimulationError(f"unknown parameter `{name}`;{_did_you_mean(name, names, 'parameters')}")
        values[name] = _finite("parameter", name, value)
    return values


def _initial_state(compiled: Any, override: Mapping[str, float] | Sequence[float] | None,
                   p: np.ndarray | None = None) -> np.ndarray:  # fmt: skip
    """x0: the model's initial state at the parameters ``p`` (its initial values may be
    expressions of them), with ``override`` applied."""
    names = tuple(compiled.state_names)
    at_p = getattr(compiled, "initial_state_at", None)
    values = _by_name(names, at_p(p) if at_p is not None and p is not None else compiled.initial_state)
    if isinstance(override, Mapping) and "qw" in values and {"phi", "theta", "psi"} & override.keys():
        override = _with_quaternion_attitude(values, override)
    if isinstance(override, Mapping):
        for name, value in override.items():
            if name not in values:
                raise SimulationError(f"unknown state variable `{name}`;{_did_you_mean(name, names, 'state variables')}")
            values[name] = _finite("initial state", name, value)
    elif override is not None:
        given = list(override)
        if len(given) != len(names):
            raise SimulationError(
                f"initial_state needs {len(names)} values ({', '.join(names)}); got {len(given)}. "
                f"Pass a full list or a mapping such as {{'{names[0]}': 0.1}}."
            )
        values = {name: _finite("initial state", name, value) for name, value in zip(names, given)}
    return np.array(list(values.values()), dtype=np.float64)


def _finite(kind: str, name: str, value: Any) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not math.isfinite(number):
        raise SimulationError(f"{kind} `{name}` must be a finite number; got {value!r}. Pass e.g. {{'{name}': 1.0}}.")
    return number


def _did_you_mean(name: str, known: Sequence[str], what: str) -> str:
    close = difflib.get_close_matches(name, list(known), n=1)
    hint = f" did you mean `{close[0]}`?" if close else ""
    listed = ", ".join(f"`{k}`" for k in known) or "none"
    return f"{hint} The {what} are: {listed}."


def _detail(outcome: Outcome, result: LoopResult, compiled: Any, max_steps: int, integrator_name: str) -> str:
    if outcome is Outcome.stop_condition and 0 <= result.event_index < len(compiled.event_names):
        return f"stop condition `{compiled.event_names[result.event_index]}`"
    if outcome is Outcome.non_finite_state and 0 <= result.bad_variable_index < len(compiled.state_names):
        return f"variable `{compiled.state_names[result.bad_variable_index]}` became NaN, infinite or beyond ±1e150"
    if outcome is Outcome.max_steps_reached:
        steps = result.steps + result.rejected_steps
        return f"after {steps} steps (max_steps={max_steps}); {max_steps_advice(integrator_name)}"
    if outcome is Outcome.step_size_underflow:
        return f"at step size {result.last_step:.3g}"
    return ""


def _has_attitudes(compiled) -> bool:
    """Quaternion attitudes are projected onto |q| = 1 after every step unless the run says otherwise
    (``constraint_projection=False``, ``--no-project``); models with them have no other invariants."""
    return any(name.endswith("_attitude") for name in getattr(compiled.module, "POSITION_ROW_NAMES", ()))
def _with_quaternion_attitude(values: dict[str, float], override: Mapping[str, float]) -> dict[str, float]:
    """A vehicle's quaternion state from ZYX angles given by name (eq. 2.64); the angles not given are kept."""
    import math

    from ..kinematics.quaternion import from_zyx

    w, x, y, z = (values[c] for c in ("qw", "qx", "qy", "qz"))
    angles = {"phi": math.atan2(2 * (y * z + w * x), 1 - 2 * (x * x + y * y)),
              "theta": math.asin(max(-1.0, min(1.0, -2 * (x * z - w * y)))),
              "psi": math.atan2(2 * (x * y + w * z), 1 - 2 * (y * y + z * z))}  # fmt: skip
    rest = dict(override)
    for name in angles:
        if name in rest:
            angles[name] = _finite("initial state", name, rest.pop(name))
    rest.update(zip(("qw", "qx", "qy", "qz"), from_zyx(angles["phi"], angles["theta"], angles["psi"])))
    return rest
