"""The budget on the size of the derived equations, checked before any code is generated.

The size is the number of operations (one per ``+ - * /``, power, function call,
comparison and branch) counting each distinct subexpression once, which is what
common-subexpression elimination leaves to compute. Validation bounds each
expression and its derivative (``mechc.schema.expression_checks``); derivation can
still multiply sizes (the product rule, n² entries of a mass matrix of a long
chain of bodies), so the equations themselves are measured here, before CSE and
compilation, whose cost grows faster than the size.

The budget is ``MECHC_MAX_EXPRESSION_SIZE`` (default ``MAX_EXPRESSION_SIZE``
operations). Counting walks each distinct subexpression once and stops past the
budget, so it costs at most that many steps: for the 58,000 operations of a 12-link
spatial chain 0.8 s against 9 s for generating its code (measured on a loaded machine).
"""

from __future__ import annotations

import dataclasses
from typing import Any, Iterator

import symengine as se

from ..errors import Diagnostic, ModelError
from ..expr.limits import EXPRESSION_SIZE_VARIABLE, expression_size_budget
from ..expr.size import LEAF, VARYING_LEAF, measure
from ..system.deferred import pending

_CONTAINER_DEPTH = 6  # the equations are dataclasses of tuples, dicts and matrices: never deeper
_LARGEST_SHOWN = 3


def distinct_operations(expressions: list, *, limit: int) -> int:
    """Operations of ``expressions``, each distinct subexpression counted once; stops past ``limit``."""
    seen: set = set()
    stack = list(expressions)
    count = 0
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        args = node.args
        if args:
            count += max(1, len(args) - 1)  # as symengine.count_ops: a + b + c is two additions
            if count > limit:
                return count
            stack.extend(args)
    return count


def check_derived_size(eom, model) -> None:
    """Refuse equations of motion with more operations than the budget, naming their largest parts."""
    budget = expression_size_budget()
    parts = list(_parts(eom))
    if distinct_operations([expression for _, expression in parts], limit=budget) <= budget:
        return
    sizes: dict[str, int] = {}
    for label, expression in parts:
        sizes[label] = sizes.get(label, 0) + min(se.count_ops(expression), 10 * budget)
    largest = sorted(sizes.items(), key=lambda item: -item[1])[:_LARGEST_SHOWN]
    shown = ", ".join(f"{label} (up to {size:,})" for label, size in largest)
    message = (
        f"the derived equations have more than {budget:,} operations (the budget, counting each "
        f"distinct subexpression once); the largest parts: {shown}"
    )
    definitions = _largest_definitions(model, budget)
    if definitions:
        message += "; the definitions with the largest derivatives: " + ", ".join(
            f"`{name}` (about {size:,})" for name, size in definitions
        )
    hint = (
        "simplify the model (fewer bodies or coordinates, smaller expressions), or raise the budget "
        f"with the environment variable {EXPRESSION_SIZE_VARIABLE}; compile time and memory grow "
        "faster than the size"
    )
    span = model.location(_source_of(model, definitions))
    raise ModelError(Diagnostic(message, span, hint)).with_stage("deriving")


def _parts(obj: Any, label: str = "", depth: int = 0) -> Iterator[tuple[str, Any]]:
    """(label, expression) for every symbolic expression held by the equations, whatever field holds it."""
    if isinstance(obj, se.Basic):
        yield _friendly(label), obj
    elif depth > _CONTAINER_DEPTH or isinstance(obj, (str, bytes, int, float, bool)) or obj is None:
        return
    elif dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        for field in dataclasses.fields(obj):
            if pending(obj, field.name):  # a statement no kernel evaluates, not built (system/deferred.py)
                continue
            yield from _parts(getattr(obj, field.name), f"{label}.{field.name}" if label else field.name, depth + 1)
    elif isinstance(obj, dict):
        for key, value in obj.items():
            yield from _parts(value, f"{label}[{key}]", depth + 1)
    elif isinstance(obj, (list, tuple)):
        for value in obj:
            yield from _parts(value, label, depth + 1)


_FRIENDLY = {
    "solve.matrix": "the mass matrix (the matrix of the linear solve)",
    "solve.rhs": "the forcing f (the right-hand side of the linear solve)",
    "rates": "the state rates",
    "kinetic": "T",
    "potential": "V",
    "hamiltonian": "H",
    "recursive_solve": "the articulated-body recursion",
}


def _friendly(label: str) -> str:
    for prefix, name in _FRIENDLY.items():
        if label == prefix or label.startswith(prefix + "."):
            return name
    for section in ("outputs", "inputs", "observed_extra"):
        if label.startswith(section + "["):
            return f"{section.rstrip('s').replace('_', ' ')} `{label[len(section) + 1 : -1]}`"
    return label


def _largest_definitions(model, budget: int) -> list[tuple[str, int]]:
    """The definitions whose estimated derivatives (mechc.expr.size) take 1% of the budget or more."""
    measures: dict = {}
    parameters = set(model.parameters)

    def lookup(name: str):
        return measures.get(name) or (LEAF if name in parameters else VARYING_LEAF)

    for name, expression in {**model.definitions, **model.inputs}.items():  # dependency order
        measures[name] = measure(expression, lookup)
    large = [(m.derivative, name) for name, m in measures.items() if 100 * m.derivative >= budget]
    ranked = sorted(large, reverse=True)
    return [(name, size) for size, name in ranked[:_LARGEST_SHOWN]]


def _source_of(model, definitions: list[tuple[str, int]]) -> tuple:
    """The loc of the part of the model that the equations grow from: its largest definition, or
    the bodies, the Hamiltonian or the Lagrangian."""
    if definitions:
        name = definitions[0][0]
        return ("definitions", name) if name in model.definitions else ("inputs", name)
    data = model.source.data
    for section in ("bodies", "port_hamiltonian", "hamiltonian", "lagrangian"):
        if isinstance(data.get(section), dict):
            return (section,)
    return ("name",)
