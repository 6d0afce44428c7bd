"""The fields of a model that are runtime inputs: they never shape generated code.

The cache key of a generated module (``mechc.codegen.cache``) is a hash of the
whole canonical model (``canonical_data``: the validated ``ModelSpec`` with every
default filled in, as plain data) with the fields
declared here replaced by a placeholder. Every field not declared here is
code-shaping, so a new field of the format is in the key until it is added here.
A field belongs here only if no stage before the code generator reads it: the
generated module takes it as an argument (parameter vector, initial state) or the
run reads it from the model (settings, units, descriptions).

Patterns are paths into the dumped model; ``*`` matches any mapping key or list
index, and a pattern covers the whole subtree below it.
"""

from __future__ import annotations

import functools
from typing import Any

from pydantic import BaseModel

RUNTIME = "<runtime>"
"""What a runtime field is replaced by in the canonical model."""

RUNTIME_FIELDS: tuple[tuple[str, ...], ...] = (
    # Text for people; units are used by plots and logs only.
    ("description",),
    ("parameters", "*", "unit"),
    ("parameters", "*", "description"),
    ("coordinates", "*", "unit"),
    ("coordinates", "*", "description"),
    ("bodies", "*", "description"),
    # The geodetic origin of a NED world: read by the writers after the run (log/navigation.py).
    ("navigation",),
    ("constraints", "*", "description"),
    ("vehicle", "point_forces", "*", "description"),
    ("vehicle", "actuators", "*", "description"),
    # How to run: read by mechc.simulate, overridable on the command line. Stop
    # conditions and Baumgarte gains are compiled into the module, so not listed.
    ("simulate", "duration"),
    ("simulate", "dt"),
    ("simulate", "integrator"),
    ("simulate", "step"),
    ("simulate", "rtol"),
    ("simulate", "atol"),
    ("simulate", "max_step"),
    ("simulate", "max_steps"),
    ("simulate", "constraint_projection"),
    ("simulate", "project_initial"),
    ("simulate", "constraint_tolerance"),
    # What a finished run must satisfy: read by `mechc check` after the run.
    ("checks",),
    # Which runs `mechc sweep` makes and what it reports: read after compilation only.
    ("sweep",),
    # The operating point of `mechc trim` / `linearize`: read after compilation only.
    ("trim",),
)

DEFAULT_VALUE_FIELDS: tuple[tuple[str, ...], ...] = (
    ("parameters", "*"),  # the parameter vector p (``--set name=value``); the names are keys, so they stay
    ("coordinates", "*"),  # q(0) and q_dot(0)
    ("bodies", "*", "joint", "initial"),  # a quaternion attitude's q(0) and ω(0)
    ("vehicle", "initial"),  # η(0), ν(0) of a vehicle
    ("vehicle", "actuators", "*", "initial"),  # δ(0) of its actuators
)
"""Default values and the initial state: runtime, unless a section below checks them while deriving.

(The initial momenta ``hamiltonian.momenta`` and states ``port_hamiltonian.states`` only
occur in such sections, so they are always in the key.)"""

CHECKED_AT_DEFAULTS: tuple[str, ...] = ("hamiltonian", "port_hamiltonian", "controller")
"""Sections whose derivation evaluates checks at the default parameters and the initial
state (R, D >= 0 and the energy maximum in ``derive.port_hamiltonian``, the strict
minimum of H_d in ``derive.ida_pbc``): their outcome (an error, or a warning kept in
the module) depends on the values, so with any of these sections the values are in the key."""


def canonical_data(spec: BaseModel) -> Any:
    """The validated model as dicts, lists and scalars: every field of every section, defaults included.

    Walks the pydantic models field by field (pydantic's own serializer guesses the
    branch of the short/long-form unions and warns), so nothing can be left out.
    """
    if isinstance(spec, BaseModel):
        return {name: canonical_data(getattr(spec, name)) for name in type(spec).model_fields}
    if isinstance(spec, dict):
        return {key: canonical_data(value) for key, value in spec.items()}
    if isinstance(spec, (list, tuple)):
        return [canonical_data(value) for value in spec]
    if spec is None or isinstance(spec, (bool, int, float, str)):
        return spec
    raise TypeError(f"unexpected value in a validated model: {spec!r}")


def runtime_fields(data: dict[str, Any]) -> tuple[tuple[str, ...], ...]:
    """The runtime patterns of the dumped model ``data``."""
    if any(data.get(section) is not None for section in CHECKED_AT_DEFAULTS):
        return RUNTIME_FIELDS
    return RUNTIME_FIELDS + DEFAULT_VALUE_FIELDS


def is_runtime(path: tuple, patterns: tuple[tuple[str, ...], ...]) -> bool:
    """Whether the field at ``path`` lies under one of ``patterns``."""
    if not path:
        return any(_covers(pattern, path) for pattern in patterns)
    by_section = _by_first_step(patterns)
    return any(_covers(pattern, path) for pattern in (*by_section.get(path[0], ()), *by_section.get("*", ())))


@functools.lru_cache(maxsize=8)
def _by_first_step(patterns: tuple[tuple[str, ...], ...]) -> dict[str, tuple[tuple[str, ...], ...]]:
    """``patterns`` grouped by their first step: a field is tested only against its section's (and ``*``'s)."""
    groups: dict[str, list[tuple[str, ...]]] = {}
    for pattern in patterns:
        groups.setdefault(pattern[0] if pattern else "*", []).append(pattern)
    return {first: tuple(group) for first, group in groups.items()}


def code_shaping_content(data: dict[str, Any]) -> dict[str, Any]:
    """``data`` (a dumped model) with every runtime field replaced by ``RUNTIME``.

    Mapping keys and the order of mappings and lists are kept: names and their
    order (the layout of the state and parameter vectors) shape the code.
    """
    patterns = runtime_fields(data)

    def walk(node: Any, path: tuple) -> Any:
        if path and is_runtime(path, patterns):
            return RUNTIME
        if isinstance(node, dict):
            return {key: walk(value, (*path, key)) for key, value in node.items()}
        if isinstance(node, list):
            return [walk(value, (*path, index)) for index, value in enumerate(node)]
        return node

    return walk(data, ())


def _covers(pattern: tuple[str, ...], path: tuple) -> bool:
    if len(path) < len(pattern):
        return False
    return all(step == "*" or step == part for step, part in zip(pattern, path))
