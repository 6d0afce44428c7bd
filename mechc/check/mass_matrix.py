"""The mass matrix of the derived equations at the initial state, reported in the model file.

M = ∂²T/∂q̇² must be symmetric positive definite (notes sec. 4.5): a coordinate without
inertia makes the equations of motion singular. This is M itself, never the matrix of the
linear solve: with constraints that is the KKT matrix [[M, −Gᵀ], [G, 0]] of eq. (4.87),
which can be regular while M is not, and the kernel's Schur-complement solve needs M⁻¹.
"""

from __future__ import annotations

import numpy as np

from ..errors import Diagnostic, ModelError
from ..schema.dynamics import Bodies, Lagrangian, plant_of

STAGE = "checking the equations (mass matrix)"
# Eigenvalues below this fraction of the largest mean a singular mass matrix in float64.
SINGULAR_RELATIVE_EIGENVALUE = 1e-12


def check_mass_matrix(compiled, model) -> None:
    """Raise a located ``ModelError`` unless M(q0) is symmetric positive definite and finite."""
    mass = compiled.mass_matrix_at()
    names = compiled.coordinate_names
    if not np.all(np.isfinite(mass)):
        raise ModelError(
            Diagnostic(
                "the mass matrix is not finite at the initial state",
                model.location(("lagrangian", _energy_key(model.dynamics))),
                "check the initial values of the coordinates and the parameters",
            )
        ).with_stage(STAGE)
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
    ).with_stage(STAGE)


def _energy_key(dynamics) -> str:
    """The key of `lagrangian:` that gave the energy of a Lagrangian plant."""
    plant = plant_of(dynamics)
    return plant.energy.key if isinstance(plant, (Lagrangian, Bodies)) else "kinetic"
