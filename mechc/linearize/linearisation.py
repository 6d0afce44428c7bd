"""``linearize(compiled, ...)``: the exact linear model of a compiled model at an operating point."""

from __future__ import annotations

import numpy as np

from ..errors import Diagnostic, ModelError
from . import attitude_error
from .independent import tangent_basis
from .inputs import input_parameter
from .jacobian_module import jacobian_kernel
from .linear_model import LinearModel


def extended_parameters(compiled, kernel, parameters=None) -> np.ndarray:
    """The model's parameter vector (defaults, overridden by name) followed by zero input perturbations."""
    p = np.array(compiled.parameter_defaults, dtype=np.float64)
    for name, value in (parameters or {}).items():
        if name not in compiled.parameter_names:
            raise ModelError([Diagnostic(f"unknown parameter `{name}`", None,
                                         hint=f"the parameters are {', '.join(compiled.parameter_names)}")])  # fmt: skip
        p[compiled.parameter_names.index(name)] = float(value)
    extra = len(kernel.parameter_names) - len(p)
    return np.concatenate([p, np.zeros(extra)])


def evaluate(kernel, t: float, x: np.ndarray, p: np.ndarray, groups=None):
    """(rows, Jacobian) at (t, x, p); a located error when the solve is singular there."""
    code, value, jacobian = kernel.evaluate(t, x, p, groups)
    if code != 0:
        what = "the mass matrix is not positive definite" if code == 5 else "the constraints are singular"
        raise ModelError([Diagnostic(f"cannot linearise at this point: {what} (code {code})", None,
                                     hint="choose an operating point where the equations of motion are regular")])  # fmt: skip
    computed = [c for name, lo, hi in kernel.module.GROUPS for c in range(lo, hi) if groups is None or name in groups]
    if not (np.all(np.isfinite(value)) and np.all(np.isfinite(jacobian[:, computed]))):
        raise ModelError([Diagnostic("cannot linearise at this point: the equations are not finite there", None,
                                     hint="choose an operating point inside the domain of the model's functions")])  # fmt: skip
    return value, jacobian


def linearize(compiled, *, x=None, t: float = 0.0, parameters=None, cache_dir=None, kernel=None,
              equilibrium: float | None = None) -> LinearModel:  # fmt: skip
    """A, B, C, D of ``compiled`` at state ``x`` (default: the initial state), time ``t`` and ``parameters``.

    Inputs u are the model's ``inputs:`` (perturbed additively); outputs y its ``outputs:``.
    A constrained model is linearised in independent states (``independent.py``).
    ``equilibrium``: a tolerance; the point must then be an equilibrium, |ẋ_i| ≤ tolerance · max(1, |x|),
    or a located error names the largest state derivative.
    """
    kernel = kernel or jacobian_kernel(compiled.model, cache_dir=cache_dir)
    module = kernel.module
    p = extended_parameters(compiled, kernel, parameters)
    n_model_param = len(compiled.parameter_names)
    if x is None:
        x = compiled.initial_state_at(p[:n_model_param])
    x = np.array(x, dtype=np.float64).reshape(-1)
    value, J = evaluate(kernel, t, x, p)
    n, n_out = module.N_STATE, len(module.OUTPUT_NAMES)
    if equilibrium is not None:
        _require_equilibrium(compiled, value[:n], x, equilibrium)
    input_names = tuple(module.INPUT_NAMES)
    columns = [n + kernel.parameter_names.index(input_parameter(u)) for u in input_names]
    A, B = J[:n, :n], J[:n, columns]
    C, D = J[n : n + n_out, :n], J[n : n + n_out, columns]
    state_names = tuple(module.STATE_NAMES)
    reduced_from, basis = (), None
    if attitude_error.applies(compiled, module):  # 3 attitude errors for each quaternion
        reduced, T, P, T_dot = attitude_error.attitude_error_basis(state_names, x, value[:n],
                                                                   attitude_error.quaternion_blocks(module))
        A, B, C = P @ (A @ T - T_dot), P @ B, C @ T
        reduced_from, state_names, basis = state_names, reduced, T
    elif module.INVARIANTS:
        independent, T = tangent_basis(J[n + n_out :, :n])
        A, B = (A @ T)[independent], B[independent]
        C = C @ T
        reduced_from, state_names, basis = state_names, tuple(state_names[i] for i in independent), T
    units = compiled.units
    # a body's angular velocity ω in its quaternion block (`<body>_wx..wz`): rad/s
    angular = {f"{prefix}w{axis}" for prefix in attitude_error.quaternion_blocks(module) if prefix for axis in "xyz"}
    model_units = getattr(compiled.model, "output_units", {}) or {}
    observed = np.empty(len(compiled.observed_names))
    compiled.kernels.observe(t, x, p[:n_model_param], observed)
    return LinearModel(
        A=np.ascontiguousarray(A), B=np.ascontiguousarray(B), C=np.ascontiguousarray(C), D=np.ascontiguousarray(D),
        state_names=state_names, input_names=input_names, output_names=tuple(module.OUTPUT_NAMES),
        state_units=tuple(_state_unit(s, units, angular) for s in state_names),
        output_units=tuple(model_units.get(o) for o in module.OUTPUT_NAMES),
        t=float(t), x=dict(zip(module.STATE_NAMES, map(float, x))),
        parameters=dict(zip(compiled.parameter_names, map(float, p[:n_model_param]))),
        inputs={u: float(observed[compiled.observed_names.index(u)]) for u in input_names},
        model=compiled.name, reduced_from=reduced_from, basis=basis,
    )  # fmt: skip


def _state_unit(state: str, units: dict, angular=frozenset()) -> str | None:
    """A coordinate's unit, unit/s for its rate ``q_dot``, rad for an attitude error, rad/s for a body's ω (``angular``)."""
    if state in units:
        return units[state]
    if attitude_error.is_error_state(state):
        return "rad"
    if state in angular:
        return "rad/s"
    if state.endswith("_dot") and state[:-4] in units:
        return f"{units[state[:-4]]}/s"
    return None


def _require_equilibrium(compiled, rates: np.ndarray, x: np.ndarray, tolerance: float) -> None:
    """A located error at the initial value of the state whose derivative is largest, unless every |ẋ_i| is small."""
    worst = int(np.argmax(np.abs(rates)))
    if abs(rates[worst]) <= tolerance * max(1.0, float(np.abs(x).max(initial=0.0))):
        return
    model = compiled.model
    state = compiled.state_names[worst]
    coordinate = state[: -len("_dot")] if state.endswith("_dot") and state[: -len("_dot")] in model.coordinates else state
    span = model.location(("coordinates", coordinate)) if coordinate in model.coordinates else None
    raise ModelError([Diagnostic(
        f"the operating point is not an equilibrium: d({state})/dt = {rates[worst]:.6g}, the largest state "
        f"derivative (tolerance {tolerance:g})", span,
        hint="find one with `mechc trim` (a `trim:` section) and linearise with `--at trim`, or drop --equilibrium",
    )])  # fmt: skip
