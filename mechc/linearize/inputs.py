"""The model's ``inputs:`` as linearisation inputs u.

An input is a signal ``u_k(t, x, p)`` written in the model. Linearisation perturbs it
additively, ``u_k = (its expression) + δu_k``, and B = ∂ẋ/∂δu, D = ∂y/∂δu at δu = 0.
The perturbations are extra parameters of a derived copy of the model (value 0, named
``input:<name>``, a name no model can declare), so the same equations, differentiated by
the parameters, give B and D. The copy is derived only when linearising; the cached
module of a plain run is untouched.
"""

from __future__ import annotations

from dataclasses import replace

from ..expr.tree import Binary, Expression, Name
from ..schema.valid_model import Parameter

PREFIX = "input:"


def input_parameter(name: str) -> str:
    """The parameter that perturbs input ``name``."""
    return PREFIX + name


def with_input_perturbations(model):
    """A copy of the validated ``model`` whose every input is its expression + a zero parameter."""
    if not model.inputs:
        return model
    parameters = dict(model.parameters)
    inputs = {}
    for name, expression in model.inputs.items():
        extra = input_parameter(name)
        parameters[extra] = Parameter(0.0, None, f"perturbation of input {name}")
        root = Binary("+", expression.root, Name(extra))
        inputs[name] = Expression(f"({expression.text}) + {extra}", root, expression.names | {extra})
    return replace(model, parameters=parameters, inputs=inputs)
