"""The initial state on the constraints: checked, or projected onto them on request.

``simulate.project_initial: true`` (or ``--project-initial``) moves an initial state that
violates the constraints onto them with the generated ``project`` kernel (Gauss–Newton on
f(q) = 0, then the minimum-norm change of q̇ onto G q̇ + G_t = 0; see
``mechc.codegen.constraint_kernels``) and reports every value it changed.
"""

from __future__ import annotations

import numpy as np

from ..errors import Diagnostic, ModelError, SimulationError

STAGE = "checking the initial state (constraints)"
# Changes smaller than this are round-off of the projection, not worth reporting.
REPORTED_CHANGE = 1e-12


def constrained_initial_state(compiled, x0: np.ndarray, p: np.ndarray, *, project: bool) -> tuple[np.ndarray, tuple[str, ...]]:
    """``x0`` if it satisfies the constraints, else its projection (``project``) and what changed.

    Without ``project``, a violated constraint is a located ``ModelError`` with its residuals.
    """
    module = compiled.module
    if getattr(module, "N_CONSTRAINT", 0) == 0:
        return x0, ()
    from ..check.constraints import residual_problems

    tolerance = compiled.model.simulation.constraint_tolerance
    problems = residual_problems(compiled, x0, p, tolerance)
    if not problems:
        return x0, ()
    if not project:
        raise ModelError(problems).with_stage(STAGE)
    x = np.array(x0, dtype=np.float64)
    if compiled.kernels.project(0.0, x, np.ascontiguousarray(p, dtype=np.float64)) != 0:
        raise SimulationError("cannot project the initial state onto the constraints: G Gᵀ is singular there")
    left = residual_problems(compiled, x, p, tolerance)
    if left:
        raise ModelError(
            [Diagnostic(d.message.replace("initial state", "projected initial state"), d.span,
                        "start closer to the constraints: the projection did not converge")
             for d in left]
        ).with_stage(STAGE)  # fmt: skip
    changed = tuple(
        f"{name}: {before:.10g} -> {after:.10g}"
        for name, before, after in zip(compiled.state_names, x0, x)
        if abs(after - before) > REPORTED_CHANGE * max(1.0, abs(before))
    )
    return x, ("projected the initial state onto the constraints: " + ", ".join(changed),)
