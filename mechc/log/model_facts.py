"""What the writers learn from a compiled model beyond the run's column names (for layout and colours)."""

from __future__ import annotations

from typing import Any

from ..expr.tree import Name
from ..schema.dynamics import constraints_of, mechanism_of
from .series_layout import ModelFacts


def model_facts(compiled: Any) -> ModelFacts:
    """Coordinates and outputs with their declared units, inputs and controls, constraints, bodies and what
    they own."""
    model = getattr(compiled, "model", None)
    coordinates = tuple(getattr(compiled, "coordinate_names", ()) or ())
    units = {name: unit for name, unit in (getattr(compiled, "units", None) or {}).items() if name in coordinates}
    units.update(getattr(model, "output_units", None) or {})  # outputs in their long form {expression, unit}
    inputs = set(getattr(model, "inputs", {}) or {})
    controller = getattr(getattr(model, "spec", None), "controller", None)
    if controller is not None:
        inputs.update(controller.ida_pbc.controls)
    dynamics = getattr(model, "dynamics", None)
    constraints = tuple(c.name for c in constraints_of(dynamics)) if dynamics is not None else ()
    mechanism = mechanism_of(dynamics) if dynamics is not None else None
    bodies, coordinate_body, point_body = (), {}, {}
    if mechanism is not None:
        bodies = tuple(body.name for body in mechanism.bodies)
        for body in mechanism.bodies:
            for expression in body.joint.coordinates:
                if isinstance(expression.root, Name) and expression.root.id in coordinates:
                    coordinate_body.setdefault(expression.root.id, body.name)
        point_body = {point.name: point.body for point in mechanism.points}
    return ModelFacts(
        coordinates=coordinates or None,
        units=units,
        inputs=frozenset(inputs),
        constraints=constraints,
        bodies=bodies,
        coordinate_body=coordinate_body,
        point_body=point_body,
    )
