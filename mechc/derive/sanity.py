"""Physical sanity of a compiled model at its initial state, reported in the model file.

The mass matrix M = ∂²T/∂q̇² must be symmetric positive definite (notes sec. 4.5):
a coordinate without inertia makes the equations of motion singular.
"""

from __future__ import annotations

import numpy as np

from ..errors import Diagnostic, ModelError

# Eigenvalues below this fraction of the largest mean a singular mass matrix in float64.
SINGULAR_RELATIVE_EIGENVALUE = 1e-12


def check_initial_state(compiled, model, *, project_initial: bool = False) -> None:
    """Raise a located ``ModelError`` unless M(q0) is symmetric positive definite and finite."""
    if getattr(compiled.module, "N_CONSTRAINT", 0):
        from .constraint_checks import check_constraints

        check_constraints(compiled, model, project_initial=project_initial)
    if getattr(model, "mechanism", None) is not None:
        from .euler_singularity import check_euler_angles

        check_euler_angles(compiled, model)
    if not compiled.module.SOLVE_POSITIVE_DEFINITE:
        return  # no mass-matrix solve (e.g. an explicit Hamiltonian), or a formulation with its own checks
    mass = compiled.mass_matrix_at()
    names = compiled.coordinate_names
    if not np.all(np.isfinite(mass)):
        raise ModelError(
            Diagnostic(
                "the mass matrix is not finite at the initial state",
                model.location(("lagrangian", "L" if model.lagrangian is not None else "kinetic")),
                "check the initial values of the coordinates and the parameters",
            )
        ).with_stage("deriving (lagrange)")
    values, vectors = np.linalg.eigh(mass)
    scale = max(float(np.max(np.abs(values))), np.finfo(float).tiny)
    if values[0] > SINGULAR_RELATIVE_EIGENVALUE * scale:
        return
    direction = vectors[:, 0]
    worst = names[int(np.argmax(np.abs(direction)))]
    involved = [names[k] for k in np.flatnonzero(np.abs(direction) > 1e-6)]
    which = f"coordinate `{worst}` has no inertia" if len(involved) == 1 else (
        "the coordinates " + ", ".join(f"`{n}`" for n in involved) + " move without inertia together"
    )
    raise ModelError(
        Diagnostic(
            f"the mass matrix ∂²T/∂q̇² is not positive definite at the initial state: {which} "
            f"(smallest eigenvalue {values[0]:.3g})",
            model.location(("coordinates", worst)),
            f"the kinetic energy must depend on `{worst}_dot` (every coordinate needs inertia)",
        )
    ).with_stage("deriving (lagrange)")
