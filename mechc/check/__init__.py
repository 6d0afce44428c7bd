"""Stage: the checks of the derived equations at the initial state, reported in the model file.

``check_equations(compiled, model)`` runs after code generation, on a cold and on a warm
start alike (the checks evaluate the generated kernels at the initial state and the
default parameters, so they need no symbolic work):

1. constraints (``constraints.py``): the rows of G independent (rank), the initial state
   on f = 0 and G q̇ + G_t = 0 unless it is to be projected;
2. bodies: possible mass properties (``run_start.py``) and no free joint at the
   Euler-angle singularity (``euler_singularity.py``);
3. the mass matrix M positive definite (``mass_matrix.py``) for the kinds that have one
   (a Lagrangian plant, also Legendre-transformed or controlled): M itself, never the
   KKT matrix of a constrained model.

``check_run_start`` repeats the checks of 2. at the parameters and initial state of each run.
"""

from __future__ import annotations

from ..schema.dynamics import Bodies, Lagrangian, constraints_of, mechanism_of, plant_of
from .run_start import check_mass_properties, check_run_start


def check_equations(compiled, model, *, project_initial: bool = False) -> None:
    """Raise a located ``ModelError`` for the first check of the module docstring that fails."""
    if constraints_of(model.dynamics):
        from .constraints import check_constraints

        check_constraints(compiled, model, project_initial=project_initial)
    if getattr(model, "tables", None):
        from .table_range import check_table_ranges

        check_table_ranges(compiled, compiled.parameter_defaults, compiled.initial_state)
    if mechanism_of(model.dynamics) is not None:
        from .euler_singularity import check_euler_angles

        check_mass_properties(compiled, compiled.parameter_defaults, compiled.initial_state)
        check_euler_angles(compiled, model)
    if isinstance(plant_of(model.dynamics), (Lagrangian, Bodies)):
        from .mass_matrix import check_mass_matrix

        check_mass_matrix(compiled, model)


__all__ = ["check_equations", "check_run_start"]
