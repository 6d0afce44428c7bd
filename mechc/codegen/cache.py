"""Keys of the on-disk cache of generated modules.

A key covers what changes the generated code: the mechc version and a digest of
the source of the stages that shape generated code (so an upgrade, or a local
edit, never reuses a stale module), the names and order of coordinates and
parameters, and the text of every expression. Parameter values, initial conditions and
simulation settings are runtime inputs, so changing them reuses the module.
"""

from __future__ import annotations

import functools
import hashlib
import json
import re
from pathlib import Path

from .. import __version__

CODEGEN_FORMAT = 1
_STAGES_THAT_SHAPE_CODE = ("expr", "kinematics", "system", "derive", "codegen", "simulate/integrators")


@functools.lru_cache(maxsize=1)
def _generator_digest() -> str:
    """SHA-256 over the source files of the stages that shape generated code."""
    root = Path(__file__).resolve().parent.parent
    digest = hashlib.sha256()
    for stage in _STAGES_THAT_SHAPE_CODE:
        for path in sorted((root / stage).glob("*.py")):
            digest.update(path.name.encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()


def _text(expression) -> str | None:
    return None if expression is None else expression.text


def _canonical(value):
    """The code-relevant content of a dynamics spec: its kind and every expression's text, by field.

    Initial values (of the momenta and states) are runtime inputs: only their names are kept."""
    from dataclasses import fields, is_dataclass

    from ..expr import Expression

    if isinstance(value, Expression):
        return value.text
    if is_dataclass(value):
        return {f.name: list(getattr(value, f.name)) if f.name in ("momenta", "states") else _canonical(getattr(value, f.name))
                for f in fields(value)}  # fmt: skip
    if isinstance(value, dict):
        return {str(k): _canonical(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_canonical(v) for v in value]
    return value


def content_hash(model) -> str:
    """SHA-256 of the canonical, code-relevant content of a validated model."""
    canonical = {
        "mechc": __version__,
        "codegen_format": CODEGEN_FORMAT,
        "generator": _generator_digest(),
        "parameters": list(model.parameters),
        "coordinates": list(model.coordinates),
        "definitions": {k: _text(v) for k, v in model.definitions.items()},
        "inputs": {k: _text(v) for k, v in model.inputs.items()},
        "outputs": {k: _text(v) for k, v in model.outputs.items()},
        "stop_conditions": [[s.name, _text(s.expression), s.direction] for s in model.stop_conditions],
        "dynamics": _canonical(model.dynamics),
    }
    blob = json.dumps(canonical, sort_keys=True, separators=(",", ":")).encode()
    return hashlib.sha256(blob).hexdigest()


def module_name_for(model, digest: str) -> str:
    """A valid, unique module name: ``mechc_<model name>_<hash prefix>``."""
    safe = re.sub(r"[^A-Za-z0-9_]", "_", model.name)[:40]
    return f"mechc_{safe}_{digest[:20]}"
