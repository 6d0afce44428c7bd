"""The checks that depend on a run's parameters and initial state (``--set``, ``simulate(...)``).

Each body's mass and inertia must be possible (``schema/mass_properties.py``: m ≥ 0, I_C
positive semi-definite with principal moments obeying I1 + I2 ≥ I3); validation checks
them at the default parameters, ``check_run_start`` at the parameters and initial state of
each run, with the free joints' distance from the Euler-angle singularity.
"""

from __future__ import annotations

import numpy as np

from ..errors import Diagnostic, ModelError
from ..schema.dynamics import Vehicle, mechanism_of


def check_run_start(compiled, parameters: np.ndarray, x0: np.ndarray) -> None:
    """Before a run: the checks that depend on its parameters and initial state (``--set``, ``simulate(...)``).

    No input of an `outside: error` table outside its grid; each body's mass properties at these numbers, and no
    free joint starting at the Euler-angle singularity.
    """
    model = getattr(compiled, "model", None)  # simulate() takes any object with the CompiledModel layout
    if model is None:
        return
    from .table_range import check_table_ranges

    check_table_ranges(compiled, parameters, x0)
    if isinstance(model.dynamics, Vehicle):
        check_vehicle_mass(compiled, parameters)
        return
    if mechanism_of(model.dynamics) is None:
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
    problems = mass_property_problems(mechanism_of(model.dynamics), values)
    if not problems:
        return
    diagnostics = []
    for problem in problems:
        changed = [f"{name} = {known[name]:g}" for name in sorted(problem.names)
                   if name in defaults and known[name] != defaults[name]]  # fmt: skip
        message = problem.message + (f", with this run's {', '.join(changed)}" if changed else "")
        diagnostics.append(Diagnostic(message, model.source.span(model.source.deepest(problem.loc)), problem.hint))
    raise ModelError(diagnostics).with_stage("checking the bodies")


def check_vehicle_mass(compiled, parameters: np.ndarray) -> None:
    """A located ``ModelError`` when the vehicle's mass properties are impossible at this run's ``parameters``."""
    from ..schema.mass_properties import numeric_values
    from ..schema.vehicle_mass import vehicle_mass_problems

    model = compiled.model
    known = dict(zip(compiled.parameter_names, (float(v) for v in parameters)))
    defaults = dict(zip(compiled.parameter_names, (float(v) for v in compiled.parameter_defaults)))
    problems = vehicle_mass_problems(model.dynamics.section, numeric_values(known, (model.definitions,)))
    if problems:
        changed = [f"{n} = {known[n]:g}" for n in known if known[n] != defaults[n]]
        raise ModelError([Diagnostic(message + (f", with this run's {', '.join(changed)}" if changed else ""),
                                     model.source.span(model.source.deepest(loc)), hint)
                          for loc, message, hint in problems]).with_stage("checking the vehicle")  # fmt: skip
