"""Physical sanity of a compiled model at its initial state, reported in the model file.

The mass matrix M = ∂²T/∂q̇² must be symmetric positive definite (notes sec. 4.5):
a coordinate without inertia makes the equations of motion singular. Each body's mass and
inertia must be possible (``schema/mass_properties.py``: m ≥ 0, I_C positive semi-definite
with principal moments obeying I1 + I2 ≥ I3); validation checks them at the default
parameters, ``check_run_start`` at the parameters and initial state of each run.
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

        check_mass_properties(compiled, compiled.parameter_defaults, compiled.initial_state)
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


def check_run_start(compiled, parameters: np.ndarray, x0: np.ndarray) -> None:
    """Before a run: the checks that depend on its parameters and initial state (``--set``, ``simulate(...)``).

    Each body's mass properties at these numbers, and no free joint starting at the Euler-angle singularity.
    """
    model = getattr(compiled, "model", None)
    if getattr(model, "mechanism", None) is None:
        return
    from .euler_singularity import check_euler_angles

    check_mass_properties(compiled, parameters, x0)
    check_euler_angles(compiled, model, parameters=parameters, state=x0)


def check_mass_properties(compiled, parameters: np.ndarray, x0: np.ndarray) -> None:
    """Raise a located ``ModelError`` for each body whose mass or inertia is impossible at ``parameters`` and the
    coordinates of ``x0`` (t = 0), naming the values that differ from the model file's."""
    from ..schema.mass_properties import mass_property_problems, numeric_values

    model = compiled.model
    known = dict(zip(compiled.parameter_names, (float(v) for v in parameters)))
    defaults = dict(zip(compiled.parameter_names, (float(v) for v in compiled.parameter_defaults)))
    states = dict(zip(compiled.state_names, (float(v) for v in x0)))
    start = dict(zip(compiled.state_names, (float(v) for v in compiled.initial_state)))
    for name in model.coordinates:
        if name in states:
            known[name], defaults[name] = states[name], start[name]
    known["t"] = 0.0
    values = numeric_values(known, (model.definitions, model.inputs))
    problems = mass_property_problems(model.mechanism, values)
    if not problems:
        return
    diagnostics = []
    for problem in problems:
        changed = [f"{name} = {known[name]:g}" for name in sorted(problem.names)
                   if name in defaults and known[name] != defaults[name]]  # fmt: skip
        message = problem.message + (f", with this run's {', '.join(changed)}" if changed else "")
        diagnostics.append(Diagnostic(message, model.source.span(model.source.deepest(problem.loc)), problem.hint))
    raise ModelError(diagnostics).with_stage("checking the bodies")
