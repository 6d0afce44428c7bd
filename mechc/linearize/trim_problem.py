"""Equilibria and trim: a point where chosen state derivatives vanish, by Levenberg–Marquardt.

Unknowns z are the free states, inputs (their perturbations δu, :mod:`.inputs`) and parameters;
equations are ẋ_i(z) = 0 for the chosen states, plus the invariants Φ(x) = 0 of a constrained
model. Without a chosen ``zero`` set, every derivative vanishes; a model with invariants then
zeroes those of its independent states (the dependent ones, picked by column-pivoted QR of Φ_x at
the start as :mod:`.independent` picks them for linearisation, follow from Φ = 0 and are checked at
the point found), so the default problem is square with every state free. Each iteration
evaluates the residual and its Jacobian with the compiled Jacobian kernel and solves
(JᵀJ + μ diag JᵀJ) δ = −Jᵀr, shrinking μ on success and growing it otherwise; with invariants, each
trial point is first moved back onto Φ = 0 (``_onto_invariants``). A square problem is required;
a Jacobian of lower rank than the free variables at the solution (the point is not isolated) is
refused as singular, as is a solve that does not converge.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

import numpy as np

from ..errors import Diagnostic, ModelError
from .independent import pivoted_columns
from .inputs import input_parameter
from .jacobian_module import jacobian_kernel
from .linearisation import evaluate, extended_parameters


@dataclass(frozen=True)
class TrimResult:
    t: float
    x: np.ndarray
    p: np.ndarray  # the extended parameter vector (model parameters, then input perturbations)
    free: dict  # free name -> value found
    residual: dict  # equation name -> residual at the point
    iterations: int

    @property
    def largest_residual(self) -> float:
        return max((abs(v) for v in self.residual.values()), default=0.0)


def _error(model, loc, message: str, hint: str | None = None) -> ModelError:
    span = model.location(loc) if model.spec.trim is not None else None
    return ModelError([Diagnostic(message, span, hint=hint)]).with_stage("trimming")


def trim(compiled, *, zero=None, free=None, parameters=None, x=None, t: float = 0.0, tolerance=None,
         max_iterations=None, cache_dir=None, kernel=None) -> TrimResult:  # fmt: skip
    """Solve the trim problem of ``compiled`` (arguments default to its ``trim:`` section, then to every state)."""
    model = compiled.model
    spec = model.spec.trim
    states = tuple(compiled.state_names)
    n = len(states)
    chosen = zero is not None or (spec is not None and spec.zero is not None)
    zero = list(zero if zero is not None else (spec.zero if spec and spec.zero is not None else states))
    free = list(free if free is not None else (spec.free if spec and spec.free is not None else states))
    tolerance = tolerance if tolerance is not None else (spec.tolerance if spec else 1e-10)
    max_iterations = max_iterations if max_iterations is not None else (spec.max_iterations if spec else 50)
    for i, name in enumerate(zero):
        if name not in states:
            raise _error(model, ("trim", "zero", i), f"`{name}` is not a state; `zero` lists states whose derivative vanishes",
                         _did_you_mean(name, states))  # fmt: skip
    inputs = tuple(model.inputs)
    known = states + inputs + tuple(compiled.parameter_names)
    for i, name in enumerate(free):
        if name not in known:
            raise _error(model, ("trim", "free", i), f"`{name}` is not a state, input or parameter of the model",
                         _did_you_mean(name, known))  # fmt: skip
    wants_parameters = any(name in compiled.parameter_names and name not in states + inputs for name in free)
    if kernel is None or (wants_parameters and "parameters" not in kernel.groups):
        kernel = jacobian_kernel(model, cache_dir=cache_dir, parameters=wants_parameters)
    module = kernel.module
    columns = []
    for i, name in enumerate(free):
        if name in states:
            columns.append(states.index(name))
        elif name in inputs:
            columns.append(n + kernel.parameter_names.index(input_parameter(name)))
        else:
            columns.append(n + compiled.parameter_names.index(name))
    n_out = len(module.OUTPUT_NAMES)
    p = extended_parameters(compiled, kernel, parameters)
    x = np.array(compiled.initial_state_at(p[: len(compiled.parameter_names)]) if x is None else x, dtype=float)
    implied = []  # the dependent states' derivatives of the default problem: not equations, checked at the end
    if not chosen and module.INVARIANTS:
        dependent = set(pivoted_columns(evaluate(kernel, t, x, p)[1][n + n_out :, :n]))
        implied = sorted(dependent)
        zero = [s for i, s in enumerate(states) if i not in dependent]
    rows = [states.index(name) for name in zero] + [n + n_out + k for k in range(len(module.INVARIANTS))]
    equation_names = [f"d({states[r]})/dt" for r in rows[: len(zero)]] + [f"{lvl}:{nm}" for lvl, nm, _ in module.INVARIANTS]
    if len(columns) != len(rows):
        extra = f" (with {_count(len(module.INVARIANTS), 'constraint row')})" if module.INVARIANTS else ""
        raise _error(model, ("trim", "free"), f"the trim problem has {_count(len(columns), 'free variable')} for "
                     f"{_count(len(rows), 'equation')}{extra}; it must be square",
                     "free as many states, inputs or parameters as derivatives are set to zero")  # fmt: skip
    z = np.concatenate([x, p])

    def residual(z):
        value, J = evaluate(kernel, t, z[:n], z[n:])
        return value[rows], J[np.ix_(rows, columns)]

    r, J = residual(z)
    _refuse_singular_start(model, J, free, equation_names)
    mu, iteration = 1e-3, 0
    while np.max(np.abs(r), initial=0.0) > tolerance and iteration < max_iterations:
        iteration += 1
        normal = J.T @ J
        step = np.linalg.lstsq(normal + mu * np.diag(np.diag(normal) + 1e-30), -J.T @ r, rcond=None)[0]
        trial = z.copy()
        trial[columns] += step
        try:
            if len(module.INVARIANTS):
                trial = _onto_invariants(residual, trial, columns, len(module.INVARIANTS), tolerance)
            r_new, J_new = residual(trial)
        except ModelError:
            r_new = None
        if r_new is not None and np.linalg.norm(r_new) < np.linalg.norm(r):
            z, r, J, mu = trial, r_new, J_new, max(mu / 3, 1e-12)
        else:
            mu *= 4
            if mu > 1e12:
                break
    worst = int(np.argmax(np.abs(r))) if len(r) else 0
    if len(r) and abs(r[worst]) > tolerance:
        raise _error(model, ("trim",), f"no trim point found: after {iteration} iterations the largest residual is "
                     f"{equation_names[worst]} = {r[worst]:.3g} (tolerance {tolerance:g})",
                     "start nearer an equilibrium (--set), free other variables, or raise `max_iterations`")  # fmt: skip
    singular = np.linalg.svd(J, compute_uv=False) if len(columns) else np.ones(0)
    if len(singular) and singular.min() <= 1e-10 * max(singular.max(), 1.0):
        raise _error(model, ("trim", "free"), "the trim problem is singular at the point found: the free variables "
                     "do not fix it uniquely (the equilibrium is not isolated)",
                     "fix one of the free variables that the equations do not determine")  # fmt: skip
    residuals = dict(zip(equation_names, map(float, r)))
    if implied:  # every derivative in the order of the states, then the constraint rows
        value = evaluate(kernel, t, z[:n], z[n:])[0]
        derivatives = {f"d({s})/dt": float(value[i]) for i, s in enumerate(states)}
        residuals = derivatives | {name: v for name, v in residuals.items() if name not in derivatives}
        worst = max(implied, key=lambda i: abs(value[i]))
        if not abs(value[worst]) <= tolerance:
            raise _error(model, ("trim",), f"the point found satisfies the constraint rows but d({states[worst]})/dt = "
                         f"{value[worst]:.3g} (tolerance {tolerance:g}): the constraints do not fix that state's derivative",
                         "list the states whose derivative must vanish in `trim: zero`")  # fmt: skip
    return TrimResult(t, z[:n].copy(), z[n:].copy(), dict(zip(free, map(float, z[columns]))), residuals, iteration)


def _onto_invariants(residual, z: np.ndarray, columns: list, k: int, tolerance: float, steps: int = 8) -> np.ndarray:
    """``z`` moved back onto Φ = 0 (the last ``k`` equations) by least-norm Gauss–Newton steps in the free columns.

    Off the manifold, Baumgarte's stabilisation terms make ẍ vanish at points that are
    no equilibrium, where a Levenberg–Marquardt step on the whole system can stall (the Cartesian
    pendulum does); on the manifold they vanish, and only the true equilibria remain.
    """
    for _ in range(steps):
        r, J = residual(z)
        phi, phi_z = r[-k:], J[-k:]
        if np.max(np.abs(phi), initial=0.0) <= tolerance:
            break
        z = z.copy()
        z[columns] -= np.linalg.lstsq(phi_z, phi, rcond=None)[0]
    return z


def _count(k: int, noun: str) -> str:
    return f"{k} {noun}{'' if k == 1 else 's'}"


def _refuse_singular_start(model, J: np.ndarray, free: list, equations: list) -> None:
    """A free variable that moves no equation (or an equation no free variable moves) at the start."""
    if not J.size:
        return
    scale = max(np.abs(J).max(), 1.0)
    singular = np.linalg.svd(J, compute_uv=False).min() <= 1e-12 * scale
    if not singular:
        return
    dead = [free[k] for k in range(J.shape[1]) if np.abs(J[:, k]).max() <= 1e-12 * scale]
    what = (f"`{dead[0]}` changes none of the equations there" if dead
            else "the free variables do not fix the equations independently")  # fmt: skip
    raise _error(model, ("trim", "free"), f"the trim problem is singular at the starting point: {what}",
                 "free variables that the zeroed derivatives depend on, or start elsewhere (--set)")


def _did_you_mean(name: str, known) -> str:
    close = difflib.get_close_matches(name, list(known), n=1)
    return f"did you mean `{close[0]}`?" if close else f"known names: {', '.join(known)}"
