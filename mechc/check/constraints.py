"""The constraints of the derived equations at the initial state, reported at the constraint in the model file.

* The rows of G (eqs. 4.4, 4.88) must be independent, or λ is not determined: a row that
  adds no rank (singular values by SVD, ``RANK_TOLERANCE``) names its constraint as redundant.
* The initial state must satisfy the constraints, f(q0) = 0 and G q̇0 + G_t = 0, to
  ``simulate.constraint_tolerance``; otherwise the residuals are reported (or, with
  ``project_initial``, the state is projected by ``mechc.simulate`` before the run).

They use the generated plain-numpy kernels ``constraint_residuals`` and ``constraint_jacobian``.
"""

from __future__ import annotations

import numpy as np

from ..errors import Diagnostic, ModelError

STAGE = "checking the equations (constraints)"
# A singular value below this fraction of the largest means dependent rows in float64.
RANK_TOLERANCE = 1e-10


def check_constraints(compiled, model, *, project_initial: bool = False) -> None:
    """Raise a located ``ModelError`` for redundant constraints, or a violated initial state.

    The residuals are not checked when the initial state is to be projected (``project_initial``
    here or in the model's settings): ``mechc.simulate`` projects and then checks them.
    """
    x0, p = compiled.initial_state, compiled.parameter_defaults
    _require_independent_rows(compiled, model, x0, p)
    if not (project_initial or model.simulation.project_initial):
        problems = residual_problems(compiled, x0, p, model.simulation.constraint_tolerance)
        if problems:
            raise ModelError(problems).with_stage(STAGE)


def constraint_residuals(compiled, x, p, t: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """(φ of the position rows, G v + G_t of the velocity rows) at the state ``x`` (rows of the layout)."""
    module = compiled.module
    position = np.zeros(module.N_POSITION_ROW)
    velocity = np.zeros(module.N_VELOCITY_ROW)
    module.constraint_residuals(float(t), np.asarray(x, dtype=float), np.asarray(p, dtype=float), position, velocity)
    return position, velocity


def residual_problems(compiled, x, p, tolerance: float) -> list[Diagnostic]:
    """One diagnostic per constraint whose residual at ``x`` exceeds ``tolerance``."""
    module, model = compiled.module, compiled.model
    position, velocity = constraint_residuals(compiled, x, p)
    at_position = dict(zip(module.POSITION_ROW_NAMES, position))
    at_velocity = dict(zip(module.VELOCITY_ROW_NAMES, velocity))
    problems = []
    for name in module.CONSTRAINT_NAMES:
        values = []
        if name in at_position and not abs(at_position[name]) <= tolerance:
            values.append(f"f = {at_position[name]:.3g}")
        if not abs(at_velocity[name]) <= tolerance:
            values.append(f"{'df/dt' if name in at_position else 'g'} = {at_velocity[name]:.3g}")
        if values:
            problems.append(
                Diagnostic(
                    f"the initial state violates the constraint `{name}`: {', '.join(values)} "
                    f"(tolerance {tolerance:g})",
                    model.constraint_location(name),
                    "change the initial values of the coordinates and rates, or let mechc project them "
                    "with `simulate: {project_initial: true}` or `--project-initial`",
                )
            )
    return problems


def _require_independent_rows(compiled, model, x0, p) -> None:
    module = compiled.module
    jacobian = np.zeros((module.N_VELOCITY_ROW, module.N_VELOCITY))  # G = ∂g/∂v, one row per constraint
    module.constraint_jacobian(0.0, x0, p, jacobian)
    names = module.VELOCITY_ROW_NAMES
    if not np.all(np.isfinite(jacobian)):
        row = int(np.flatnonzero(~np.all(np.isfinite(jacobian), axis=1))[0])
        raise ModelError(
            Diagnostic(
                f"the Jacobian G of the constraint `{names[row]}` is not finite at the initial state",
                model.constraint_location(names[row]),
                "check the initial values of the coordinates and the parameters",
            )
        ).with_stage(STAGE)
    scale = max(float(np.max(np.abs(jacobian))) if jacobian.size else 0.0, np.finfo(float).tiny)
    kept: list[int] = []
    for k in range(len(names)):
        rows = jacobian[kept + [k]]
        singular = np.linalg.svd(rows, compute_uv=False)
        if singular[-1] > RANK_TOLERANCE * scale:
            kept.append(k)
            continue
        others = [names[j] for j in kept]
        what = "its gradient G is zero" if not others else (
            "its row of G is a combination of those of " + ", ".join(f"`{o}`" for o in others))
        raise ModelError(
            Diagnostic(
                f"the constraint `{names[k]}` is redundant at the initial state: {what}",
                model.constraint_location(names[k]),
                "remove it (dependent constraints leave their forces λ undetermined), or write it so "
                "that it restricts a direction the others leave free",
            )
        ).with_stage(STAGE)
