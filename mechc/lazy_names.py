"""A package's names loaded on first use (PEP 562): importing one light submodule does not import the rest.

``mechc.schema`` (the pydantic models, 0.25 s) and ``mechc.kinematics`` (symengine, 45 ms) name their
public objects in their ``__init__`` without importing them: ``__getattr__, __dir__ = lazy_names(__name__,
{"name": "submodule", ...})`` imports the submodule that defines a name when it is first asked for.
"""

from __future__ import annotations

import importlib


def lazy_names(package: str, where: dict[str, str]):
    """(``__getattr__``, ``__dir__``) of ``package`` whose name ``n`` is defined in submodule ``where[n]``."""
    namespace = importlib.import_module(package).__dict__

    def __getattr__(name: str):
        if name not in where:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f".{where[name]}", package), name)
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        return sorted(set(namespace) | set(where))

    return __getattr__, __dir__
