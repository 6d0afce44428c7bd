"""Keys of the on-disk cache of generated modules.

A key covers everything that shapes the generated code:

* the whole canonical model (``runtime_fields.canonical_data``: the validated
  ``ModelSpec`` with its defaults, as plain data) with the runtime
  fields declared in ``mechc.schema.runtime_fields`` replaced by a placeholder. The
  key is computed from the model, not from a hand-kept list of sections, so a new
  section or field of the format is in the key until it is declared runtime;
* the generator: the mechc version, ``CODEGEN_FORMAT`` and a digest of every source
  file of the ``mechc`` package. Any edit of mechc invalidates the cache. Hashing the
  whole package is the one choice that cannot miss a module that writes generated
  text (the loops pasted from ``simulate``, the printer, the schema that parses the
  expressions ...); the price, a recompile after editing e.g. the CLI, is paid by
  mechc developers only;
* the version of symengine, which does the CSE and the simplifications behind the text.

Parameter values, initial conditions, simulation settings, units and descriptions are
runtime inputs (unless a derivation checks them, see ``runtime_fields``), so changing
them reuses the module.
"""

from __future__ import annotations

import functools
import hashlib
import json
import re
from importlib import metadata

from .. import __version__
from .generator_digest import generator_digest
from ..schema.runtime_fields import canonical_data, code_shaping_content

CODEGEN_FORMAT = 2
_TOOLCHAIN = ("symengine",)


@functools.lru_cache(maxsize=1)
def _toolchain() -> dict[str, str | None]:
    versions: dict[str, str | None] = {}
    for name in _TOOLCHAIN:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    return versions


def content_hash(model) -> str:
    """SHA-256 of what shapes the generated module of the validated ``model`` (see the module docstring)."""
    canonical = {
        "mechc": __version__,
        "codegen_format": CODEGEN_FORMAT,
        "generator": generator_digest(),
        "toolchain": _toolchain(),
        "model": code_shaping_content(canonical_data(model.spec)),
    }
    tables = getattr(model, "tables", None)
    if tables:  # their data, read at validation (a CSV file's content is not in the spec)
        canonical["tables"] = {name: table.canonical() for name, table in tables.items()}
    # No sort_keys: the order of the names is the layout of the state and parameter vectors.
    blob = json.dumps(canonical, separators=(",", ":"), ensure_ascii=True, allow_nan=False).encode()
    return hashlib.sha256(blob).hexdigest()


def module_name_for(model, digest: str) -> str:
    """A valid, unique module name: ``mechc_<model name>_<hash prefix>``."""
    safe = re.sub(r"[^A-Za-z0-9_]", "_", model.name)[:40]
    return f"mechc_{safe}_{digest[:20]}"
